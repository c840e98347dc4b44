#!/bin/sh
# The interface's status line shows a user's control bytes escaped (issue
# 14): a session whose table path holds ESC [ 3 1 m says "Table dropped"
# with the path as x\x1b[31m.csv, never the raw escape (which the terminal
# would obey) nor ncurses' ^[ (which differs from the CLI's messages).
# SIGHUP (the SSH session closes) as the export begins: the interface
# saves its session and leaves no temporary file or staging directory in
# the export directory (the export ends whole, or writes nothing).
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

rm -f "$sf"
out="$ui_tmp/work/trajlab-out"
ui_start
ui_open_lab ascent 1 >/dev/null
ui_keys F5
ui_wait "Done in" 30 >/dev/null
ui_type e
ui_wait "Directory  *\./trajlab-out/" 10 >/dev/null
ui_keys Enter
i=0
while [ $i -lt 200 ] && [ ! -d "$out" ]; do sleep 0.01; i=$((i + 1)); done
kill -HUP "$(ui_pid)"
if ui_wait_exit 20 && [ "$ui_status" = 129 ]; then t_ok "SIGHUP during the export ends trajlab (129)"
else t_not_ok "SIGHUP during the export ends trajlab (129)" "status '$ui_status'" "$(ui_dump)"; fi
grep -q "^problem ascent$" "$sf" 2>/dev/null && t_ok "the session is saved after SIGHUP" \
    || t_not_ok "the session is saved after SIGHUP" "$(cat "$sf" 2>&1)"
left=$(ls -A "$out" 2>/dev/null | grep -v '^ascent-v1\(-[a-z0-9]*\)*\.\(csv\|png\)$')
n=$(ls -A "$out" 2>/dev/null | wc -l)
whole=$("$tl" run ascent --variant 1 --out "$ui_tmp/cli" | grep -c '^wrote')
[ -z "$left" ] && { [ "$n" -eq 0 ] || [ "$n" -eq "$whole" ]; } \
    && t_ok "no temporary file is left by the export ($n files)" \
    || t_not_ok "no temporary file is left by the export ($n files)" "$left"
t_done
