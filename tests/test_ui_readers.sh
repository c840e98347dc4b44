#!/bin/sh
# The session file as a reader, in the terminal interface (issue 14),
# driven through tmux:
#   (a) a session file that is a link to /dev/zero, or a FIFO: the
#       interface starts at once, says why the session was not read, and
#       SIGTERM ends it;
#   (b) a session cut off in "set e 0." (of "set e 0.5") restores no e = 0,
#       and an edit out of range (p = 2e6 km) is not restored: the status
#       line lists both;
#   (c) the export directory "~/out" (from that session) is $HOME/out, and
#       no directory named "~" appears;
#   (d) a state directory that cannot be made is said at the start, and
#       not again on stderr at the exit;
#   (e) "~/roll.csv" typed in the table screen (F4) is $HOME/roll.csv.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

sd="$ui_state/trajlab"
mkdir -p "$sd"

# ---- (a) /dev/zero and a FIFO ----------------------------------------------
ln -s /dev/zero "$sd/session"
ui_start
ui_expect "session -> /dev/zero: the main menu is up" "Chapter 1\. Launch vehicle" 10
ui_expect "session -> /dev/zero: the status line says the session was not read" \
    "The last session could not be read: .*session"
tm resize-window -t ui -x 200 2>/dev/null
ui_expect "session -> /dev/zero: ... because it is not a regular file" \
    "not a regular file (a character device)"
kill -TERM "$(ui_pid)"
if ui_wait_exit 10; then t_ok "session -> /dev/zero: SIGTERM ends the interface"
else t_not_ok "session -> /dev/zero: SIGTERM ends the interface" "$(ui_dump)"; fi

rm -f "$sd/session"
mkfifo "$sd/session"
ui_start
ui_expect "session FIFO: the main menu is up (the start does not block)" "Chapter 1\. Launch vehicle" 10
tm resize-window -t ui -x 200 2>/dev/null
ui_expect "session FIFO: the status line says it is a FIFO" "not a regular file (a FIFO)"
ui_keys F10
ui_wait_exit 10 || t_not_ok "session FIFO: F10 quits" "$(ui_dump)"
rm -f "$sd/session"

# ---- (b) a cut-off line and an invalid edit ---------------------------------
printf 'trajlab-session 1\nproblem groundtrack\nvariant 7\nset p 2000000\nexport-dir ~/out\nset e 0.' \
    >"$sd/session"
ui_start
ui_expect "cut session: the interface starts with the session to continue" "Continue: .*variant 7" 10
tm resize-window -t ui -x 200 2>/dev/null
ui_expect "cut session: the status line lists the cut-off line" \
    'Not restored from the last session: "set e 0\." (cut off)'
tm resize-window -t ui -x 80 2>/dev/null
ui_wait_layout 24 "Continue:" >/dev/null
ui_keys Enter
ui_expect "cut session: Enter opens the form of variant 7" "variant 7 of 20"
ui_expect "cut session: e is the variant's 0.05, not 0" "eccentricity  *0\.05 "
# an edit out of range comes back as it was left: marked, with its reason
ui_expect "cut session: p = 2000000 is back, invalid, with its reason" \
    "^! p .*2000000 .*allowed 0 < p <= 1"
ui_field p >/dev/null
ui_keys F2
ui_expect "cut session: F2 sets p back to the variant's 25000 km" "focal parameter  *\( \|▶\)25000  *km"

# ---- (c) "~/out" as the export directory ------------------------------------
ui_keys F5
ui_expect "the run shows the summary" "perigee radius r_p" 20
ui_type e
ui_expect "the export screen has the session's ~/out" "Directory  *~/out"
ui_keys Enter
ui_expect "the export writes into \$HOME/out" "$ui_tmp/home/out/groundtrack-v7" 30
if ui_png "$ui_tmp/home/out/groundtrack-v7-map.png" && [ ! -e "$ui_tmp/work/~" ]; then
    t_ok 'the PNG is in $HOME/out and there is no directory "~"'
else t_not_ok 'the PNG is in $HOME/out and there is no directory "~"' "$(ls -la "$ui_tmp/work" "$ui_tmp/home" 2>&1)"; fi
ui_keys F10
ui_wait_exit 10 || t_not_ok "F10 quits after the export" "$(ui_dump)"

# ---- (d) a state directory that cannot be made ------------------------------
: >"$ui_tmp/plain"
# trajlab's stderr into a file: what it says after the exit
printf '#!/bin/sh\nexec "$@" 2>"%s"\n' "$ui_tmp/stderr" >"$ui_tmp/wrap"
chmod +x "$ui_tmp/wrap"
saved_wrap=$ui_wrap
ui_wrap="$ui_tmp/wrap $ui_wrap"
ui_start "XDG_STATE_HOME='$ui_tmp/plain'"
ui_wrap=$saved_wrap
ui_expect "unwritable state: the main menu is up" "Chapter 1\. Launch vehicle" 10
tm resize-window -t ui -x 200 2>/dev/null
ui_expect "unwritable state: said at the start, with the directory" \
    "This session will not be kept: $ui_tmp/plain/trajlab: Not a directory"
ui_keys F10
if ui_wait_exit 10; then
    if [ -s "$ui_tmp/stderr" ]; then
        t_not_ok "unwritable state: not said again on stderr after the exit" "$(cat "$ui_tmp/stderr")"
    else t_ok "unwritable state: not said again on stderr after the exit"; fi
else t_not_ok "unwritable state: F10 quits" "$(ui_dump)"; fi
# ---- (e) "~/roll.csv" typed as the table of task 4.4 (F4) --------------------
rm -rf "$sd"
printf 't [min],roll [deg]\n0,45\n20,45\n' >"$ui_tmp/home/roll.csv"
ui_start
ui_wait "Chapter 1\." 10 >/dev/null
if ui_select "Task  *Planar entry with a roll program"; then t_ok "the cursor reaches task 4.4"
else t_not_ok "the cursor reaches task 4.4" "$(ui_dump)"; fi
ui_keys Enter
ui_wait "Task, section 4\.4" >/dev/null
ui_keys Enter
ui_wait "variant 1 of 20" >/dev/null
ui_keys F4
ui_wait "Table input of Task 4\.4" >/dev/null
ui_type "~/roll.csv"
ui_keys Enter
ui_expect "F4: ~/roll.csv is \$HOME/roll.csv (t in minutes)" "Table loaded: ~/roll\.csv (2 rows)"
ui_keys F10
ui_wait_exit 10 || t_not_ok "F10 quits after the table" "$(ui_dump)"
t_done
