#!/bin/sh
# The Russian catalogue is complete for every message trajlab says: the
# extraction of `make update-po` (po/extract.sh: the interface's _ and N_,
# the engine's and the command line's error formats and the strings they
# take as arguments, text outputs, and the problems' descriptor strings
# that tools/descriptor-strings lists from the registry), every message
# with a word in it translated in po/ru.po, the formats kept (msgfmt -c),
# and po/trajlab.pot up to date.
. "$top_srcdir/tests/tap.sh"
for t in xgettext msgattrib msgfmt msgmerge; do
    command -v $t >/dev/null 2>&1 || { echo "1..0 # SKIP $t is not installed (package gettext)"; exit 0; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
po="$top_srcdir/po/ru.po"

if "$top_builddir/tools/descriptor-strings" >"$tmp/descriptor-strings.c" 2>"$tmp/err"; then
    n=$(grep -c '^N_(' "$tmp/descriptor-strings.c")
    if [ "$n" -gt 200 ]; then t_ok "the registry's descriptors hold $n strings"
    else t_not_ok "the registry's descriptors hold $n strings" "expected more than 200"; fi
else
    t_not_ok "tools/descriptor-strings lists the registry's strings" "$(cat "$tmp/err")"
fi
if sh "$top_srcdir/po/extract.sh" "$top_srcdir" "$tmp/descriptor-strings.c" "$tmp/trajlab.pot" \
        2>"$tmp/err"; then
    t_ok "po/extract.sh reads every source file"
else
    t_not_ok "po/extract.sh reads every source file" "$(cat "$tmp/err")"
fi

# The msgids of a PO file, one a line, continuation lines joined.
msgids() {
    awk '/^msgid "/ { id = substr($0, 8); sub(/"$/, "", id); on = 1; next }
         on && /^"/ { s = substr($0, 2); sub(/"$/, "", s); id = id s; next }
         on { if (id != "") print id; on = 0 }
         END { if (on && id != "") print id }' "$1"
}
# Those with a word in them once the conversions and escapes are gone, by
# the rule of tests/l10n_util.h: a run of two or more Latin letters that is
# not a subscript ("%s: %s" and "n_max" need no translation).
words() {
    awk '{
        s = $0
        gsub(/%[-+ #0-9.]*(hh|h|ll|l|z)?[diouxXfFeEgGaAcs%]/, " ", s)
        gsub(/\\[nt"\\]/, " ", s)
        t = s
        while (match(t, /[A-Za-z][A-Za-z]+/)) {
            if (RSTART == 1 || substr(t, RSTART - 1, 1) != "_") { print $0; break }
            t = substr(t, RSTART + RLENGTH)
        }
    }' | LC_ALL=C sort -u
}
msgids "$tmp/trajlab.pot" | words >"$tmp/wanted"
msgattrib --translated --no-fuzzy --no-obsolete --no-wrap "$po" -o "$tmp/done.po"
msgids "$tmp/done.po" | LC_ALL=C sort -u >"$tmp/have"
LC_ALL=C comm -23 "$tmp/wanted" "$tmp/have" >"$tmp/missing"

n=$(wc -l <"$tmp/wanted")
if [ "$n" -gt 300 ]; then t_ok "trajlab says $n messages with words"
else t_not_ok "trajlab says $n messages with words" "expected more than 300: are the keywords right?"; fi
if [ ! -s "$tmp/missing" ]; then t_ok "po/ru.po translates every one of them"
else t_not_ok "po/ru.po translates every one of them" "missing:" "$(sed 's/^/  /' "$tmp/missing")"; fi
if msgfmt -c -o /dev/null "$po" 2>"$tmp/err"; then t_ok "msgfmt -c: the translations keep their formats"
else t_not_ok "msgfmt -c: the translations keep their formats" "$(cat "$tmp/err")"; fi

# The template in the tree lists what the extraction finds (make update-po).
msgids "$tmp/trajlab.pot" | LC_ALL=C sort -u >"$tmp/fresh"
if [ -f "$top_srcdir/po/trajlab.pot" ]; then
    msgids "$top_srcdir/po/trajlab.pot" | LC_ALL=C sort -u >"$tmp/kept"
    if cmp -s "$tmp/fresh" "$tmp/kept"; then t_ok "po/trajlab.pot is up to date"
    else t_not_ok "po/trajlab.pot is up to date" "run make update-po; new (+) and gone (-):" \
        "$(LC_ALL=C diff "$tmp/kept" "$tmp/fresh" | sed -n 's/^> /+ /p; s/^< /- /p' | head -40)"; fi
else
    t_not_ok "po/trajlab.pot is up to date" "there is none: run make update-po"
fi
t_done
