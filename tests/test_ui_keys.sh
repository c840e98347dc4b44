#!/bin/sh
# The keys a newcomer's terminal sends and the screens' key handling
# (issue 14, "The interface"), driven through tmux:
#   - TERM=dumb (no cursor addressing) is refused at once with exit 2 and
#     the batch commands named, never a garbled screen;
#   - under TERM=xterm, PuTTY's default keyboard sends F1-F4 as ESC [11~ ..
#     ESC [14~ and Home/End as ESC [1~ / ESC [4~ (not in the xterm entry):
#     the raw bytes are sent and each key's action must happen; every F key
#     of the form also has a Ctrl twin, listed in the help;
#   - at 80 columns the form's key line has every labelled key (F4 Table
#     and F7 Method too), in English and in Russian;
#   - the export's directory has an explicit edit mode: ? and q are keys
#     until typing starts, then text; "~/x" is $HOME/x for the export, the
#     report and the record;
#   - the running screen answers F1 and q with "Esc cancels" and says
#     "elapsed time";
#   - the results keep "Done in" after the export, and the table names the
#     highlighted column in full;
#   - the menu's chapter key lands on the chapter's first lab, n/N step
#     from lab to lab.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

# ui_raw HEX...: bytes as the terminal would send them (tmux -H: no key
# translation by tmux)
ui_raw() { tm send-keys -t ui -H "$@"; }
F1="1b 5b 31 31 7e" F2="1b 5b 31 32 7e" F3="1b 5b 31 33 7e" F4="1b 5b 31 34 7e"
HOME_="1b 5b 31 7e" END_="1b 5b 34 7e"

ui_quit() {
    pid=$(ui_pid)
    ui_keys F10
    ui_wait "Quit trajlab?" 2 >/dev/null && ui_keys y
    ui_wait_exit 10 >/dev/null || kill -KILL "$pid" 2>/dev/null
}
keyline() { ui_grab; tail -n 1 "$ui_tmp/screen"; }
highlighted() { ui_grab; grep "^> " "$ui_tmp/screen"; }

# ---- TERM=dumb: refused with the batch commands ------------------------------
ui_start TERM=dumb
if ui_wait_exit 5 && [ "$ui_status" = 2 ]; then t_ok "TERM=dumb: trajlab exits with status 2"
else t_not_ok "TERM=dumb: trajlab exits with status 2" "status '$ui_status'" "$(ui_dump)"; fi
tm capture-pane -p -J -S - -t ui >"$ui_tmp/said" 2>/dev/null
if grep -q "TERM=dumb) cannot move the cursor" "$ui_tmp/said"; then t_ok "TERM=dumb: the message says the terminal cannot move the cursor"
else t_not_ok "TERM=dumb: the message says the terminal cannot move the cursor" "$(cat "$ui_tmp/said")"; fi
if grep -q "trajlab run ID, trajlab help" "$ui_tmp/said"; then t_ok "TERM=dumb: the message names the batch commands"
else t_not_ok "TERM=dumb: the message names the batch commands" "$(cat "$ui_tmp/said")"; fi

# ---- the menu: chapter keys and n / N ---------------------------------------
ui_start
ui_wait "Chapter 1\." 10 >/dev/null
ui_type 1
if ui_wait "^> .*Lab  *[^ ].*\[ascent\]" 3; then t_ok "1 lands on chapter 1's lab (ascent), not on task 1.1"
else t_not_ok "1 lands on chapter 1's lab (ascent), not on task 1.1" "$(ui_dump)"; fi
ui_type 2
ui_expect "2 lands on chapter 2's first lab" "^> .*Lab  *[^ ]" 3
ui_type n
first=$(highlighted)
ui_type n
second=$(highlighted)
case "$first$second" in
*Lab*Lab*) [ "$first" != "$second" ] && t_ok "n steps from lab to lab" || t_not_ok "n steps from lab to lab" "'$first' '$second'" ;;
*) t_not_ok "n steps from lab to lab" "'$first' then '$second'" "$(ui_dump)" ;;
esac
ui_type N
sleep 0.3
if [ "$(highlighted)" = "$first" ] && [ "$first" != "$second" ]; then t_ok "N goes back to the previous lab"
else t_not_ok "N goes back to the previous lab" "$(ui_dump)"; fi
case "$(keyline)" in
*"n Next lab"*) t_ok "the menu's key line shows n Next lab" ;;
*) t_not_ok "the menu's key line shows n Next lab" "$(keyline)" ;;
esac
ui_quit

# ---- PuTTY's keys under TERM=xterm ---------------------------------------------
ui_start TERM=xterm
ui_wait "Chapter 1\." 10 >/dev/null
# PuTTY in UTF-8 mode ignores the VT100 line-drawing switch: lines must be
# Unicode box characters, never the "qqqq" of an ignored switch
ui_grab
if grep -q '────' "$ui_tmp/screen" && ! grep -q 'qqqqqqqq' "$ui_tmp/screen"; then
    t_ok "under TERM=xterm (UTF-8) the lines are drawn as ─, not qqqq"
else t_not_ok "under TERM=xterm (UTF-8) the lines are drawn as ─, not qqqq" "$(ui_dump)"; fi
ui_raw $END_
end_ok=0
ui_wait "^> .*\[lunar\]" 3 && end_ok=1
if [ $end_ok = 1 ]; then t_ok "PuTTY's End (ESC [4~) goes to the last line of the menu"
else t_not_ok "PuTTY's End (ESC [4~) goes to the last line of the menu" "$(ui_dump)"; fi
ui_raw $HOME_
if [ $end_ok = 1 ] && ui_wait "^> .*\[fram" 3; then t_ok "PuTTY's Home (ESC [1~) goes to the top"
else t_not_ok "PuTTY's Home (ESC [1~) goes to the top" "$(ui_dump)"; fi
ui_raw $F1
ui_expect "PuTTY's F1 (ESC [11~) opens the help" "help  >  Main menu" 3
ui_keys Escape
ui_wait "Chapter 1\." 3 >/dev/null
ui_select "Task  *Planar entry with a roll program" >/dev/null
ui_keys Enter
ui_wait "No\." >/dev/null
ui_keys Enter
ui_expect "the form of task 4.4 opens" "variant 1 of 20"
ui_field roll >/dev/null
ui_type 45
ui_keys Enter
ui_expect "roll = 45 is taken" "^\* γ  *roll angle.* 45  *deg"
ui_field roll >/dev/null
ui_raw $F2
ui_expect "PuTTY's F2 (ESC [12~) undoes the field" "^  γ  *roll angle.*[ ▶]30  *deg" 3
ui_field roll >/dev/null
ui_type 45
ui_keys Enter
ui_wait "^\* γ  *roll angle.* 45" >/dev/null
ui_raw $F3
ui_expect "PuTTY's F3 (ESC [13~) resets the fields" "All values reset to the variant\." 3
ui_raw $F4
ui_expect "PuTTY's F4 (ESC [14~) opens the table input" "Table input of Task 4\.4" 3
ui_keys Escape
ui_wait "variant 1 of 20" >/dev/null
# the Ctrl twins of the F keys
ui_field roll >/dev/null
ui_type 45
ui_keys Enter
ui_wait "^\* γ  *roll angle.* 45" >/dev/null
ui_field roll >/dev/null
ui_keys C-o
ui_expect "^O undoes the field (F2's twin)" "^  γ  *roll angle.*[ ▶]30  *deg" 3
ui_field roll >/dev/null
ui_type 45
ui_keys Enter
ui_keys C-d
ui_expect "^D resets the fields (F3's twin)" "All values reset to the variant\." 3
ui_keys C-t
ui_expect "^T opens the table input (F4's twin)" "Table input of Task 4\.4" 3
ui_keys C-g
ui_expect "^G opens the help, also from a path field" "help  >  Table input" 3
ui_keys Escape
ui_keys Escape
ui_wait "variant 1 of 20" >/dev/null
ui_keys C-g
ui_expect "the form's help lists F2 with ^O" "F2, ^O  *set this field back" 3
ui_expect "the form's help lists F4 with ^T" "F4, ^T  *load the problem's table" 3
ui_keys Escape
ui_quit

# ---- the form's key line at 80 columns -------------------------------------------
# keyline_has LANG-NAME KEY...: every KEY (as "F4 Table") is on the key line
keyline_has() {
    what=$1
    shift
    line=$(keyline)
    missing=
    for want in "$@"; do
        case "$line" in *"$want"*) ;; *) missing="$missing '$want'" ;; esac
    done
    echo "# $what: '$line'"
    if [ -z "$missing" ]; then t_ok "$what: the key line has every key"
    else t_not_ok "$what: the key line has every key" "missing:$missing" "key line: '$line'"; fi
}
ui_start
if ui_open_lab ascent 1; then t_ok "the ascent lab's form opens"
else t_not_ok "the ascent lab's form opens" "$(ui_dump)"; fi
keyline_has "ascent, 80 columns" "F1" "Help" "F5" "F2" "F3" "F6" "F7" "Method" "Esc" "F10"
ui_keys F5
ui_wait "Done in" 20 >/dev/null
ui_keys Escape
ui_wait "Sym  *Parameter" >/dev/null
ui_keys F10
ui_wait_exit 5 >/dev/null
ui_start
ui_wait "Continue:" 10 >/dev/null
ui_select "Task  *Planar entry with a roll program" >/dev/null
ui_keys Enter
ui_wait "No\." >/dev/null
ui_keys Enter
ui_wait "variant 1 of 20" >/dev/null
keyline_has "task 4.4, 80 columns" "F1 Help" "F5 Run" "F2 Undo" "F3 Reset" "F4 Table" "F10 Quit"
ui_quit
ui_lang_save=$ui_lang
ui_start LANGUAGE=ru "TRAJLAB_LOCALEDIR=$top_builddir/po"
ui_wait "Глава 1" 10 >/dev/null
ui_select "\[ascent\]" >/dev/null
ui_keys Enter
ui_wait "№" >/dev/null
ui_keys Enter
ui_wait "Обозн\|Сим\|Параметр" 5 >/dev/null
keyline_has "Russian ascent form, 80 columns" "F1" "F5" "F2" "F3" "F7" "Esc" "F10"
ui_quit

# ---- the running screen: F1 and q are answered, the time is elapsed time ------
ui_start
ui_open_lab ascent 1 >/dev/null
ui_field dt >/dev/null
ui_type 1e-3
ui_keys Tab
ui_wait "^\* .* 0\.001 *s " >/dev/null
ui_keys F7
ui_wait "|  the book's method (" >/dev/null
ui_keys F5
ui_wait "Computing: " 10 >/dev/null
ui_keys F1
ui_expect "F1 during a run says Esc cancels it" "The computation is running: Esc cancels it" 3
ui_expect "the running screen says elapsed time" "elapsed time [0-9.]* s"
ui_keys Escape
ui_wait "The run was cancelled" 10 >/dev/null
ui_keys F5
ui_wait "Computing: " 10 >/dev/null
ui_type q
ui_expect "q during a run says Esc cancels it" "The computation is running: Esc cancels it" 3
ui_keys Escape
ui_wait "The run was cancelled" 10 >/dev/null
ui_quit

# ---- the results: "Done in" stays; the highlighted column in full --------------
ui_start
ui_open_lab ascent 1 >/dev/null
ui_keys F5
ui_expect "the run says Done in" "Done in [0-9.]* s" 30
ui_type e
ui_wait "Directory" >/dev/null
ui_keys Escape
ui_expect "Done in is still there after the export screen" "Done in [0-9.]* s" 3
ui_type t
ui_expect "the table names its first column in full" "column 1 of [0-9]*: t" 3
# the series of the losses per stage: its "gravity [m/s]" was cut to 12 cells
i=0
while [ $i -lt 6 ]; do
    ui_grab
    grep -q "^losses ([0-9]/[0-9])" "$ui_tmp/screen" && break
    ui_type ">"
    sleep 0.2
    i=$((i + 1))
done
i=0
while [ $i -lt 30 ]; do
    ui_grab
    grep -q "^ column [0-9]* of [0-9]*: gravity," "$ui_tmp/screen" && break
    ui_keys Right
    sleep 0.1
    i=$((i + 1))
done
if grep -q "^ column [0-9]* of [0-9]*: gravity, gravity loss (1\.73) \[m/s\]" "$ui_tmp/screen"; then
    t_ok "Right reaches the gravity column, named in full with its unit"
else t_not_ok "Right reaches the gravity column, named in full with its unit" "$(ui_dump)"; fi
if grep -q "…" "$(sed -n 4,5p "$ui_tmp/screen" >"$ui_tmp/heads"; echo "$ui_tmp/heads")" ||
    ! grep -q "gravity" "$ui_tmp/heads"; then t_not_ok "the headers show gravity, uncut" "$(ui_dump)"
else t_ok "the headers show gravity, uncut"; fi

# ---- the export: an explicit edit mode; ~/x is $HOME/x -------------------------
ui_type e
ui_expect "the export opens with its directory, not editing" "(type to change it; ? and q are keys until you do)"
ui_type "?"
ui_expect "? opens the help on the export screen" "help  >  Export" 3
# the screen's help says how the directory is edited (the words may wrap)
ui_grab
if tr '\n' ' ' <"$ui_tmp/screen" | tr -s ' ' | grep -q "edited in a mode of its own"; then
    t_ok "the export's help describes the directory's edit mode"
else t_not_ok "the export's help describes the directory's edit mode" "$(ui_dump)"; fi
ui_keys Escape
ui_wait "Directory" >/dev/null
ui_keys C-u
ui_expect "^U starts the edit and says so" "(editing: keys are text" 3
ui_type "~/x?q"
ui_expect "while editing, ? and q are text" "Directory  *~/x?q" 3
ui_keys BSpace
ui_keys BSpace
ui_keys F1
ui_expect "F1 still opens the help while editing" "help  >  Export" 3
ui_keys Escape
ui_wait "Directory" >/dev/null
ui_type "/"
ui_expect "back from the help the edit goes on (the text is not replaced)" "Directory  *~/x/$" 3
ui_keys Enter
ui_expect "Enter ends the edit (nothing written yet)" "(type to change it;" 3
if [ ! -e "$ui_tmp/home/x" ]; then t_ok "ending the edit writes nothing"
else t_not_ok "ending the edit writes nothing"; fi
ui_keys Enter
ui_expect "Enter then writes the files" "Written (" 30
if ls "$ui_tmp/home/x/"ascent-v1*.csv >/dev/null 2>&1 && [ ! -e "$ui_tmp/work/~" ]; then
    t_ok "~/x is \$HOME/x (no directory named ~)"
else t_not_ok "~/x is \$HOME/x (no directory named ~)" "$(ls -la "$ui_tmp/home" "$ui_tmp/work" 2>&1)"; fi
ui_keys Escape
ui_wait "Summary" >/dev/null
ui_type R
ui_expect "R saves the record" "Record saved:" 10
if ls "$ui_tmp/home/x/"ascent-v1*.record >/dev/null 2>&1 && [ ! -e "$ui_tmp/work/~" ]; then
    t_ok "the record goes to \$HOME/x too"
else t_not_ok "the record goes to \$HOME/x too" "$(ui_dump)" "$(ls -la "$ui_tmp/work" 2>&1)"; fi
ui_keys Escape
ui_wait "Sym  *Parameter" >/dev/null
ui_keys F10
ui_wait_exit 5 >/dev/null
t_done
