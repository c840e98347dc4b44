#!/bin/sh
# The Russian catalogue is complete for every message the sources say:
# the interface's strings (_ and N_), the engine's error formats
# (tl_error_set, tl_error_add, tl_result_fail) and the command line's
# (cli_fail) and the strings they take as arguments (TL_N_). The engine's
# data strings (labels, units) are not literals
# at a call and are checked by tests/test_l10n instead.
. "$top_srcdir/tests/tap.sh"
for t in xgettext msgattrib msgfmt; do
    command -v $t >/dev/null 2>&1 || { echo "1..0 # SKIP $t is not installed (package gettext)"; exit 0; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
po="$top_srcdir/po/ru.po"

find "$top_srcdir/src" -name '*.c' | LC_ALL=C sort >"$tmp/files"
if xgettext --from-code=UTF-8 --language=C --no-wrap \
        --keyword=_ --keyword=N_ --keyword=TL_N_ --keyword=tl_error_set:3 --keyword=tl_error_add:2 \
        --keyword=tl_result_fail:3 --keyword=cli_fail:2 \
        -f "$tmp/files" -o "$tmp/src.pot" 2>"$tmp/err"; then
    t_ok "xgettext reads every source file"
else
    t_not_ok "xgettext reads every source file" "$(cat "$tmp/err")"
fi

# msgids with a word in them once the conversions and escapes are gone:
# "%s" and "%s: %s" need no translation, "unknown command '%s'" does
words() {
    sed -n 's/^msgid "\(.*\)"$/\1/p' "$1" | awk '{
        s = $0
        gsub(/%[-+ #0-9.]*(hh|h|ll|l|z)?[diouxXfFeEgGaAcs%]/, "", s)
        gsub(/\\[nt"\\]/, " ", s)
        if (s ~ /[A-Za-z][A-Za-z]/) print $0 }' | LC_ALL=C sort -u
}
words "$tmp/src.pot" >"$tmp/wanted"
msgattrib --translated --no-fuzzy --no-obsolete --no-wrap "$po" -o "$tmp/done.po"
sed -n 's/^msgid "\(.*\)"$/\1/p' "$tmp/done.po" | LC_ALL=C sort -u >"$tmp/have"
LC_ALL=C comm -23 "$tmp/wanted" "$tmp/have" >"$tmp/missing"

n=$(wc -l <"$tmp/wanted")
if [ "$n" -gt 100 ]; then t_ok "the sources say $n messages with words"
else t_not_ok "the sources say $n messages with words" "expected more than 100: are the keywords right?"; fi
if [ ! -s "$tmp/missing" ]; then t_ok "po/ru.po translates every one of them"
else t_not_ok "po/ru.po translates every one of them" "missing:" "$(sed 's/^/  /' "$tmp/missing")"; fi
if msgfmt -c -o /dev/null "$po" 2>"$tmp/err"; then t_ok "msgfmt -c: the translations keep their formats"
else t_not_ok "msgfmt -c: the translations keep their formats" "$(cat "$tmp/err")"; fi
t_done
