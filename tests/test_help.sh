#!/bin/sh
# `trajlab help ID`: the theory page of a problem, byte for byte the page
# file of the language asked (--lang ru), a command's name still wins,
# an unknown name exits 2 naming both lists; the pages installed are the
# pages in share/help (share/help/help.am names each); the man page and
# --help tell of `help ID`.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
share="$top_srcdir/share"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() { "$@" >"$tmp/out" 2>"$tmp/err"; st=$?; }

for id in $("$tl" list | awk '{print $1}'); do
    run env -u LANGUAGE "$tl" help "$id"
    if [ "$st" -eq 0 ] && cmp -s "$tmp/out" "$share/help/$id.en.txt"; then t_ok "help $id prints its English page"
    else t_not_ok "help $id prints its English page" "status $st: $(head -c 300 "$tmp/err")"; fi
    run "$tl" --lang ru help "$id"
    if [ "$st" -eq 0 ] && cmp -s "$tmp/out" "$share/help/$id.ru.txt"; then t_ok "--lang ru help $id prints its Russian page"
    else t_not_ok "--lang ru help $id prints its Russian page" "status $st: $(head -c 300 "$tmp/err")"; fi
done
run env LANGUAGE=ru "$tl" help entry
t_check "LANGUAGE=ru help entry prints the Russian page" cmp -s "$tmp/out" "$share/help/entry.ru.txt"

run "$tl" help run
t_check "help run still shows the run command's help" grep -q "^Usage: trajlab run ID" "$tmp/out"
run "$tl" help nosuch
[ "$st" -eq 2 ] && grep -q "the commands are: list, .*run" "$tmp/err" && grep -q "the problems are: frames, .*entry" "$tmp/err" \
    && t_ok "help nosuch exits 2 naming the commands and the problems" \
    || t_not_ok "help nosuch exits 2 naming the commands and the problems" "status $st: $(cat "$tmp/err")"
run "$tl" help entry extra
[ "$st" -eq 2 ] && t_ok "help with two words is a usage error" || t_not_ok "help with two words is a usage error" "status $st"
run "$tl" help entry
[ "$st" -eq 0 ] && ! "$tl" help entry >/dev/full 2>/dev/null && t_ok "help ID > /dev/full fails" \
    || t_not_ok "help ID > /dev/full fails"

# a missing Russian page: the English one with the note, in Russian
mkdir -p "$tmp/data/help"
cp -R "$share/variants" "$share/maps" "$tmp/data/"
cp "$share/help/entry.en.txt" "$tmp/data/help/"
run env TRAJLAB_DATA="$tmp/data" "$tl" --lang ru help entry
[ "$st" -eq 0 ] && head -n 1 "$tmp/out" | grep -q "^(Эта страница" && tail -n +3 "$tmp/out" | cmp -s - "$share/help/entry.en.txt" \
    && t_ok "a missing Russian page falls back to English after a Russian note" \
    || t_not_ok "a missing Russian page falls back to English after a Russian note" "status $st: $(head -n 2 "$tmp/out")"
rm "$tmp/data/help/entry.en.txt"
run env TRAJLAB_DATA="$tmp/data" "$tl" help entry
[ "$st" -eq 1 ] && grep -q "help/entry.en.txt" "$tmp/err" && t_ok "no page at all: exit 1 naming the file" \
    || t_not_ok "no page at all: exit 1 naming the file" "status $st: $(cat "$tmp/err")"

# every page in share/help is installed (help.am), and nothing else
listed=$(grep -o 'share/help/[a-z0-9]*\.[a-z]*\.txt' "$share/help/help.am" | sort)
present=$(cd "$top_srcdir" && ls share/help/*.txt | sort)
[ "$listed" = "$present" ] && t_ok "share/help/help.am installs every page" \
    || t_not_ok "share/help/help.am installs every page" "listed: $(echo $listed | head -c 200)"

run "$tl" --help
t_check "--help names help ID" grep -q "help  *\[COMMAND | ID\]" "$tmp/out"
t_check "the man page documents help ID" grep -q 'theory page' "$top_srcdir/man/trajlab.1"
run "$tl" --lang ru --help
t_check "--help in Russian tells of the theory page" grep -q "теор" "$tmp/out"
t_done
