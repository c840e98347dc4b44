#!/bin/sh
# issue 14: one name per quantity (doc/glossary.md). The truth is the
# glossary's table: for each quantity, the names it must not take ("not")
# in English (every msgid of the extraction: messages and the problems'
# descriptor strings, and the English theory pages) and in Russian (every
# msgstr of po/ru.po, and the Russian theory pages), except in
# texts about another quantity spelled alike ("but"). The failure lists
# every text that names a quantity the other way.
. "$top_srcdir/tests/tap.sh"
for t in xgettext msgattrib; do
    command -v $t >/dev/null 2>&1 || { echo "1..0 # SKIP $t is not installed (package gettext)"; exit 0; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$top_builddir/tools/descriptor-strings" >"$tmp/descriptor-strings.c" 2>/dev/null &&
    sh "$top_srcdir/po/extract.sh" "$top_srcdir" "$tmp/descriptor-strings.c" "$tmp/trajlab.pot" ||
    { t_not_ok "the messages are extracted"; t_done; exit 1; }
# one text a line: the msgids of the extraction, the msgstrs of ru.po
msgattrib --no-wrap --no-obsolete "$tmp/trajlab.pot" | sed -n 's/^msgid "\(.*\)"$/\1/p' >"$tmp/en"
msgattrib --no-wrap --no-obsolete "$top_srcdir/po/ru.po" | sed -n 's/^msgstr\(\[[0-9]\]\)\{0,1\} "\(.*\)"$/\2/p' >"$tmp/ru"
# and the theory pages (share/help), a line a text
cat "$top_srcdir"/share/help/*.en.txt >>"$tmp/en"
cat "$top_srcdir"/share/help/*.ru.txt >>"$tmp/ru"
[ "$(wc -l <"$tmp/en")" -gt 1000 ] && [ "$(wc -l <"$tmp/ru")" -gt 1000 ] &&
    t_ok "the texts of both languages are read" || t_not_ok "the texts of both languages are read"

# the table rows: | quantity | symbol | English | not | Russian | not (Russian) | but |
sed -n '/^| quantity /,/^$/p' "$top_srcdir/doc/glossary.md" | tail -n +3 | sed 's/\\|/\x01/g' >"$tmp/rows"
[ -s "$tmp/rows" ] && t_ok "doc/glossary.md has its table" || t_not_ok "doc/glossary.md has its table"
while IFS='|' read -r _ quantity _ en en_not ru ru_not but _; do
    quantity=$(echo "$quantity" | sed 's/^ *//; s/ *$//')
    but=$(echo "$but" | sed 's/^ *//; s/ *$//' | tr '\001' '|')
    for lang in en ru; do
        if [ $lang = en ]; then not=$en_not; else not=$ru_not; fi
        not=$(echo "$not" | sed 's/^ *//; s/ *$//' | tr '\001' '|')
        [ -n "$not" ] || continue
        # whole English words; Russian by its stems (bytes: any locale)
        if [ $lang = en ]; then grep -Eiw -- "$not" "$tmp/$lang" >"$tmp/hits" || true
        else grep -E -- "$not" "$tmp/$lang" >"$tmp/hits" || true; fi
        if [ -n "$but" ]; then grep -Eiv -- "$but" "$tmp/hits" >"$tmp/bad" || true
        else cp "$tmp/hits" "$tmp/bad"; fi
        if [ -s "$tmp/bad" ]; then
            t_not_ok "$lang: $quantity is never \"$not\"" "$(head -20 "$tmp/bad")"
        else
            t_ok "$lang: $quantity is never \"$not\""
        fi
    done
done <"$tmp/rows"

# English mode has no Cyrillic (the book's subscripts are spelled in Latin:
# I_уд is I_sp) but for the book's own words quoted in it
quoted='МДж/км²|угол места'
LC_ALL=C grep -n "$(printf '[\320\321][\200-\277]')" "$tmp/en" | grep -Ev "$quoted" >"$tmp/cyr" || true
[ -s "$tmp/cyr" ] && t_not_ok "the English texts have no Cyrillic" "$(head -20 "$tmp/cyr")" ||
    t_ok "the English texts have no Cyrillic"
LC_ALL=C grep -n "$(printf '[\320\321][\200-\277]')" "$top_srcdir"/share/help/*.en.txt |
    grep -Ev "$quoted" >"$tmp/cyr" || true
[ -s "$tmp/cyr" ] && t_not_ok "the English theory pages have no Cyrillic" "$(head -20 "$tmp/cyr")" ||
    t_ok "the English theory pages have no Cyrillic"
t_done
