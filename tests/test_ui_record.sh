#!/bin/sh
# "save record" (R) on the results screen: the record goes into the export
# directory, the status line says where, and trajlab replay recomputes it
# item by item (exit 0); its results are those of the batch command's
# record of the same variant (run --record), line for line. After an
# export of these results (e, with one figure unchecked) the record lists
# each file written with its SHA-256, as sha256sum says, and replay checks
# them (exit 0); after an exported file is edited, the record saved then
# has its new digest and replay names the file that differs (exit 1).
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
# ---- an export, then the record lists its files ----
out="$ui_tmp/work/trajlab-out"
ui_type e
ui_expect "e opens the export" "Directory  *\./trajlab-out/"
ui_keys Tab
ui_keys Down
ui_keys Space
ui_expect "the heat figure is unchecked" "\[ \] heat "
ui_keys Enter
ui_expect "Enter writes the files" "Written (" 30
ui_keys Escape
ui_expect "Esc goes back to the results" "R Record" 10
ui_keys R
ui_expect "the record is saved again" "Record saved: \./trajlab-out/entry-v2\.record" 10
nfiles=$(ls "$out" | grep -v '\.record$' | wc -l)
nrec=$(grep -c '^file	' "$rec")
ok=1
for f in $(ls "$out" | grep -v '\.record$'); do
    want=$(sha256sum "$out/$f" | cut -d' ' -f1)
    grep -q "^file	$f	$want" "$rec" || { ok=0; bad=$f; }
done
[ "$nrec" -eq "$nfiles" ] && [ "$nfiles" -ge 7 ] && [ "$ok" -eq 1 ] &&
    t_ok "the record lists the $nfiles exported files with their SHA-256" ||
    t_not_ok "the record lists the exported files with their SHA-256" "$nrec of $nfiles, $bad" "$(grep -v '^param' "$rec" | head -n 12)"
grep -q '^export	png	portable	lang=en figures=load,hv,ground,ablation$' "$rec" &&
    t_ok "the record says the export's format and figures" ||
    t_not_ok "the record says the export's format and figures" "$(grep '^export' "$rec")"
"$tl" replay "$rec" >"$ui_tmp/replay" 2>&1
st=$?
[ "$st" -eq 0 ] && grep -q "^all [0-9]* items match" "$ui_tmp/replay" && grep -q "entry-v2-load\.png" "$ui_tmp/replay" &&
    t_ok "trajlab replay checks the files and passes" ||
    t_not_ok "trajlab replay checks the files and passes" "status $st" "$(cat "$ui_tmp/replay")"
echo "1,2,3" >>"$out/entry-v2.csv"
ui_keys R
sleep 0.5
ui_expect "the record is saved after the edit" "Record saved" 10
"$tl" replay "$rec" >"$ui_tmp/replay" 2>&1
st=$?
[ "$st" -eq 1 ] && grep "entry-v2\.csv" "$ui_tmp/replay" | grep -q "SHA-256 recorded" &&
    t_ok "after an exported file is edited, replay names it (exit 1)" ||
    t_not_ok "after an exported file is edited, replay names it (exit 1)" "status $st" "$(cat "$ui_tmp/replay")"
# a report writes the files again, captioned: the record is of that export
ui_type r
ui_expect "r writes the report" "Report written:" 30
ui_keys R
sleep 0.5
ui_expect "the record is saved after the report" "Record saved" 10
grep -q '^export	png	portable	lang=en caption$' "$rec" && ! grep -q '^file	.*-report\.' "$rec" &&
    [ "$(grep -c '^file	' "$rec")" -ge 9 ] &&
    t_ok "after a report the record lists its captioned files (not the Markdown and PDF)" ||
    t_not_ok "after a report the record lists its captioned files" "$(grep '^export\|^file' "$rec")"
"$tl" replay "$rec" >"$ui_tmp/replay" 2>&1 && t_ok "and its replay passes" ||
    t_not_ok "and its replay passes" "$(cat "$ui_tmp/replay")"
ui_keys F10
ui_wait_exit 10 && [ "$ui_status" = 0 ] && t_ok "F10 quits" || t_not_ok "F10 quits" "$(ui_dump)"
t_done
