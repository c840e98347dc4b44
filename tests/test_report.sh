#!/bin/sh
# trajlab report: the lab report pack. Every lab and every task of the
# book writes a Markdown report (with its figures beside it) and an A4
# PDF, in English and Russian; the PDF is read back with poppler
# (pdftotext, pdftoppm) and the values in it are those that `run --json`
# prints for the same run; captions name the variant.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/cli_lib.sh"
export SOURCE_DATE_EPOCH=1798000000 # 2026-12-23: the title block's date

if ! command -v pdftotext >/dev/null 2>&1 || ! command -v pdftoppm >/dev/null 2>&1; then
    echo "1..0 # SKIP poppler-utils (pdftotext, pdftoppm) not installed"
    exit 0
fi


# check_pack DIR WHAT: one .md and one .pdf; every figure the Markdown
# names exists; the PDF has A4 pages that all render; it names the
# variant or task (the word $3) and every figure caption of the Markdown.
check_pack() {
    dir=$1 what=$2 word=$3
    md=$(ls "$dir"/*-report.md 2>/dev/null) pdf=$(ls "$dir"/*-report.pdf 2>/dev/null)
    if [ -z "$md" ] || [ -z "$pdf" ]; then
        t_not_ok "$what: writes the Markdown and the PDF" "$(ls "$dir")"; return
    fi
    bad=""
    for f in $(grep -o '](\([^)]*\.png\))' "$md" | sed 's/^](//; s/)$//'); do
        [ -s "$dir/$f" ] || bad="$bad $f"
    done
    nfig=$(grep -c '^!\[' "$md")
    npng=$(ls "$dir"/*.png 2>/dev/null | wc -l)
    [ -z "$bad" ] && [ "$nfig" -eq "$npng" ] || bad="$bad (figures named $nfig, PNGs $npng)"
    pdftotext -layout "$pdf" "$tmp/pdf.txt" 2>"$tmp/pdferr" || bad="$bad pdftotext failed"
    tr -s ' \n' ' ' <"$tmp/pdf.txt" >"$tmp/pdf1.txt"
    grep -q -- "$word" "$tmp/pdf1.txt" || bad="$bad no '$word' in the PDF"
    # each caption as the PDF lays it out: compare without spaces
    tr -d ' \n' <"$tmp/pdf.txt" >"$tmp/pdf0.txt"
    grep '^\*\(Fig\|Рис\)\.' "$md" | sed 's/^\*//; s/\*$//' | while IFS= read -r cap; do
        c=$(printf '%s' "$cap" | tr -d ' ')
        grep -qF -- "$c" "$tmp/pdf0.txt" || echo "caption '$cap' not in the PDF"
    done >"$tmp/caps"
    [ -s "$tmp/caps" ] && bad="$bad $(cat "$tmp/caps")"
    pages=$(pdfinfo "$pdf" 2>/dev/null | sed -n 's/^Pages: *//p')
    pdfinfo "$pdf" 2>/dev/null | grep -q 'Page size: *595.27[0-9]* x 841.8[0-9]* pts (A4)' ||
        bad="$bad not A4"
    rm -f "$tmp"/page-*.ppm
    pdftoppm -r 20 "$pdf" "$tmp/page" 2>"$tmp/ppmerr" || bad="$bad pdftoppm failed"
    [ -s "$tmp/ppmerr" ] && bad="$bad pdftoppm: $(cat "$tmp/ppmerr")"
    [ "$(ls "$tmp"/page-*.ppm 2>/dev/null | wc -l)" -eq "${pages:-0}" ] ||
        bad="$bad rendered $(ls "$tmp"/page-*.ppm | wc -l) of ${pages:-?} pages"
    [ -z "$bad" ] && t_ok "$what: Markdown and PDF ($pages A4 pages) with its figures" ||
        t_not_ok "$what: Markdown and PDF with its figures" "$bad"
}

# ---- every lab (its first variant) and every book task, in both languages
for lang in en ru; do
    [ $lang = ru ] && vw="Вариант 1" || vw="Variant 1"
    for p in ascent groundtrack transfer navigation entry; do
        run "$tl" --lang $lang report $p --variant 1 --out "$tmp/$lang-$p"
        [ "$st" -eq 0 ] || t_not_ok "$lang $p: report exits 0" "$(cat "$tmp/err")"
        check_pack "$tmp/$lang-$p" "$lang lab $p variant 1" "$vw"
        rm -rf "$tmp/$lang-$p"
    done
    "$tl" tasks | awk '{print $2, $1}' >"$tmp/tasks"
    [ "$(wc -l <"$tmp/tasks")" -ge 30 ] && t_ok "tasks lists the book's tasks" ||
        t_not_ok "tasks lists the book's tasks" "$(cat "$tmp/tasks")"
    while read -r p t; do
        [ $lang = ru ] && tw="Задача $t" || tw="Task $t"
        run "$tl" --lang $lang report "$p" --task "$t" --out "$tmp/$lang-$p-$t"
        [ "$st" -eq 0 ] || t_not_ok "$lang $p task $t: report exits 0" "$(cat "$tmp/err")"
        check_pack "$tmp/$lang-$p-$t" "$lang $p task $t" "$tw"
        rm -rf "$tmp/$lang-$p-$t"
    done <"$tmp/tasks"
done

# ---- the entry lab (LAB 5), variant 5, in Russian: what PART 6 asks for
e5d="$tmp/entry5"
run "$tl" --lang ru report entry --variant 5 --student "Иванов И. И." --out "$e5d"
t_check "entry 5 ru: report exits 0" test "$st" -eq 0
pdftotext -layout "$e5d/entry-v5-report.pdf" "$tmp/e5.txt"
tr -s ' \n' ' ' <"$tmp/e5.txt" >"$tmp/e5"
for w in "Лабораторная работа № 5" "Вариант 5" "Студент: Иванов И. И." "Дата: 2026-12-23" \
    "Задание" "Исходные данные" "Метод" "Результаты" "Выводы" "Таблица 1." \
    "n_max" "δ" "Рис. 1." "вариант 5"; do
    grep -qF -- "$w" "$tmp/e5" && t_ok "entry 5 ru: the PDF has '$w'" ||
        t_not_ok "entry 5 ru: the PDF has '$w'" "$(head -c 2000 "$tmp/e5")"
done
# the results are those of `run` for the same variant (another path
# through the program): n_max, Q, δ, the flight time, to the 6 digits shown
"$tl" run entry --variant 5 --json >"$tmp/e5.json"
for q in n_max Q delta t_f; do
    v=$(sed 's/.*"'$q'": {"value": \([^,]*\),.*/\1/' "$tmp/e5.json")
    shown=$(printf '%.6g' "$v")
    grep -q -- "| $q | $shown |" "$e5d/entry-v5-report.md" && grep -qF -- " $q $shown " "$tmp/e5" &&
        t_ok "entry 5 ru: $q = $shown in the Markdown and the PDF" ||
        t_not_ok "entry 5 ru: $q = $shown in the Markdown and the PDF" "$(grep -- "$q" "$e5d/entry-v5-report.md")"
done
t_check "entry 5 ru: the flight time's label is there" grep -qF "время полёта до h_k" "$tmp/e5"
t_check "entry 5 ru: the heat's label is there" grep -qF "суммарное количество тепла Q" "$tmp/e5"
# the time-history table steps by the print interval: 0, 10, 20 ... s
rows=$(awk '/^\*Таблица 1\..*1 из/{on=1; next} /^\*/{on=0} on && /^\| [0-9]/{print $2}' \
    "$e5d/entry-v5-report.md" | head -n 5 | tr '\n' ' ')
[ "$rows" = "0 10 20 30 40 " ] && t_ok "entry 5: the table prints every 10 s" ||
    t_not_ok "entry 5: the table prints every 10 s" "first times: $rows"
# the figures are captioned in the PNG's title (its metadata) too
png=$(ls "$e5d"/entry-v5-*.png | head -n 1)
grep -aq "вариант 5" "$png" && t_ok "entry 5 ru: the PNG's title says 'вариант 5'" ||
    t_not_ok "entry 5 ru: the PNG's title says 'вариант 5'" "$png"

# ---- the ascent lab's table at 10 s, the transfer lab's sweep as it is
run "$tl" report ascent --variant 2 --out "$tmp/asc"
awk '/^\*Table 1\..*part 1 of/{on=1; next} /^\*/{on=0} on && /^\| [0-9]/{print $2}' "$tmp/asc/ascent-v2-report.md" >"$tmp/t"
# one row in each 10 s interval from the start (the first at or past each
# multiple of 10 s: the second stage's steps do not fall on them), and the
# end state last
last=$(tail -n 1 "$tmp/t")
gaps=$(awk 'NR > 1 && int($1 / 10) != k + 1 {print} {k = int($1 / 10)}' "$tmp/t" | sed '$d' | wc -l)
[ "$(head -n 1 "$tmp/t")" = 0 ] && [ "$gaps" -eq 0 ] && [ "$(wc -l <"$tmp/t")" -gt 40 ] &&
    t_ok "ascent: the table has one row every 10 s (to the end, t = $last s)" ||
    t_not_ok "ascent: the table has one row every 10 s" "$(tr '\n' ' ' <"$tmp/t")"

# ---- captions: run --caption, and edits named
run "$tl" run groundtrack --variant 7 --set e=0.3 --caption --out "$tmp/cap"
t_check "run --caption exits 0" test "$st" -eq 0
grep -aq "Ground track, variant 7, e = 0.3 (edited)" "$tmp/cap/groundtrack-v7-edited-map.png" &&
    t_ok "run --caption: the PNG's title says the variant and the edit" ||
    t_not_ok "run --caption: the PNG's title says the variant and the edit" \
        "$(grep -ao 'Ground track[^\"]*' "$tmp/cap/groundtrack-v7-edited-map.png" | head -n 1)"
run "$tl" run groundtrack --variant 7 --out "$tmp/nocap"
grep -aq "variant 7" "$tmp/nocap/groundtrack-v7-map.png" &&
    t_not_ok "run without --caption: no caption" || t_ok "run without --caption: no caption"
run "$tl" --lang ru run groundtrack --variant 7 --caption --out "$tmp/capru"
t_check "run --caption --lang ru: 'вариант 7' in the title" grep -aq "вариант 7" \
    "$tmp/capru/groundtrack-v7-map.png"
run "$tl" report groundtrack --task 2.4 --out "$tmp/gt" 2>/dev/null
run "$tl" report orbit --task 2.1 --set e=0.5 --out "$tmp/orb"
t_check "a task's report with an edit says so" grep -q "values edited" "$tmp/orb/orbit-t2.1-edited-report.md"

# a table input: named in the report and in the captions
printf 't [s],roll [deg]\n0,45\n1000,45\n' >"$tmp/roll45.csv"
run "$tl" report entry --variant 5 --table "$tmp/roll45.csv" --out "$tmp/tab"
t_check "report --table: the report names the table (2 rows)" \
    grep -q "Table input: 2 rows" "$tmp/tab/entry-v5-table-report.md"
t_check "report --table: the captions name the table input" \
    grep -q "variant 5, table input" "$tmp/tab/entry-v5-table-report.md"
expect 2 "nosuch.csv" "report --table: a missing file is refused by name" \
    "$tl" report entry --table "$tmp/nosuch.csv" --out "$tmp/x"

# ---- bad input: exit 2, the field named
expect 2 "unknown problem 'nosuch'" "report: an unknown problem is refused" \
    "$tl" report nosuch --out "$tmp/x"
expect 2 "variant" "report: a variant out of range is refused" \
    "$tl" report entry --variant 99 --out "$tmp/x"
grep -q -- "1 <= variant <= 20" "$tmp/err" && t_ok "report: the variant's message gives the range" ||
    t_not_ok "report: the variant's message gives the range" "$(cat "$tmp/err")"
expect 2 "--out DIR is required" "report: no --out is refused" "$tl" report entry --variant 5
expect 2 "--task and --variant" "report: --task with --variant is refused" \
    "$tl" report orbit --task 2.1 --variant 1 --out "$tmp/x"
expect 2 "sigma_x" "report: a value out of range names the field" \
    "$tl" report entry --set sigma_x=-1 --out "$tmp/x"
[ ! -e "$tmp/x" ] && t_ok "report: nothing is written on bad input" ||
    t_not_ok "report: nothing is written on bad input" "$(ls "$tmp/x")"
run "$tl" report --help
t_check "report --help shows the usage" grep -q "Usage: trajlab report ID --out DIR" "$tmp/out"
run "$tl" --lang ru report --help
t_check "report --help in Russian" grep -q "Использование: trajlab report" "$tmp/out"
missing=""
run "$tl" report --help
for o in $(grep -o -- '--[a-z]*' "$tmp/out" | sort -u); do
    grep -q -- "$(echo "$o" | sed 's/-/\\\\-/g')" "$top_srcdir/man/trajlab.1" || missing="$missing $o"
done
grep -q '^\.SH THE REPORT' "$top_srcdir/man/trajlab.1" || missing="$missing (the report section)"
[ -z "$missing" ] && t_ok "the man page has report and every option of report --help" ||
    t_not_ok "the man page has report and every option of report --help" "missing:$missing"

# the input table spells a symbol as the form does: the book's Cyrillic
# subscript in Russian, the Latin one in English (doc/glossary.md)
"$tl" --lang ru report ascent --variant 3 --out "$tmp/sym-ru" >/dev/null 2>&1
"$tl" report ascent --variant 3 --out "$tmp/sym-en" >/dev/null 2>&1
grep -q 'I_уд1' "$tmp"/sym-ru/*.md && ! grep -q 'I_sp1' "$tmp"/sym-ru/*.md &&
    grep -q 'I_sp1' "$tmp"/sym-en/*.md && ! grep -q 'I_уд' "$tmp"/sym-en/*.md &&
    t_ok "report: I_уд1 in Russian, I_sp1 in English" ||
    t_not_ok "report: I_уд1 in Russian, I_sp1 in English" "$(grep -ho 'I_[^ |]*' "$tmp"/sym-*/*.md)"

t_done
