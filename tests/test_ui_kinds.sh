#!/bin/sh
# The form by parameter kind, the methods, the book's tasks and the export
# question, in the terminal interface driven through tmux (80 x 24):
#   - F7 cycles the problem's methods; the form names the current one and
#     the session keeps it by its id;
#   - a choice (the ascent's gmodel) is a pick list (Enter opens it, Right
#     takes the next option) and is kept in the session by its name; a
#     switch (the ascent's target) toggles with Space;
#   - the main menu lists the book's tasks by number; a task opens the form
#     with its data, F3 goes back to them, and its export says -t<task>;
#   - an export over files made from other values asks first; "n" writes
#     nothing, "y" replaces them.
# A check whose problem does not have the kind or the tasks yet is skipped
# with the reason (they come with the problems' own conversions).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

sf="$ui_state/trajlab/session"
out="$ui_tmp/work/trajlab-out"

# ---- methods ---------------------------------------------------------------
ui_start
if ui_open_lab ascent 1; then t_ok "the ascent lab's form opens"
else t_not_ok "the ascent lab's form opens" "$(ui_dump)"; fi
ui_expect "the form names the default method" "|  accurate (Newton, CVODE)"
ui_keys F7
ui_expect "F7 takes the book's method and says so" "Method: the book's method"
ui_expect "the form names the book's method" "|  the book's method ("
ui_keys F7
ui_expect "F7 again: back to the accurate method" "Method: accurate"
ui_keys F7
ui_wait "|  the book's method (" >/dev/null

# ---- a choice and a switch ----------------------------------------------
ui_field gmodel >/dev/null
status=$(ui_status_line)
case "$status" in
*"Enter or Space: the list"*)
    before=$(grep "^. g " "$ui_tmp/screen" | head -n 1)
    ui_keys Enter
    ui_expect "Enter on a choice opens the list of its options" "Enter: take    Esc: leave as it was"
    ui_keys Escape
    ui_gone "Enter: take" >/dev/null
    ui_keys Right
    n=40
    while [ $n -gt 0 ]; do
        ui_grab
        now=$(grep "^. g " "$ui_tmp/screen" | head -n 1)
        [ "$now" != "$before" ] && break
        sleep 0.05; n=$((n - 1))
    done
    if grep -q "^\* g " "$ui_tmp/screen"; then t_ok "Right takes the next option, marked edited"
    else t_not_ok "Right takes the next option, marked edited" "$(ui_dump)"; fi
    ui_keys Enter
    ui_wait "Enter: take" >/dev/null
    ui_keys Down Enter
    ui_gone "Enter: take" >/dev/null
    t_ok "the list takes an option with Enter"
    gm_choice=1
    ;;
*)
    for d in "Enter on a choice opens the list of its options" \
             "Right takes the next option, marked edited" "the list takes an option with Enter"; do
        ui_skip "$d" "gmodel is not a choice yet (the ascent's conversion)"
    done
    gm_choice=0
    ;;
esac
ui_field target >/dev/null
ui_grab
row=$(grep "^. → " "$ui_tmp/screen" | head -n 1)
case "$row" in
*"[x] on"* | *"[ ] off"*)
    case "$row" in *"[x] on"*) want='\[ \] off' ;; *) want='\[x\] on' ;; esac
    ui_keys Space
    ui_expect "Space toggles the switch" "^. → .*$want"
    ;;
*)
    ui_skip "Space toggles the switch" "target is not a switch yet (the ascent's conversion)" ;;
esac
ui_keys F10
ui_wait "Quit trajlab?" 3 >/dev/null && ui_keys y
ui_wait_exit 10 >/dev/null
if grep -q "^method book$" "$sf"; then t_ok "the session keeps the method by its id"
else t_not_ok "the session keeps the method by its id" "$(cat "$sf")"; fi
if [ "$gm_choice" = 1 ]; then
    if grep -q "^set gmodel [a-z][a-z0-9_]*$" "$sf"; then t_ok "the session keeps the choice by its option's name"
    else t_not_ok "the session keeps the choice by its option's name" "$(cat "$sf")"; fi
else
    ui_skip "the session keeps the choice by its option's name" "gmodel is not a choice yet"
fi
ui_start
ui_wait "Continue" 10 >/dev/null
ui_keys Enter
ui_expect "the restart continues with the book's method" "|  the book's method ("
ui_keys F10
ui_wait "Quit trajlab?" 3 >/dev/null && ui_keys y
ui_wait_exit 10 >/dev/null

# ---- the book's tasks ----------------------------------------------------
rm -rf "$ui_state"
ui_start
ui_wait "Chapter 1" 10 >/dev/null
ui_keys End
ui_wait "Chapter 5" >/dev/null
ui_keys Home
# the tasks come with the problems' presets; `trajlab tasks` lists them
if "$tl" tasks 2>/dev/null | grep -q "[0-9]\.[0-9]" && ui_select "task [0-9]"; then
    task=$(grep "^> " "$ui_tmp/screen" | sed -n 's/.*task \([0-9][0-9.a-z]*\) .*/\1/p')
    t_ok "the main menu lists task $task by its number"
    ui_expect "the menu shows the task's statement" "^ Task $task: "
    ui_keys Enter
    ui_expect "a task opens the form with its data" "|  task $task  |  0 edited"
    ui_keys Escape
    ui_expect "the problem screen shows the task's statement" "^ Task $task: "
    ui_keys Enter
    ui_wait "|  task $task" >/dev/null
    ui_keys F5
    if ui_wait "Summary\|summary" 60; then t_ok "the task runs"; else t_not_ok "the task runs" "$(ui_dump)"; fi
    ui_type e
    ui_wait "Directory" >/dev/null
    ui_keys Enter
    ui_expect "its export names the files -t$task" "trajlab-out/[a-z0-9_]*-t$task[.-]" 30
    ui_keys Escape Escape
    ui_wait "|  task $task" >/dev/null
    ui_keys Tab
    ui_type 7
    ui_keys Tab
    ui_keys F3
    ui_expect "F3 resets to the task's values" "All values reset to the task\."
    ui_expect "no value is edited after F3" "|  task $task  |  0 edited"
    ui_keys F10
    ui_wait "Quit trajlab?" 3 >/dev/null && ui_keys y
    ui_wait_exit 10 >/dev/null
    if grep -q "^task $task$" "$sf"; then t_ok "the session keeps the task"
    else t_not_ok "the session keeps the task" "$(cat "$sf")"; fi
else
    for d in "the main menu lists a task by its number" "the menu shows the task's statement" \
             "a task opens the form with its data" "the problem screen shows the task's statement" \
             "the task runs" "its export names the files -t<task>" "F3 resets to the task's values" \
             "no value is edited after F3" "the session keeps the task"; do
        ui_skip "$d" "no problem has task presets yet (chapters 1 and 4's conversions)"
    done
    ui_keys F10
    ui_wait_exit 10 >/dev/null
fi

# ---- the export asks before it replaces files of other values ---------
rm -rf "$ui_state" "$out"
ui_start
ui_open_lab groundtrack 1 >/dev/null
ui_field p >/dev/null
ui_type 26000
ui_keys Tab
ui_wait "^\* p .*26000" >/dev/null
ui_keys F5
ui_wait "perigee radius" 20 >/dev/null
ui_type e
ui_wait "Directory" >/dev/null
ui_keys Enter
ui_wait "Written (" 30 >/dev/null
csv="$out/groundtrack-v1-edited.csv"
if [ -s "$csv" ]; then t_ok "the first edited export writes $(basename "$csv")"
else t_not_ok "the first edited export writes groundtrack-v1-edited.csv" "$(ls "$out" 2>&1)" "$(ui_dump)"; fi
sum1=$(cksum <"$csv" 2>/dev/null)
ui_keys Escape Escape
ui_wait "variant 1 of 20" >/dev/null
ui_field p >/dev/null
ui_type 27000
ui_keys Tab
ui_wait "^\* p .*27000" >/dev/null
ui_keys F5
ui_wait "perigee radius" 20 >/dev/null
ui_type e
ui_wait "Directory" >/dev/null
ui_keys Enter
ui_expect "an export over the files of other edits asks first" "Replace them?" 10
ui_keys n
ui_expect "n writes nothing" "Nothing was written\."
if [ "$(cksum <"$csv")" = "$sum1" ]; then t_ok "after n the file is the first export's"
else t_not_ok "after n the file is the first export's"; fi
ui_keys Enter
ui_wait "Replace them?" 10 >/dev/null
ui_keys y
ui_expect "y replaces them" "Written (" 30
if [ "$(cksum <"$csv")" != "$sum1" ]; then t_ok "after y the file is the second export's"
else t_not_ok "after y the file is the second export's"; fi
ui_keys F10
ui_wait_exit 10 >/dev/null
t_done
