#!/bin/sh
# The parameter form as a newcomer meets it (issue 14, "The interface"),
# driven through tmux at 80 x 24 under C.UTF-8:
#   - the line above the fields names the edit count and the method, whole
#     or cut before the method's id, and F7 changes it and says so;
#   - the current field has the terminal's cursor in it and a marker in
#     its row, and moves with Tab;
#   - an invalid entry's reason and the field's description are both on
#     the screen;
#   - text typed and not yet taken survives a resize (resize-window), and
#     the typing goes on where it was; the table path's field too;
#   - the session keeps the F7 method and the invalid edit: the restart
#     shows them (the edit marked '!', with its reason);
#   - quitting asks about the edits restored from the last session;
#   - a choice shows its option's name in the interface's language (ru),
#     and its pick list too; the session keeps the English name.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

sf="$ui_state/trajlab/session"

# info: the line above the fields (the second of the screen).
info() { ui_grab; sed -n 2p "$ui_tmp/screen"; }
# wait_info PATTERN: until the line above the fields matches.
wait_info() {
    n=$(( 5 * 20 * ui_scale ))
    while [ "$n" -gt 0 ]; do
        info | grep -q -- "$1" && return 0
        sleep 0.05
        n=$((n - 1))
    done
    return 1
}
# row NAME: the form's row of parameter NAME (its symbol), from the screen.
row() { grep "^[ *!] $1 " "$ui_tmp/screen" | head -n 1; }
# cursor_row: the screen row (1-based, as sed counts) of the cursor.
cursor_row() { echo $(( $(ui_pane '#{cursor_y}') + 1 )); }

ui_start
if ui_open_lab groundtrack 7; then t_ok "the form of the ground-track lab, variant 7, is open"
else t_not_ok "the form of the ground-track lab, variant 7, is open" "$(ui_dump)"; fi

# ---- the edit count and the method, at 80 columns ---------------------------
line=$(info)
case "$line" in
*"|  0 edited  |  accurate (Newton, CVODE)") t_ok "80 columns: the edit count and the method show whole" ;;
*) t_not_ok "80 columns: the edit count and the method show whole" "line: '$line'" ;;
esac
ui_keys F7
if wait_info "|  0 edited  |  the book's method (.*\[book\]$"; then
    t_ok "F7: the line names the book's method, its id kept where the label is cut"
else t_not_ok "F7: the line names the book's method, its id kept where the label is cut" "line: '$(info)'"; fi
ui_expect "F7 says which method is now in use" "^Method: the book's method (fixed-point iteration, RK4)"

# ---- the current field: cursor and marker --------------------------------
ui_field p >/dev/null
ui_grab
r=$(cursor_row)
if [ "$(ui_pane '#{cursor_flag}')" = 1 ] && sed -n "${r}p" "$ui_tmp/screen" | grep -q "^  p .*▶25000 "; then
    t_ok "the cursor is visible in p's row, and the row is marked"
else t_not_ok "the cursor is visible in p's row, and the row is marked" "cursor row $r, flag $(ui_pane '#{cursor_flag}')" "$(ui_dump)"; fi
# the cursor stands after the value: typing goes on there
if [ "$(ui_pane '#{cursor_x}')" -eq "$(( $(row p | sed 's/▶.*//' | wc -m) + 5 ))" ]; then
    t_ok "the cursor stands after p's value"
else t_not_ok "the cursor stands after p's value" "x $(ui_pane '#{cursor_x}')" "$(row p)"; fi
if [ "$(grep -c "▶" "$ui_tmp/screen")" -eq 1 ]; then t_ok "only one row is marked"
else t_not_ok "only one row is marked" "$(ui_dump)"; fi

# ---- an invalid entry: its reason and the description together -----------------
ui_field e >/dev/null
ui_type 1.5
ui_keys Enter
ui_expect "e = 1.5 is refused with its reason in full, after the field's description" \
    "^e: eccentricity  |  e = 1\.5 is out of range: allowed 0 <= e < 1$"
# a long label gives way to the reason, not the reverse
ui_field S0 >/dev/null 2>&1 || ui_field s0 >/dev/null
ui_type 25
ui_keys Enter
ui_expect "a long label is cut before the reason, which stays whole" \
    "^s0: initial Greenwich.*…  |  s0 = 25 is out of range: allowed 0 <= s0 <= 24 h$"
ui_keys F2
ui_wait "^  S0 .*18 " >/dev/null

# ---- typing through a resize ---------------------------------------------------
ui_field p >/dev/null
ui_type 2600
ui_wait "▶2600 " >/dev/null
tm resize-window -t ui -x 100 -y 30
if ui_wait_layout 30 "▶2600 "; then t_ok "a resize while typing keeps the text typed into p"
else t_not_ok "a resize while typing keeps the text typed into p" "$(ui_dump)"; fi
ui_type 0
tm resize-window -t ui -x 80 -y 24
ui_wait_layout 24 "▶26000 " >/dev/null
ui_keys Tab
ui_expect "the typing goes on after the resize: p = 26000 is taken" "^\* p .*26000 "
ui_field p >/dev/null
ui_type 3
ui_keys Left Left
tm resize-window -t ui -x 90 -y 26
ui_wait_layout 26 "▶3 " >/dev/null
ui_type 1
ui_keys Tab
ui_expect "the cursor keeps its place in the text through a resize" "^\* p .*13 "
ui_field p >/dev/null
ui_keys F2
ui_wait "^  p .*25000 " >/dev/null
tm resize-window -t ui -x 80 -y 24
ui_wait_layout 24 "variant 7 of 20" >/dev/null

# ---- the session: the method and the invalid edit across a restart -------------
ui_keys F10
ui_expect "quitting asks about the unexported edit" "not exported in this session: 1"
ui_keys y
ui_wait_exit 10 >/dev/null
if grep -q "^method book$" "$sf" && grep -q "^set e 1\.5$" "$sf"; then
    t_ok "the session keeps the method and the invalid edit as typed"
else t_not_ok "the session keeps the method and the invalid edit as typed" "$(cat "$sf" 2>&1)"; fi
ui_start
ui_expect "the restart offers to continue with the edit" "^> Continue: Ground track of an Earth satellite, variant 7" 10
ui_keys Enter
ui_expect "the restart restores the F7 method" "|  the book's method ("
ui_expect "the invalid edit is back, marked, with its reason" "^! e .*1\.5 .*allowed 0 <= e < 1"
ui_keys F5
ui_expect "the run stays off until it is corrected" "Cannot run: e = 1\.5 is out of range"

# ---- quitting asks about the restored edits too ---------------------------------
ui_keys F10
ui_expect "quitting asks about the edits restored from the last session" \
    "not exported in this session: 1"
ui_keys n
ui_gone "Quit trajlab?" >/dev/null
if ! ui_dead && ui_wait "variant 7 of 20"; then t_ok "n keeps trajlab running"; else t_not_ok "n keeps trajlab running" "$(ui_dump)"; fi
ui_field e >/dev/null
ui_type 0.3
ui_keys Enter
ui_wait "^\* e .*0\.3 " >/dev/null
ui_keys F10
ui_expect "a corrected restored edit still counts" "not exported in this session: 1"
ui_keys y
if ui_wait_exit 10 && [ "$ui_status" = 0 ]; then t_ok "y quits"; else t_not_ok "y quits" "$(ui_dump)"; fi
if grep -q "^set e 0\.2999" "$sf" && grep -q "^method book$" "$sf"; then t_ok "the corrected edit is saved"
else t_not_ok "the corrected edit is saved" "$(cat "$sf")"; fi

# ---- the table path's field: typing through a resize --------------------------
rm -f "$sf"
ui_start
ui_wait "Chapter 1" 10 >/dev/null
ui_select "Task  *Planar entry with a roll program" >/dev/null
ui_keys Enter
ui_wait "Task, section 4\.4" >/dev/null
ui_keys Enter
ui_wait "variant 1 of 20" >/dev/null
ui_keys F4
ui_wait "Table input of Task 4\.4" >/dev/null
ui_type "/tmp/ab"
ui_wait "/tmp/ab" >/dev/null
tm resize-window -t ui -x 100 -y 30
ui_wait_layout 30 "/tmp/ab" >/dev/null
ui_type "cd"
if ui_wait "/tmp/abcd"; then t_ok "the table path's field: the typing goes on after a resize"
else t_not_ok "the table path's field: the typing goes on after a resize" "$(ui_dump)"; fi
ui_keys F10
ui_wait_exit 10 >/dev/null

# ---- a choice in Russian: its option's name translated, a pick list ----------
rm -f "$sf"
ui_start LANGUAGE=ru
ui_wait "Глава 1" 10 >/dev/null
ui_select "[[]ascent]" >/dev/null
ui_keys Enter
ui_wait "  >  варианты" >/dev/null
ui_keys Enter
ui_wait "  >  параметры" >/dev/null
if ui_field gmodel; then t_ok "ru: Tab reaches the gravity model"
else t_not_ok "ru: Tab reaches the gravity model" "$(ui_dump)"; fi
ui_expect "ru: the choice shows its option's Russian name" "^  g .*▶центральное .*центральное поле"
ui_expect "ru: the status line lists the options by their Russian names" \
    "^gmodel: .*(центральное, плоское, выкл\.)"
ui_keys Right
ui_expect "ru: Right takes the next option, by name, marked edited" "^\* g .*▶плоское "
ui_keys Enter
ui_expect "ru: Enter opens the pick list, its names in Russian" "> плоское  *плоскопараллельное поле"
ui_keys Down Enter
ui_expect "ru: the list takes the option chosen" "^\* g .*▶выкл\. "
ui_keys F10
ui_wait "y: " >/dev/null
ui_keys y
ui_wait_exit 10 >/dev/null
if grep -q "^set gmodel off$" "$sf"; then t_ok "ru: the session keeps the option's English name"
else t_not_ok "ru: the session keeps the option's English name" "$(cat "$sf")"; fi

t_done
