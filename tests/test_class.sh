#!/bin/sh
# The instructor's commands: assign, key, check.
#   assign: the same list and seed give the same mapping, another seed
#     another; with 25 and 45 students on a 20-variant lab every variant is
#     used before any repeats (each block of 20 students is a permutation
#     of 1..20, the counts differ by at most one); Cyrillic names, a BOM,
#     CR LF, blank lines and spaces around a name come out as the names
#     themselves; an empty list, a missing file and a problem without
#     variants are refused (exit 2) with a message naming what is wrong.
#   key: for every lab, one row per variant of the variant table, each
#     number equal to what `run ID --variant N --json` prints for it, and
#     each variant's files the ones `run ID --variant N --out` writes.
#   check: an answer inside the stated tolerance is right (exit 0), one
#     outside wrong (exit 1): n_max at 1 %, an altitude at 5 km; an unknown
#     name is refused (exit 2) with the known ones; the reference is
#     printed only with --reveal.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/cli_lib.sh"

nvariants() { "$tl" variants "$1" --json | grep -o '"variant": [0-9]*' | wc -l; }

# ---- assign ---------------------------------------------------------------
i=1
: >"$tmp/c45"
while [ $i -le 45 ]; do echo "Студент Номер$i" >>"$tmp/c45"; i=$((i + 1)); done
head -n 25 "$tmp/c45" >"$tmp/c25"
nv=$(nvariants entry)
[ "$nv" -eq 20 ] && t_ok "entry has 20 variants" || t_not_ok "entry has 20 variants" "got $nv"

# blocks FILE N: every block of N rows (the last one may be short) has
# distinct variants in 1..N, and the counts differ by at most one
blocks() {
    sed 1d "$1" | awk -F, -v n="$2" '
        { v = $NF; r = NR - 1; b = int(r / n)
          if (v < 1 || v > n || (b, v) in seen) bad = 1; seen[b, v] = 1; count[v]++ }
        END { lo = 1e9; hi = 0
              for (v = 1; v <= n; v++) { c = count[v] + 0; if (c < lo) lo = c; if (c > hi) hi = c }
              exit bad || hi - lo > 1 }'
}
for n in 25 45; do
    run "$tl" assign --students "$tmp/c$n" --problem entry --seed 7
    cp "$tmp/out" "$tmp/a$n"
    if [ "$st" -eq 0 ] && [ "$(head -n 1 "$tmp/a$n")" = "student,variant" ] &&
        [ "$(sed 1d "$tmp/a$n" | wc -l)" -eq "$n" ]; then
        t_ok "assign: $n students, a header and one row each"
    else t_not_ok "assign: $n students, a header and one row each" "status $st: $(head -3 "$tmp/out") $(cat "$tmp/err")"; fi
    blocks "$tmp/a$n" 20 && t_ok "assign: $n students use every variant before any repeats" ||
        t_not_ok "assign: $n students use every variant before any repeats" "$(cat "$tmp/a$n")"
done
head -n 26 "$tmp/a45" >"$tmp/a45head"
cmp -s "$tmp/a25" "$tmp/a45head" && t_ok "assign: students added at the end change no one's variant" ||
    t_not_ok "assign: students added at the end change no one's variant"
run "$tl" assign --students "$tmp/c45" --problem entry --seed 7
cmp -s "$tmp/out" "$tmp/a45" && t_ok "assign: the same list and seed give the same mapping" ||
    t_not_ok "assign: the same list and seed give the same mapping"
run "$tl" assign --students "$tmp/c45" --problem entry --seed 8
if [ "$st" -eq 0 ] && ! cmp -s "$tmp/out" "$tmp/a45"; then t_ok "assign: another seed gives another mapping"
else t_not_ok "assign: another seed gives another mapping"; fi
run "$tl" assign --students "$tmp/c45" --problem entry
cp "$tmp/out" "$tmp/adef"
run "$tl" assign --students "$tmp/c45" --problem entry --seed 1
cmp -s "$tmp/out" "$tmp/adef" && t_ok "assign: the default seed is 1" || t_not_ok "assign: the default seed is 1"
run "$tl" assign --students "$tmp/c45" --problem entry --seed 7 --out "$tmp/sub.csv"
if [ "$st" -eq 0 ] && [ ! -s "$tmp/out" ] && cmp -s "$tmp/sub.csv" "$tmp/a45" &&
    [ -z "$(ls -A "$tmp" | grep '\.tmp')" ]; then t_ok "assign --out writes the same CSV to the file"
else t_not_ok "assign --out writes the same CSV to the file" "status $st"; fi

# Cyrillic names with a BOM, CR LF, blank lines, spaces around, a comma
printf '\357\273\277  Иванов Иван Иванович \r\n\r\n\tПётр Щукин\r\n   \nSmith, John\nЁлкина Алёна' >"$tmp/cyr"
printf 'student,variant\nИванов Иван Иванович\nПётр Щукин\n"Smith, John"\nЁлкина Алёна\n' >"$tmp/cyr.want"
run "$tl" assign --students "$tmp/cyr" --problem groundtrack
sed 's/,[0-9]*$//' "$tmp/out" >"$tmp/cyr.got"
if [ "$st" -eq 0 ] && cmp -s "$tmp/cyr.got" "$tmp/cyr.want"; then t_ok "assign: Cyrillic names, BOM, CR LF, blanks and spaces"
else t_not_ok "assign: Cyrillic names, BOM, CR LF, blanks and spaces" "$(cat "$tmp/out" "$tmp/err")"; fi
blocks "$tmp/out" 20 && t_ok "assign: 4 students get 4 different variants" || t_not_ok "assign: 4 students get 4 different variants"

printf '\n  \n\r\n' >"$tmp/blank"
expect 2 "the class list is empty" "assign refuses a list of blank lines" \
    "$tl" assign --students "$tmp/blank" --problem entry
: >"$tmp/empty"
expect 2 "empty.*the class list is empty" "assign refuses an empty file, naming it" \
    "$tl" assign --students "$tmp/empty" --problem entry
expect 2 "--students $tmp/none: No such file or directory" "assign refuses a missing file, naming it" \
    "$tl" assign --students "$tmp/none" --problem entry
expect 2 "frames has no variants to assign" "assign refuses a problem without variants" \
    "$tl" assign --students "$tmp/c25" --problem frames
printf 'Ok\n\377\376bad\n' >"$tmp/latin"
expect 2 "line 2: not UTF-8" "assign refuses a list that is not UTF-8, naming the line" \
    "$tl" assign --students "$tmp/latin" --problem entry
expect 2 "--problem ID is required" "assign without --problem is a usage error" \
    "$tl" assign --students "$tmp/c25"
expect 2 "--seed \"-3\"" "assign refuses a negative seed" \
    "$tl" assign --students "$tmp/c25" --problem entry --seed -3

# ---- key ------------------------------------------------------------------
# jval JSON NAME: the value of result NAME in run --json's text ("null": none)
jval() { grep -o '"results": {.*' "$1" | grep -o "\"$2\": {\"value\": [^,}]*" | head -n 1 | sed 's/.*"value": //'; }
# keyrow_ok JSON HEADER ROW: every cell of the key's CSV row is the value of
# its column's result in run --json (true/false as 1/0, null as empty; a
# text is not compared); prints the cells that differ
keyrow_ok() {
    grep -o '"results": {.*' "$1" | grep -o '"[A-Za-z0-9_]*": {"value": [^,}]*' |
        sed 's/^"\([A-Za-z0-9_]*\)": {"value": /\1 /' >"$tmp/pairs"
    printf '%s\n%s\n' "$2" "$3" | awk -v pairs="$tmp/pairs" '
        function split_csv(line, f,    n, i, c, q, cur) {
            n = 0; cur = ""; q = 0
            for (i = 1; i <= length(line); i++) {
                c = substr(line, i, 1)
                if (q) { if (c == "\"") { if (substr(line, i + 1, 1) == "\"") { cur = cur c; i++ } else q = 0 } else cur = cur c }
                else if (c == "\"") q = 1
                else if (c == ",") { f[++n] = cur; cur = "" }
                else cur = cur c
            }
            f[++n] = cur
            return n
        }
        BEGIN { while ((getline l < pairs) > 0) { k = substr(l, 1, index(l, " ") - 1); v[k] = substr(l, index(l, " ") + 1) } }
        NR == 1 { nh = split_csv($0, h) }
        NR == 2 { nr = split_csv($0, r)
            if (nr != nh) { print "cells " nr " of " nh; bad = 1 }
            for (i = 2; i <= nh; i++) {
                name = h[i]; sub(/ \[.*/, "", name)
                want = v[name]
                if (want == "true") want = 1; else if (want == "false") want = 0; else if (want == "null") want = ""
                if (substr(want, 1, 1) == "\"") continue
                if (r[i] != want) { print name "=" r[i] "/" want; bad = 1 }
            }
        }
        END { exit bad }'
}
for id in $("$tl" list --json | grep -o '"id": "[a-z0-9]*", "chapter": [0-9], "section": "[0-9.]*", "kind": "lab"' | sed 's/"id": "\([a-z0-9]*\)".*/\1/'); do
    nv=$(nvariants "$id")
    d="$tmp/key-$id"
    run "$tl" key "$id" --out "$d"
    if [ "$st" -eq 0 ] && [ -s "$d/$id-key.csv" ] && [ -s "$d/$id-key.md" ] &&
        [ "$(sed 1d "$d/$id-key.csv" | wc -l)" -eq "$nv" ] &&
        [ "$(grep -c '^| [0-9]' "$d/$id-key.md")" -eq "$nv" ]; then
        t_ok "key $id: CSV and Markdown with a row for each of the $nv variants"
    else t_not_ok "key $id: CSV and Markdown with a row for each of the $nv variants" "status $st $(cat "$tmp/err")"; fi
    head -n 1 "$d/$id-key.csv" >"$tmp/hdr"
    bad=""
    v=1
    while [ "$v" -le "$nv" ]; do
        "$tl" run "$id" --variant "$v" --json >"$tmp/j" 2>/dev/null
        row=$(sed -n "$((v + 1))p" "$d/$id-key.csv")
        [ "${row%%,*}" = "$v" ] || bad="$bad row$v"
        diffs=$(keyrow_ok "$tmp/j" "$(cat "$tmp/hdr")" "$row") || bad="$bad v$v: $diffs"
        ls "$d" | grep -q "^$id-v$v-.*\.png\$" || bad="$bad v$v:no-figure"
        v=$((v + 1))
    done
    [ -z "$bad" ] && t_ok "key $id: every number is run --variant N --json's, every variant has figures" ||
        t_not_ok "key $id: every number is run --variant N --json's, every variant has figures" "$bad"
    # the files of a variant are those of run --out
    for v in 1 "$nv"; do
        "$tl" run "$id" --variant "$v" --out "$tmp/run-$id" >/dev/null 2>&1
        ls "$tmp/run-$id" | grep "^$id-v$v[-.]" >"$tmp/f.run"
        ls "$d" | grep "^$id-v$v[-.]" >"$tmp/f.key"
        if [ -s "$tmp/f.run" ] && cmp -s "$tmp/f.run" "$tmp/f.key"; then
            t_ok "key $id: variant $v has the files of run --out ($(wc -l <"$tmp/f.key"))"
        else t_not_ok "key $id: variant $v has the files of run --out" "$(diff "$tmp/f.run" "$tmp/f.key")"; fi
    done
done
run "$tl" key frames --out "$tmp/key-frames"
ntasks=$("$tl" tasks frames --json | grep -o '"task": "[0-9.]*"' | wc -l)
if [ "$st" -eq 0 ] && [ "$(head -n 1 "$tmp/key-frames/frames-key.csv" | cut -d, -f1)" = task ] &&
    [ "$(sed 1d "$tmp/key-frames/frames-key.csv" | wc -l)" -eq "$ntasks" ] && [ "$ntasks" -gt 0 ]; then
    t_ok "key of a problem without variants: a row per task ($ntasks)"
else t_not_ok "key of a problem without variants: a row per task" "status $st, tasks $ntasks $(cat "$tmp/err")"; fi
run "$tl" key entry --method book --out "$tmp/key-book"
[ "$st" -eq 0 ] && [ -s "$tmp/key-book/entry-key-book.csv" ] && ls "$tmp/key-book" | grep -q 'entry-v1-book' &&
    t_ok "key --method book names the key and the files by the method" ||
    t_not_ok "key --method book names the key and the files by the method" "$(ls "$tmp/key-book")"
expect 2 "--method \"nope\"" "key refuses an unknown method" "$tl" key entry --method nope --out "$tmp/x"

# ---- check ----------------------------------------------------------------
"$tl" run entry --variant 5 --json >"$tmp/e5"
nmax=$(jval "$tmp/e5" n_max)
q=$(jval "$tmp/e5" Q)
scaled() { awk -v v="$1" -v f="$2" 'BEGIN { printf "%.10g", v * f }'; }
plus() { awk -v v="$1" -v d="$2" 'BEGIN { printf "%.10g", v + d }'; }
run "$tl" check entry --variant 5 --answer "n_max=$(scaled "$nmax" 1.009)" --answer "Q=$(scaled "$q" 0.991)"
if [ "$st" -eq 0 ] && grep -q "2 of 2 right" "$tmp/out" && grep -q "n_max.*right (tolerance ±1 %)" "$tmp/out"; then
    t_ok "check: n_max and Q 0.9 % off are right, exit 0"
else t_not_ok "check: n_max and Q 0.9 % off are right, exit 0" "status $st: $(cat "$tmp/out" "$tmp/err")"; fi
run "$tl" check entry --variant 5 --answer "n_max=$(scaled "$nmax" 1.011)" --answer "Q=$(scaled "$q" 1.0)"
if [ "$st" -eq 1 ] && grep -q "1 of 2 right" "$tmp/out" && grep -q "n_max.*wrong" "$tmp/out"; then
    t_ok "check: n_max 1.1 % off is wrong, exit 1"
else t_not_ok "check: n_max 1.1 % off is wrong, exit 1" "status $st: $(cat "$tmp/out")"; fi
if grep -q -- "$(awk -v v="$nmax" 'BEGIN { printf "%.6g", v }')" "$tmp/out"; then
    t_not_ok "check without --reveal does not show trajlab's n_max" "$(cat "$tmp/out")"
else t_ok "check without --reveal does not show trajlab's n_max"; fi
run "$tl" check entry --variant 5 --answer "n_max=$(scaled "$nmax" 1.011)" --reveal
grep -q -- "trajlab: $(awk -v v="$nmax" 'BEGIN { printf "%.6g", v }')" "$tmp/out" &&
    t_ok "check --reveal shows trajlab's n_max" || t_not_ok "check --reveal shows trajlab's n_max" "$(cat "$tmp/out")"
run "$tl" check entry --variant 5 --answer "n_max=$(scaled "$nmax" 1.005 | tr . ,)" --answer ablation=yes
[ "$st" -eq 0 ] && t_ok "check: a decimal comma and a yes/no answer" || t_not_ok "check: a decimal comma and a yes/no answer" "$(cat "$tmp/out" "$tmp/err")"
# an altitude to 5 km: the ascent's final altitude
"$tl" run ascent --variant 3 --json >"$tmp/a3"
h=$(jval "$tmp/a3" h_k2)
run "$tl" check ascent --variant 3 --answer "h_k2=$(plus "$h" 4.9)"
[ "$st" -eq 0 ] && t_ok "check: the altitude 4.9 km off is right (±5 km)" || t_not_ok "check: the altitude 4.9 km off is right (±5 km)" "h $h: $(cat "$tmp/out" "$tmp/err")"
run "$tl" check ascent --variant 3 --answer "h_k2=$(plus "$h" -5.1)"
[ "$st" -eq 1 ] && grep -q "±max(0.1 %, 5 km)" "$tmp/out" && t_ok "check: the altitude 5.1 km off is wrong, the tolerance says ±max(0.1 %, 5 km)" ||
    t_not_ok "check: the altitude 5.1 km off is wrong, the tolerance says ±max(0.1 %, 5 km)" "$(cat "$tmp/out")"
expect 2 "no such quantity; known: .*n_max" "check refuses an unknown quantity, naming the known ones" \
    "$tl" check entry --variant 5 --answer nmax=8
expect 2 "given twice" "check refuses a quantity answered twice" \
    "$tl" check entry --variant 5 --answer n_max=8 --answer n_max=9
expect 2 "n_max = \"eight\": expected a number" "check refuses a value that is not a number" \
    "$tl" check entry --variant 5 --answer n_max=eight
expect 2 "no --answer" "check without answers is a usage error" "$tl" check entry --variant 5
expect 2 "--variant \"0\"" "check refuses variant 0" "$tl" check entry --variant 0 --answer n_max=1
run "$tl" check entry --help
grep -q "0 every answer is right, 1 some answer is wrong" "$tmp/out" &&
    t_ok "check --help states the exit statuses" || t_not_ok "check --help states the exit statuses"
t_done
