#!/bin/sh
# The interface's report (issue 13): r on the results screen writes the lab
# report (Markdown and PDF) with its captioned figures into the export
# directory and says which files it wrote; the files are the ones the batch
# command `trajlab report` writes for the same variant (the same Markdown,
# apart from nothing: one code builds both).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"
export SOURCE_DATE_EPOCH=1798000000
ui_env="SOURCE_DATE_EPOCH=1798000000"

ui_start
ui_wait "Chapter 1" 10 >/dev/null
ui_select "Lab  *Ground track of an Earth satellite" >/dev/null
ui_keys Enter
ui_wait "No\." >/dev/null
ui_type 7
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
ui_keys F5
ui_wait "period T" 20 >/dev/null
ui_keys r
ui_expect "r on the results says which report it wrote" \
    "Report written: \./trajlab-out/groundtrack-v7-report\.md and \.pdf" 20
out="$ui_tmp/work/trajlab-out"
t_check "the Markdown report is there" test -s "$out/groundtrack-v7-report.md"
t_check "the PDF report is there" test -s "$out/groundtrack-v7-report.pdf"
t_check "the captioned map is there" ui_png "$out/groundtrack-v7-map.png"
grep -aq "variant 7" "$out/groundtrack-v7-map.png" && t_ok "the map's title says the variant" ||
    t_not_ok "the map's title says the variant" "$(ls "$out")"
"$tl" report groundtrack --variant 7 --out "$ui_tmp/cli" >/dev/null 2>&1
cmp -s "$out/groundtrack-v7-report.md" "$ui_tmp/cli/groundtrack-v7-report.md" &&
    t_ok "the interface's report is the batch command's" ||
    t_not_ok "the interface's report is the batch command's" \
        "$(diff "$out/groundtrack-v7-report.md" "$ui_tmp/cli/groundtrack-v7-report.md" | head)"
ui_keys F1
ui_expect "the help lists r" "r  *write the lab report"
ui_keys Escape
ui_keys q
t_done
