#!/bin/sh
# "save record" (R) on the results screen: the record goes into the export
# directory, the status line says where, and trajlab replay recomputes it
# item by item (exit 0); its results are those of the batch command's
# record of the same variant (run --record), line for line.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

ui_start
ui_open_lab entry 2 || t_not_ok "the form of entry opens" "$(ui_dump)"
ui_expect "the form of entry, variant 2" "variant 2 of"
ui_keys F5
ui_expect "the run shows the results" "^ *maximum load factor n_max (4\.2)  *[0-9]" 20
ui_grab
tail -n 1 "$ui_tmp/screen" | grep -q "R Record" && t_ok "the key line offers R Record" ||
    t_not_ok "the key line offers R Record" "$(tail -n 1 "$ui_tmp/screen")"
ui_keys R
ui_expect "the status line says where the record is" "Record saved: \./trajlab-out/entry-v2\.record" 10
rec="$ui_tmp/work/trajlab-out/entry-v2.record"
[ -s "$rec" ] && t_ok "the record is in the export directory" || t_not_ok "the record is in the export directory" "$(ls -R "$ui_tmp/work")"
"$tl" replay "$rec" >"$ui_tmp/replay" 2>&1
st=$?
[ "$st" -eq 0 ] && grep -q "^all [0-9]* items match" "$ui_tmp/replay" && t_ok "trajlab replay of it passes" ||
    t_not_ok "trajlab replay of it passes" "status $st" "$(cat "$ui_tmp/replay")"
"$tl" run entry --variant 2 --record "$ui_tmp/cli.record" >/dev/null 2>&1
if [ -s "$ui_tmp/cli.record" ] && [ "$(grep '^result	' "$rec")" = "$(grep '^result	' "$ui_tmp/cli.record")" ] &&
    [ "$(grep '^param	' "$rec")" = "$(grep '^param	' "$ui_tmp/cli.record")" ]; then
    t_ok "its values and results are those of run --record"
else
    t_not_ok "its values and results are those of run --record" "$(diff "$rec" "$ui_tmp/cli.record" | head -n 6)"
fi
ui_keys F10
ui_wait_exit 10 && [ "$ui_status" = 0 ] && t_ok "F10 quits" || t_not_ok "F10 quits" "$(ui_dump)"
t_done
