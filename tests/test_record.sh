#!/bin/sh
# Reproducible records (run --record, replay), the CSV for spreadsheets set
# up for Russian (--csv ru) and --lang after the command. The truth of a
# replay is the recomputation itself: an untouched record must match, a
# record edited by hand (a parameter, a result, a file's digest) must not,
# and the edited item must be named.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
TMPDIR=$tmp
export TMPDIR

run() { "$@" >"$tmp/out" 2>"$tmp/err"; st=$?; }
# expect_st STATUS DESCRIPTION CMD...: the exit status, and stdout/stderr shown on failure
expect_st() {
    want=$1 d=$2; shift 2
    run "$@"
    [ "$st" -eq "$want" ] && t_ok "$d" || t_not_ok "$d" "status $st (wanted $want)" "$(cat "$tmp/out" "$tmp/err" | tail -n 8)"
}
tab=$(printf '\t')
# edit KEY NAME NEW: the record with the line "KEY<TAB>NAME<TAB>..." given the value NEW
edit() { sed "s/^$1$tab$2$tab[^$tab]*/$1$tab$2$tab$3/" "$tmp/rec" >"$tmp/edited"; }

# ---- a record and its replay ----
expect_st 0 "run --out --record writes the files and the record" \
    "$tl" run entry --variant 2 --out "$tmp/o" --record "$tmp/rec"
grep -q "wrote the record $tmp/rec" "$tmp/out" && t_ok "run says where the record is" || t_not_ok "run says where the record is"
[ "$(head -n 1 "$tmp/rec")" = "trajlab-record${tab}1" ] && grep -q "^problem${tab}entry$" "$tmp/rec" &&
    grep -q "^variant${tab}2$" "$tmp/rec" && grep -q "^method${tab}accurate$" "$tmp/rec" &&
    grep -q "^method-text${tab}.*rtol" "$tmp/rec" && grep -q "^version${tab}" "$tmp/rec" &&
    t_ok "the record names the version, problem, variant, method and its tolerance" ||
    t_not_ok "the record names the version, problem, variant, method and its tolerance" "$(head -n 8 "$tmp/rec")"
# every parameter of 'show', at full precision
nshow=$("$tl" show entry --variant 2 --json | grep -o '"kind": ' | wc -l)
nparam=$(grep -c "^param$tab" "$tmp/rec")
[ "$nparam" -gt 10 ] && [ "$nparam" -eq "$nshow" ] && grep -q "^param${tab}sigma_x${tab}0.00020000000000000001$tab" "$tmp/rec" &&
    t_ok "every parameter, at full precision ($nparam)" || t_not_ok "every parameter, at full precision" "$nparam of $nshow"
# each file written has its SHA-256, as sha256sum computes it
ok=1; nfiles=0
for f in "$tmp"/o/*; do
    nfiles=$((nfiles + 1))
    h=$(sha256sum "$f" | cut -d' ' -f1)
    grep -q "^file$tab$(basename "$f")$tab$h$" "$tmp/rec" || ok=0
done
[ "$ok" -eq 1 ] && [ "$nfiles" -eq "$(grep -c "^file$tab" "$tmp/rec")" ] &&
    t_ok "the SHA-256 of each of the $nfiles files, as sha256sum says" || t_not_ok "the SHA-256 of each file" "$(grep "^file" "$tmp/rec")"
# the result at full precision agrees with --json's
json=$("$tl" run entry --variant 2 --json | grep -o '"n_max": {"value": [^,]*' | sed 's/.* //')
rec=$(grep "^result${tab}n_max$tab" "$tmp/rec" | cut -f3)
awk -v a="$json" -v b="$rec" 'BEGIN { d = a - b; exit !(d < 1e-9 * a && -d < 1e-9 * a) }' &&
    t_ok "n_max in the record is the run's ($rec)" || t_not_ok "n_max in the record is the run's" "json $json, record $rec"
ls -A "$tmp" | grep -q '\.tmp' && t_not_ok "no temporary file is left" || t_ok "no temporary file is left"

expect_st 0 "replay of the record passes" "$tl" replay "$tmp/rec"
grep -q "^all [0-9]* items match$" "$tmp/out" && ! grep -q DIFFERS "$tmp/out" &&
    grep -q "match *file entry-v2-load.png" "$tmp/out" && grep -q "match *result n_max" "$tmp/out" &&
    t_ok "replay says item by item that the results and files match" || t_not_ok "replay says item by item that they match" "$(cat "$tmp/out")"
ls "$tmp" | grep -q trajlab-replay && t_not_ok "replay removes its temporary directory" || t_ok "replay removes its temporary directory"

expect_st 0 "a record without --out" "$tl" run entry --variant 2 --set roll=40 --record "$tmp/rec2"
! grep -q "^file$tab" "$tmp/rec2" && grep -q "^edited${tab}yes$" "$tmp/rec2" &&
    t_ok "it has no files and says the values are edited" || t_not_ok "it has no files and says the values are edited"
expect_st 0 "its replay passes" "$tl" replay "$tmp/rec2"
run "$tl" run entry --variant 2 --record "$tmp/rec3" --json
grep -q "\"record\": \"$tmp/rec3\"}\$" "$tmp/out" && t_ok "--json names the record" || t_not_ok "--json names the record" "$(tail -c 120 "$tmp/out")"
run "$tl" run entry --variant 2 --json
grep -q '"record": null}$' "$tmp/out" && t_ok "--json without --record: record null" || t_not_ok "--json without --record: record null"

# ---- edited records: exit 1, the item named ----
edit result n_max 6.1
expect_st 1 "an edited result: replay exits 1" "$tl" replay "$tmp/edited"
grep -q "DIFFERS *result n_max: recorded 6.1, recomputed 6.03" "$tmp/out" &&
    t_ok "it names the result, recorded and recomputed" || t_not_ok "it names the result" "$(grep DIFFERS "$tmp/out")"
grep -q "DIFFERS *record record-sha256" "$tmp/out" && t_ok "and says the record was changed" || t_not_ok "and says the record was changed"
[ "$(grep -c DIFFERS "$tmp/out")" -eq 2 ] && t_ok "nothing else differs" || t_not_ok "nothing else differs" "$(grep DIFFERS "$tmp/out")"

edit param roll 55
expect_st 1 "an edited parameter: replay exits 1" "$tl" replay "$tmp/edited"
grep -q "DIFFERS *parameter roll: .*55" "$tmp/out" && grep -q "DIFFERS *result n_max" "$tmp/out" &&
    t_ok "it names the parameter, and the results it changes" || t_not_ok "it names the parameter" "$(grep DIFFERS "$tmp/out")"

h=$(grep "^file${tab}entry-v2-load.png$tab" "$tmp/rec" | cut -f3)
h2=$(echo "$h" | sed 's/^./0/;t' | sed 's/^0\(.*\)/0\1/')
[ "$h2" = "$h" ] && h2=$(echo "$h" | sed 's/^./1/')
edit file entry-v2-load.png "$h2"
expect_st 1 "an edited file digest: replay exits 1" "$tl" replay "$tmp/edited"
grep -q "DIFFERS *file entry-v2-load.png" "$tmp/out" && ! grep -q "DIFFERS *file entry-v2.csv" "$tmp/out" &&
    t_ok "it names the file" || t_not_ok "it names the file" "$(grep DIFFERS "$tmp/out")"

# a result moved by 1e-9 (relative): outside the record's 1e-12, inside --tolerance 1e-6
edit result t_f "$(awk -v x="$(grep "^result${tab}t_f$tab" "$tmp/rec" | cut -f3)" 'BEGIN { printf "%.17g", x * (1 + 1e-9) }')"
run "$tl" replay "$tmp/edited"
grep -q "DIFFERS *result t_f" "$tmp/out" && t_ok "a relative 1e-9 differs at 1e-12" || t_not_ok "a relative 1e-9 differs at 1e-12" "$(cat "$tmp/out")"
run "$tl" replay --tolerance 1e-6 "$tmp/edited"
grep -q "match *result t_f" "$tmp/out" && t_ok "and matches at --tolerance 1e-6" || t_not_ok "and matches at --tolerance 1e-6" "$(grep t_f "$tmp/out")"
expect_st 2 "--tolerance must be a number from 0 to 1" "$tl" replay --tolerance x "$tmp/rec"

# ---- unreadable and malformed records: exit 2, the line named ----
head -n 12 "$tmp/rec" >"$tmp/trunc"
expect_st 2 "a truncated record exits 2" "$tl" replay "$tmp/trunc"
grep -q "line 13: .*truncated" "$tmp/err" && t_ok "naming where it ends" || t_not_ok "naming where it ends" "$(cat "$tmp/err")"
# five whole lines and the start of the sixth, without its newline (a cut
# at a fixed byte count may fall on a line end)
{ head -n 5 "$tmp/rec"; sed -n 6p "$tmp/rec" | head -c 5; } >"$tmp/cut"
expect_st 2 "a record cut in a line exits 2" "$tl" replay "$tmp/cut"
grep -q "line [0-9]*: the line is cut off" "$tmp/err" && t_ok "naming the line" || t_not_ok "naming the line" "$(cat "$tmp/err")"
sed '5s/.*/garbage here/' "$tmp/rec" >"$tmp/garbled"
expect_st 2 "a garbled line exits 2" "$tl" replay "$tmp/garbled"
grep -q "line 5: an unknown key" "$tmp/err" && t_ok "naming line 5" || t_not_ok "naming line 5" "$(cat "$tmp/err")"
sed "s/^param${tab}roll$tab[^$tab]*/param${tab}roll${tab}abc/" "$tmp/rec" >"$tmp/garbled"
expect_st 2 "a parameter that is not a number exits 2" "$tl" replay "$tmp/garbled"
grep -q "line [0-9]*: .*roll" "$tmp/err" && t_ok "naming the line and the parameter" || t_not_ok "naming the line and the parameter" "$(cat "$tmp/err")"
sed "s/^param${tab}roll$tab/param${tab}rolls$tab/" "$tmp/rec" >"$tmp/garbled"
expect_st 2 "an unknown parameter exits 2" "$tl" replay "$tmp/garbled"
: >"$tmp/empty"
expect_st 2 "an empty record exits 2" "$tl" replay "$tmp/empty"
expect_st 2 "a missing record exits 2" "$tl" replay "$tmp/no-such-record"
grep -q "no-such-record" "$tmp/err" && t_ok "naming the file" || t_not_ok "naming the file" "$(cat "$tmp/err")"
head -c 2000 "$tl" >"$tmp/binary"
expect_st 2 "a binary file exits 2" "$tl" replay "$tmp/binary"

# ---- a table input: its digest ----
printf 't [s],roll [deg]\n0,0\n150,90\n' >"$tmp/roll.csv"
expect_st 0 "a run with a table input records it" "$tl" run entry2d --variant 3 --table "$tmp/roll.csv" --out "$tmp/t" --record "$tmp/rect"
grep -q "^table${tab}.*roll.csv${tab}$(sha256sum "$tmp/roll.csv" | cut -d' ' -f1)$" "$tmp/rect" &&
    t_ok "with the table's SHA-256" || t_not_ok "with the table's SHA-256" "$(grep ^table "$tmp/rect")"
expect_st 0 "its replay passes" "$tl" replay "$tmp/rect"
printf 't [s],roll [deg]\n0,0\n150,80\n' >"$tmp/roll.csv"
expect_st 1 "after the table changes, replay exits 1" "$tl" replay "$tmp/rect"
grep -q "DIFFERS *table" "$tmp/out" && t_ok "naming the table" || t_not_ok "naming the table" "$(grep DIFFERS "$tmp/out")"

# ---- every problem: its record replays (every parameter kind read back,
# every export byte for byte; an optimisation's wall-clock column aside) ----
bad=""
for p in $("$tl" list | awk 'NR > 1 { print $1 }'); do
    "$tl" run "$p" --out "$tmp/all/$p" --record "$tmp/all/$p.rec" >/dev/null 2>&1 &&
        "$tl" replay "$tmp/all/$p.rec" >"$tmp/all/$p.out" 2>&1 || bad="$bad $p"
done
[ -z "$bad" ] && t_ok "the record of every problem replays" || t_not_ok "the record of every problem replays" "failed:$bad"
grep -q "^file${tab}lunar-custom-history.csv${tab}[0-9a-f]*${tab}untimed=[0-9a-f]*$" "$tmp/all/lunar.rec" &&
    grep -q "match *file lunar-custom-history.csv: the same but for the run's timings" "$tmp/all/lunar.out" &&
    t_ok "a history with the wall clock matches but for its timings" || t_not_ok "a history with the wall clock matches but for its timings" "$(grep history "$tmp/all/lunar.rec" "$tmp/all/lunar.out")"
u=$(grep "^file${tab}lunar-custom-history.csv$tab" "$tmp/all/lunar.rec" | sed 's/.*untimed=//')
case "$u" in 0*) u2="1${u#?}" ;; *) u2="0${u#?}" ;; esac
sed "/^file${tab}lunar-custom-history.csv$tab/s/untimed=$u/untimed=$u2/" "$tmp/all/lunar.rec" >"$tmp/edited"
cmp -s "$tmp/edited" "$tmp/all/lunar.rec" && t_not_ok "the untimed digest was edited" ||
    { run "$tl" replay "$tmp/edited"; grep -q "DIFFERS *file lunar-custom-history.csv" "$tmp/out" &&
      t_ok "an edited untimed digest differs" || t_not_ok "an edited untimed digest differs" "$(grep history "$tmp/out")"; }

# ---- --csv ru ----
expect_st 0 "--csv ru" "$tl" run entry --variant 2 --out "$tmp/ru" --csv ru --record "$tmp/recru"
# read a CSV (quoted fields, separator s, decimal d) as lines of fields
# joined by '|', with the numbers in the C form
csvread() {
    awk -v s="$1" -v d="$2" '{
        out = ""; f = ""; q = 0; n = split($0, ch, "")
        for (i = 1; i <= n; i++) {
            c = ch[i]
            if (q) { if (c == "\"") { if (ch[i + 1] == "\"") { f = f c; i++ } else q = 0 } else f = f c }
            else if (c == "\"") q = 1
            else if (c == s) { out = out fix(f) "|"; f = "" }
            else f = f c
        }
        print out fix(f)
    }
    function fix(x, y) { y = x; if (d == ",") gsub(",", ".", y); if (y ~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) return y + 0; return x }' "$3"
}
ok=1
for f in entry-v2.csv entry-v2-full.csv entry-v2-summary.csv; do
    csvread , . "$tmp/o/$f" >"$tmp/a"; csvread ';' , "$tmp/ru/$f" >"$tmp/b"
    cmp -s "$tmp/a" "$tmp/b" || { ok=0; diff "$tmp/a" "$tmp/b" | head -n 4; }
done
[ "$ok" -eq 1 ] && t_ok "--csv ru reads back (';', decimal commas) to the numbers of the portable CSV" ||
    t_not_ok "--csv ru reads back to the numbers of the portable CSV"
grep -q '^0;7600;-3;' "$tmp/ru/entry-v2.csv" && grep -q ';0,00' "$tmp/ru/entry-v2.csv" && ! grep -q '[0-9]\.[0-9]' "$tmp/ru/entry-v2.csv" &&
    t_ok "';' between fields and decimal commas" || t_not_ok "';' between fields and decimal commas" "$(sed -n 2p "$tmp/ru/entry-v2.csv")"
grep -q '^0,7600,-3,' "$tmp/o/entry-v2.csv" && t_ok "the default stays portable" || t_not_ok "the default stays portable"
LANGUAGE=ru "$tl" --lang ru run entry --variant 2 --out "$tmp/ru2" --csv ru >/dev/null 2>&1
grep -q '"[^"]*;[^"]*"' "$tmp/ru2/entry-v2-summary.csv" 2>/dev/null || ! grep -q ';.*;.*;.*;' "$tmp/ru2/entry-v2-summary.csv" &&
    t_ok "a field holding ';' is quoted" || t_not_ok "a field holding ';' is quoted"
expect_st 0 "a --csv ru record replays" "$tl" replay "$tmp/recru"
# the figures chosen are an option of the export line like the others
expect_st 0 "a record of a --figures export" "$tl" run entry --variant 2 --out "$tmp/fig" \
    --figures load,hv --mono --record "$tmp/recfig"
grep -q '^export	png	portable	lang=en figures=load,hv mono$' "$tmp/recfig" &&
    t_ok "its export line has lang=, figures= and mono apart" ||
    t_not_ok "its export line has lang=, figures= and mono apart" "$(grep '^export' "$tmp/recfig")"
expect_st 0 "a record of a --figures export replays" "$tl" replay "$tmp/recfig"
expect_st 2 "--csv with another style exits 2" "$tl" run entry --csv de
grep -q 'allowed portable, ru' "$tmp/err" && t_ok "naming the styles" || t_not_ok "naming the styles" "$(cat "$tmp/err")"

# ---- --lang anywhere ----
run "$tl" run entry --lang ru
[ "$st" -eq 0 ] && grep -q "вариант 1" "$tmp/out" && t_ok "run entry --lang ru speaks Russian" || t_not_ok "run entry --lang ru speaks Russian" "status $st: $(head -n 2 "$tmp/out" "$tmp/err")"
run "$tl" run entry --variant 2 --lang=ru
[ "$st" -eq 0 ] && grep -q "вариант 2" "$tmp/out" && grep -q "максимальная перегрузка" "$tmp/out" &&
    t_ok "run entry --variant 2 --lang=ru" || t_not_ok "run entry --variant 2 --lang=ru" "status $st: $(head -n 2 "$tmp/out" "$tmp/err")"
run "$tl" show --lang ru entry
[ "$st" -eq 0 ] && grep -q "раздел 4.3" "$tmp/out" && t_ok "show --lang ru ID" || t_not_ok "show --lang ru ID" "status $st"
expect_st 2 "a bad --lang after the command exits 2" "$tl" run entry --lang de
grep -q -- '--lang "de": allowed en, ru' "$tmp/err" && t_ok "naming the languages" || t_not_ok "naming the languages" "$(cat "$tmp/err")"
expect_st 2 "--lang without a value exits 2" "$tl" run entry --lang
run "$tl" replay "$tmp/rec" --lang ru
[ "$st" -eq 0 ] && grep -q "совпадает" "$tmp/out" && t_ok "replay --lang ru speaks Russian" || t_not_ok "replay --lang ru speaks Russian" "$(head -n 3 "$tmp/out")"

"$tl" run entry --variant 2 --lang ru --out "$tmp/oru" --record "$tmp/recru2" >/dev/null 2>&1
grep -q "^export${tab}png${tab}portable${tab}lang=ru" "$tmp/recru2" && t_ok "the record says the figures are in Russian" ||
    t_not_ok "the record says the figures are in Russian" "$(grep ^export "$tmp/recru2")"
expect_st 0 "a record of Russian figures replays in English" "$tl" replay "$tmp/recru2"

# ---- help and man page ----
run "$tl" help replay
[ "$st" -eq 0 ] && grep -q -- "--tolerance" "$tmp/out" && t_ok "help replay" || t_not_ok "help replay"
missing=""
for o in $(grep -o -- '--[a-z]*' "$tmp/out" | sort -u) replay; do
    grep -q -- "$(echo "$o" | sed 's/-/\\\\-/g')" "$top_srcdir/man/trajlab.1" || missing="$missing $o"
done
[ -z "$missing" ] && t_ok "the man page has replay and its options" || t_not_ok "the man page has replay and its options" "missing:$missing"
run "$tl" --lang ru replay --help
grep -q "Пересчитать" "$tmp/out" && t_ok "replay --help in Russian" || t_not_ok "replay --help in Russian" "$(head -n 2 "$tmp/out")"
t_done
