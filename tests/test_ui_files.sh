#!/bin/sh
# The interface's status line shows a user's control bytes escaped (issue
# 14): a session whose table path holds ESC [ 3 1 m says "Table dropped"
# with the path as x\x1b[31m.csv, never the raw escape (which the terminal
# would obey) nor ncurses' ^[ (which differs from the CLI's messages).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

sf="$ui_state/trajlab/session"
mkdir -p "$ui_state/trajlab"
printf 'trajlab-session 1\nproblem entry2d\nvariant 1\ntable %s/x\033[31m.csv\nformat png\n' \
    "$ui_tmp" >"$sf"
ui_start
ui_expect "a session's table path with ESC: the status line shows it as \\x1b" \
    'Table dropped: .*x\\x1b\[31m\.csv' 10
ui_grab_e
if grep -q "$(printf '\033')\[31m\.csv" "$ui_tmp/screen_e"; then
    t_not_ok "the escape is not passed to the terminal" "$(cat -v "$ui_tmp/screen_e" | tail -n 3)"
else t_ok "the escape is not passed to the terminal"; fi
ui_keys F10
ui_wait "Quit trajlab?" 2 >/dev/null && ui_keys y
ui_wait_exit 10 >/dev/null
t_done
