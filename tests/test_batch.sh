#!/bin/sh
# Batches in one process (issue 15) and the CSV style of every command
# that writes CSV (issue 13).
#   run ID --variant all --out DIR: every variant's files in DIR/vNN/ are
#     byte for byte (the CSVs and the figures' PNGs) those of the separate
#     `run ID --variant N --out DIR2/vNN`, and its text is theirs one after
#     another; one thread and all threads write the same bytes; the table
#     DIR/ID-variants.csv has each variant's n_max as its own run --json;
#     what is one run's (--json, --record, --preview, an overlay) and a
#     problem without variants are refused (exit 2) by name.
#   key and report --csv ru: ';' between fields and decimal commas, and,
#     read back, the numbers of the portable CSV; an unknown style exit 2.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/cli_lib.sh"
umask 022

# ---- run --variant all --------------------------------------------------------
for id in entry transfer; do
    run "$tl" run $id --variant all --out "$tmp/all-$id"
    cp "$tmp/out" "$tmp/all-$id.txt"
    [ "$st" -eq 0 ] && t_ok "run $id --variant all exits 0" ||
        t_not_ok "run $id --variant all exits 0" "status $st" "$(cat "$tmp/err")"
    : >"$tmp/one-$id.txt"
    n=1 bad=""
    while [ $n -le 20 ]; do
        d=$(printf 'v%02d' $n)
        # the same directory names, so that the text's "wrote" lines agree
        "$tl" run $id --variant $n --out "$tmp/all-$id/$d" >>"$tmp/one-$id.txt" 2>&1 || bad="$bad $n"
        mkdir -p "$tmp/one-$id"
        "$tl" run $id --variant $n --out "$tmp/one-$id/$d" >/dev/null 2>&1 || bad="$bad $n"
        n=$((n + 1))
    done
    [ -z "$bad" ] && t_ok "$id: the 20 separate runs exit 0" || t_not_ok "$id: the separate runs exit 0" "failed:$bad"
    grep -v "^wrote .*/$id-variants\.\(csv\|md\)$" "$tmp/all-$id.txt" >"$tmp/all-$id.cut"
    cmp -s "$tmp/all-$id.cut" "$tmp/one-$id.txt" && t_ok "$id: the text of --variant all is the separate runs' text" ||
        t_not_ok "$id: the text of --variant all is the separate runs' text" "$(diff "$tmp/all-$id.cut" "$tmp/one-$id.txt" | head -n 5)"
    rm -f "$tmp/all-$id/$id-variants.csv" "$tmp/all-$id/$id-variants.md.keep"
    mv "$tmp/all-$id/$id-variants.md" "$tmp/$id-variants.md" 2>/dev/null
    nfiles=$(find "$tmp/one-$id" -type f | wc -l)
    npng=$(find "$tmp/one-$id" -name '*.png' | wc -l)
    if [ "$npng" -ge 20 ] && diff -r "$tmp/all-$id" "$tmp/one-$id" >"$tmp/diff" 2>&1; then
        t_ok "$id: DIR/vNN/ holds byte for byte the separate runs' $nfiles files ($npng PNG)"
    else
        t_not_ok "$id: DIR/vNN/ holds byte for byte the separate runs' files" "$npng PNG" "$(head -n 5 "$tmp/diff")"
    fi
done

TRAJLAB_THREADS=1 "$tl" run entry --variant all --out "$tmp/t1" >/dev/null 2>&1
"$tl" run entry --variant all --out "$tmp/tn" >/dev/null 2>&1
diff -r "$tmp/t1" "$tmp/tn" >"$tmp/diff" 2>&1 && [ -s "$tmp/tn/v20/entry-v20-load.png" ] &&
    t_ok "one thread and all threads write the same bytes" ||
    t_not_ok "one thread and all threads write the same bytes" "$(head -n 5 "$tmp/diff")"

# the umask is read once for all threads: no file gets the group's or
# others' write bit under umask 022 (a umask(0) of one thread read by another)
loose=$(find "$tmp/tn" "$tmp/all-entry" -type f -perm /022 | head -n 3)
[ -z "$loose" ] && t_ok "under umask 022 every file of the batch is -rw-r--r--" ||
    t_not_ok "under umask 022 every file of the batch is -rw-r--r--" "$loose"

# the table: a row per variant, n_max as the variant's own run --json says
csv="$tmp/tn/entry-variants.csv"
rows=$(tail -n +2 "$csv" | wc -l)
col=$(head -n 1 "$csv" | tr ',' '\n' | grep -n '^n_max' | cut -d: -f1)
ok=1
for n in 3 17; do
    want=$("$tl" run entry --variant $n --json | sed 's/.*"n_max": {"value": \([^,]*\),.*/\1/')
    got=$(awk -F, -v n=$n -v c="$col" 'NR == n + 1 { print $c }' "$csv")
    awk -v a="$want" -v b="$got" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= 1e-9 * (a < 0 ? -a : a)) }' || ok=0
done
[ "$rows" -eq 20 ] && [ -n "$col" ] && [ "$ok" -eq 1 ] &&
    t_ok "entry-variants.csv: 20 rows, n_max of variants 3 and 17 as run --json" ||
    t_not_ok "entry-variants.csv: 20 rows, n_max as run --json" "rows $rows, column $col" "$(head -n 3 "$csv")"

expect 2 "variant all does not go with --json" "--variant all with --json is refused" \
    "$tl" run entry --variant all --json
expect 2 "with --record" "--variant all with --record is refused" \
    "$tl" run entry --variant all --record "$tmp/r"
expect 2 "with --overlay-variant" "--variant all with --overlay-variant is refused" \
    "$tl" run entry --variant all --out "$tmp/o" --overlay-variant 3
expect 2 "has no variant table" "--variant all of a problem without variants is refused" \
    "$tl" run orbit --variant all
expect 2 "expected a variant number" "--variant alll is refused as a number" \
    "$tl" run entry --variant alll
expect 2 "cannot be used together" "--variant all with --task is refused" \
    "$tl" run orbit --variant all --task 2.1
[ ! -e "$tmp/o" ] && t_ok "a refused batch writes nothing" || t_not_ok "a refused batch writes nothing"

# ---- --csv ru in key and report -------------------------------------------------
# ru2portable: ';' -> ',' and the decimal commas -> points (the fields hold no
# ',' of their own in these files: the portable file would quote it)
ru2portable() { sed 's/,/./g; s/;/,/g' "$1"; }
same_csv() { # PORTABLE RU: the RU file is ';'-separated with a decimal comma somewhere and reads back to PORTABLE
    grep -q ';' "$2" && grep -q '[0-9],[0-9]' "$2" && ! grep -q '[0-9]\.[0-9]' "$2" &&
        ru2portable "$2" | cmp -s - "$1"
}
"$tl" key transfer --out "$tmp/kp" >/dev/null 2>&1
run "$tl" key transfer --out "$tmp/kr" --csv ru
ok=1
for f in transfer-key.csv transfer-v1.csv transfer-v7.csv; do
    same_csv "$tmp/kp/$f" "$tmp/kr/$f" || { ok=0; bad=$f; }
done
[ "$st" -eq 0 ] && [ "$ok" -eq 1 ] && t_ok "key --csv ru: the key and the variants' CSV in ';' and decimal commas, the portable numbers" ||
    t_not_ok "key --csv ru: ';' and decimal commas, the portable numbers" "status $st, $bad" "$(head -n 2 "$tmp/kr/$bad")"
cmp -s "$tmp/kp/transfer-key.md" "$tmp/kr/transfer-key.md" && t_ok "key --csv ru: the Markdown is unchanged" ||
    t_not_ok "key --csv ru: the Markdown is unchanged"
"$tl" report entry --variant 5 --out "$tmp/rp" >/dev/null 2>&1
run "$tl" report entry --variant 5 --out "$tmp/rr" --csv ru
ok=1
for f in entry-v5.csv entry-v5-full.csv; do
    same_csv "$tmp/rp/$f" "$tmp/rr/$f" || { ok=0; bad=$f; }
done
[ "$st" -eq 0 ] && [ "$ok" -eq 1 ] && [ -s "$tmp/rr/entry-v5-report.pdf" ] &&
    t_ok "report --csv ru: the run's CSV in ';' and decimal commas, the portable numbers" ||
    t_not_ok "report --csv ru: ';' and decimal commas" "status $st, $bad" "$(cat "$tmp/err")"
expect 2 "allowed portable, ru" "key --csv de is refused with the styles" "$tl" key entry --csv de --out "$tmp/kd"
expect 2 "allowed portable, ru" "report --csv de is refused with the styles" "$tl" report entry --csv de --out "$tmp/rd"

# ---- documentation ----------------------------------------------------------------
man="$top_srcdir/man/trajlab.1"
"$tl" run --help | grep -q -- "--variant all" && grep -q 'variant all' "$man" &&
    t_ok "run --help and the man page document --variant all" ||
    t_not_ok "run --help and the man page document --variant all"
LANGUAGE=ru "$tl" --lang ru run --help | grep -- "--variant all" | grep -q "вариант" &&
    t_ok "run --help in Russian documents --variant all" || t_not_ok "run --help in Russian documents --variant all"
t_done
