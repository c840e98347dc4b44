#!/bin/sh
# Files and messages (issue 14): a batch run stopped by SIGINT, SIGTERM or
# SIGHUP leaves no temporary file and ends by that signal; an export whose
# one file fails leaves none of its set (and the files there before stay)
# and names that file; --json is valid UTF-8 whatever bytes a path holds;
# a message never sends a control byte of the user's to the terminal.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() { "$@" >"$tmp/out" 2>"$tmp/err"; st=$?; }
esc=$(printf '\033')

# ---- signals --------------------------------------------------------------
# ascent's 13 figures at 6000 x 6000 px take seconds; the signal comes once
# the export has begun (something is in the directory). The run is in the
# foreground (a background job of a script ignores SIGINT); a helper in
# the background waits for its pid and sends the signal.
signalled_run() { # SIG NUMBER
    d="$tmp/sig-$1"
    rm -f "$tmp/pid"
    mkdir "$d"
    (
        i=0
        while [ $i -lt 300 ] && ! { [ -s "$tmp/pid" ] && [ -n "$(ls -A "$d")" ]; }; do
            sleep 0.05; i=$((i + 1))
        done
        sleep 0.3
        kill -s "$1" "$(cat "$tmp/pid")"
    ) &
    helper=$!
    sh -c 'echo $$ >"$1"; shift; exec "$@"' sh "$tmp/pid" \
        "$tl" run ascent --variant 1 --size 6000x6000 --out "$d" >/dev/null 2>"$tmp/err"
    st=$?
    wait "$helper"
    left=$(ls -A "$d")
    [ "$st" -eq $((128 + $2)) ] && [ -z "$left" ] \
        && t_ok "SIG$1 during an export: no temporary file left, exit $((128 + $2))" \
        || t_not_ok "SIG$1 during an export: no temporary file left, exit $((128 + $2))" \
            "status $st; left: $left" "$(cat "$tmp/err")"
}
signalled_run INT 2
signalled_run TERM 15
signalled_run HUP 1

# temporary files are hidden and say whose they are
run "$tl" run groundtrack --variant 1 --out "$tmp/ok"
[ "$st" -eq 0 ] && [ -z "$(ls -A "$tmp/ok" | grep -v '^groundtrack-v1')" ] \
    && t_ok "a whole export leaves only its own files" \
    || t_not_ok "a whole export leaves only its own files" "$(ls -A "$tmp/ok")"
grep -q 'trajlab-XXXXXX.tmp' "$top_srcdir/src/io/atomic.h" \
    && t_ok "atomic.h documents the temporary name" \
    || t_not_ok "atomic.h documents the temporary name"

# ---- export sets written whole -------------------------------------------
# a directory where the map figure goes: the set fails by that name
d="$tmp/set"
mkdir -p "$d/groundtrack-v1-map.png"
printf 'old\n' >"$d/groundtrack-v1.csv"
run "$tl" run groundtrack --variant 1 --out "$d"
left=$(ls -A "$d" | tr '\n' ' ')
[ "$st" -eq 1 ] && grep -q "set/groundtrack-v1-map.png: Is a directory" "$tmp/err" \
    && [ "$left" = "groundtrack-v1-map.png groundtrack-v1.csv " ] \
    && [ "$(cat "$d/groundtrack-v1.csv")" = old ] \
    && t_ok "a failed figure: no file of the set is left, the old CSV stays, the file named" \
    || t_not_ok "a failed figure: no file of the set is left, the old CSV stays, the file named" \
        "status $st; left: $left" "$(cat "$tmp/err")"
# the interface, report and key export through the same code
mkdir -p "$tmp/fresh"
mkdir "$tmp/fresh/groundtrack-v2.csv"
run "$tl" run groundtrack --variant 2 --json --out "$tmp/fresh"
python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["files"] == [], d["files"]' \
    <"$tmp/out" 2>/dev/null && [ "$(ls -A "$tmp/fresh")" = groundtrack-v2.csv ] \
    && grep -q "fresh/groundtrack-v2.csv: Is a directory" "$tmp/err" \
    && t_ok "--json of a failed set lists no file" \
    || t_not_ok "--json of a failed set lists no file" "$(ls -A "$tmp/fresh")" "$(cat "$tmp/out" "$tmp/err")"

# the answer key's table and its Markdown: both or neither
mkdir -p "$tmp/key/groundtrack-key.md"
run "$tl" key groundtrack --out "$tmp/key"
[ "$st" -eq 1 ] && [ ! -e "$tmp/key/groundtrack-key.csv" ] \
    && grep -q "key/groundtrack-key.md: Is a directory" "$tmp/err" \
    && [ -z "$(ls -A "$tmp/key" | grep '^\.')" ] \
    && t_ok "key: a failed Markdown file leaves no key CSV, and is named" \
    || t_not_ok "key: a failed Markdown file leaves no key CSV, and is named" \
        "status $st: $(cat "$tmp/err")" "$(ls -A "$tmp/key" | grep key)"

# ---- --json is valid UTF-8 ------------------------------------------------
bad=$(printf 'd\377\033x')
run "$tl" run groundtrack --variant 1 --json --out "$tmp/$bad"
[ "$st" -eq 0 ] && python3 -c '
import json, sys
raw = sys.stdin.buffer.read()
d = json.loads(raw.decode("utf-8"))          # strict: fails on a raw \xff
assert b"\x1b" not in raw
f = d["files"][0]
assert "d\ufffd\x1bx/groundtrack-v1.csv" in f, f' <"$tmp/out" \
    && t_ok "--json: a non-UTF-8 path is valid UTF-8 (U+FFFD), ESC escaped" \
    || t_not_ok "--json: a non-UTF-8 path is valid UTF-8 (U+FFFD), ESC escaped" \
        "status $st: $(head -c 300 "$tmp/out")"

# ---- no raw control byte of the user's on the terminal ------------------
run "$tl" run groundtrack --set "p=1${esc}[31m"
[ "$st" -eq 2 ] && ! grep -q "$esc" "$tmp/err" && grep -qF 'p = "1\x1b[31m"' "$tmp/err" \
    && t_ok "--set value with ESC: the message shows \\x1b" \
    || t_not_ok "--set value with ESC: the message shows \\x1b" "$(od -c "$tmp/err" | head -5)"
run "$tl" run entry2d --table "$tmp/x${esc}]0;title$(printf '\007').csv"
[ "$st" -eq 2 ] && ! grep -q "$esc" "$tmp/err" && grep -qF 'x\x1b]0;title\x07.csv' "$tmp/err" \
    && t_ok "file name with ESC and BEL: escaped in the message" \
    || t_not_ok "file name with ESC and BEL: escaped in the message" "$(od -c "$tmp/err" | head -5)"
run "$tl" run "x${esc}[2J"
[ "$st" -eq 2 ] && ! grep -q "$esc" "$tmp/err" && grep -qF "unknown problem 'x\\x1b[2J'" "$tmp/err" \
    && t_ok "unknown problem with ESC: escaped" \
    || t_not_ok "unknown problem with ESC: escaped" "$(od -c "$tmp/err" | head -5)"
# getopt's own messages: said by trajlab, escaped, when a word holds ESC
run "$tl" run groundtrack "--x${esc}[31m"
[ "$st" -eq 2 ] && ! grep -q "$esc" "$tmp/err" \
    && grep -qF "run: unrecognized option '--x\x1b[31m'" "$tmp/err" \
    && t_ok "an unknown option with ESC: escaped" \
    || t_not_ok "an unknown option with ESC: escaped" "$(od -c "$tmp/err" | head -5)"
run "$tl" run groundtrack --out "d${esc}" --set
[ "$st" -eq 2 ] && grep -qF "run: option '--set' requires an argument" "$tmp/err" \
    && t_ok "a missing argument beside a word with ESC: said" \
    || t_not_ok "a missing argument beside a word with ESC: said" "$(cat "$tmp/err")"

# the files a run wrote, on stdout
run "$tl" run groundtrack --variant 1 --out "$tmp/w${esc}[31m" --record "$tmp/r${esc}.rec"
[ "$st" -eq 0 ] && ! grep -q "$esc" "$tmp/out" && grep -qF 'w\x1b[31m/groundtrack-v1.csv' "$tmp/out" \
    && grep -qF 'record '"$tmp"'/r\x1b.rec' "$tmp/out" \
    && t_ok "wrote FILE: a path with ESC escaped" \
    || t_not_ok "wrote FILE: a path with ESC escaped" "$(od -c "$tmp/out" | tail -5)"
# the same for the answer key and the report, which print their files too
run "$tl" key transfer --out "$tmp/k${esc}[31m"
[ "$st" -eq 0 ] && ! grep -q "$esc" "$tmp/out" && grep -qF 'k\x1b[31m/transfer-key.csv' "$tmp/out" \
    && t_ok "key: wrote FILE with ESC escaped" \
    || t_not_ok "key: wrote FILE with ESC escaped" "$(od -c "$tmp/out" | tail -5)"
run "$tl" report transfer --variant 1 --out "$tmp/p${esc}[31m"
[ "$st" -eq 0 ] && ! grep -q "$esc" "$tmp/out" && grep -qF 'p\x1b[31m/' "$tmp/out" \
    && t_ok "report: wrote FILE with ESC escaped" \
    || t_not_ok "report: wrote FILE with ESC escaped" "$(od -c "$tmp/out" | tail -5)"
# a table cell
printf 't [s],roll [deg]\n0,1%s[31m\n' "$esc" >"$tmp/cell.csv"
run "$tl" run entry2d --table "$tmp/cell.csv"
[ "$st" -eq 2 ] && ! grep -q "$esc" "$tmp/err" && grep -qF '\x1b' "$tmp/err" \
    && t_ok "table cell with ESC: escaped" \
    || t_not_ok "table cell with ESC: escaped" "$(od -c "$tmp/err" | head -5)"
t_done
