#!/bin/sh
# run --preview: the figures as text after the summary, braille under a
# UTF-8 locale and ASCII under LANG=C, sized to COLUMNS x LINES, with a
# legend of line styles; run --mono; and their refusals.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export TRAJLAB_DATA="$top_srcdir/share"

# the braille block U+2800..U+28FF is e2 a0 80 .. e2 a3 bf in UTF-8
braille() { LC_ALL=C grep -c "$(printf '\342[\240-\243]')" "$1"; }

env -u LANGUAGE LC_ALL=C.UTF-8 COLUMNS=72 LINES=20 "$tl" run entry --preview >"$tmp/u8" 2>"$tmp/err"
st=$?
[ "$st" -eq 0 ] && t_ok "run --preview exits 0" || t_not_ok "run --preview exits 0" "status $st: $(cat "$tmp/err")"
n=$(braille "$tmp/u8")
[ "$n" -ge 50 ] && t_ok "UTF-8: braille lines ($n)" || t_not_ok "UTF-8: braille lines" "$n lines"
# every figure the problem has, by its title (the summary comes first)
for title in "Load factor n(t)" "Heat flux f_k(t)" "Altitude h(t) and speed V(t)"; do
    t_check "the preview draws \"$title\"" grep -q "^$title" "$tmp/u8"
done
# two curves on twin axes: a legend line each, the solid and the dashed
# sample (tl_render_preview_pattern 0xFF, 0x3F: cells 2812 x 4 and
# 2812 x 3 + 2800), the right axis's range on the second
t_check "the legend shows the solid sample" grep -q "^  ⠒⠒⠒⠒ f_k$" "$tmp/u8"
t_check "the legend shows the dashed sample and the right axis" grep -q "^  ⠒⠒⠒⠀ T_w (right axis" "$tmp/u8"
# sized to the terminal: no line of a figure is wider than COLUMNS
w=$(sed -n '/^Load factor/,$p' "$tmp/u8" | grep -v "^[A-Z]" | LC_ALL=C.UTF-8 wc -L)
[ "$w" -le 72 ] && [ "$w" -ge 60 ] && t_ok "figures fit COLUMNS=72 ($w)" || t_not_ok "figures fit COLUMNS=72" "widest line $w"
# each figure fills LINES - 1 lines (one is left for the prompt): title,
# plot rows, x line, a legend line per curve
for t in "Load factor n(t)" "Heat flux f_k(t)"; do
    n=$(sed -n "/^$t/,/^\$/p" "$tmp/u8" | grep -c .)
    [ "$n" -eq 19 ] && t_ok "\"$t\" fills LINES - 1 = 19 lines" || t_not_ok "\"$t\" fills LINES - 1 = 19 lines" "$n lines"
done

env -u LANGUAGE LC_ALL=C LANG=C COLUMNS=72 LINES=20 "$tl" run entry --preview >"$tmp/c" 2>"$tmp/err"
st=$?
[ "$st" -eq 0 ] && t_ok "LANG=C: run --preview exits 0" || t_not_ok "LANG=C: run --preview exits 0" "status $st"
# the figures (the summary's units are the catalogue's business)
sed -n '/^Load factor/,$p' "$tmp/c" >"$tmp/cfig"
if LC_ALL=C grep -q "$(printf '[\200-\377]')" "$tmp/cfig"; then t_not_ok "LANG=C: the figures are ASCII only" "$(LC_ALL=C grep -n "$(printf '[\200-\377]')" "$tmp/cfig" | head -3)"
else t_ok "LANG=C: the figures are ASCII only"; fi
t_check "LANG=C: the figures are there" test -s "$tmp/cfig"
t_check "LANG=C: curve characters in the legend" grep -q "^  \*\*\*\* f_k$" "$tmp/c"
t_check "LANG=C: the second curve's character" grep -q "^  oooo T_w" "$tmp/c"
t_check "LANG=C: the curves drawn with them" grep -q "^ *[0-9.e+-]* .*[*o]" "$tmp/c"

# in Russian: the words of the figures and the legend
env -u LANGUAGE LC_ALL=C.UTF-8 COLUMNS=80 LINES=24 "$tl" --lang ru run entry --preview >"$tmp/ru" 2>"$tmp/err"
t_check "--lang ru: the titles in Russian" grep -q "^Перегрузка n(t)" "$tmp/ru"
t_check "--lang ru: the right axis in Russian" grep -q "(правая ось" "$tmp/ru"

"$tl" run entry --preview --json >"$tmp/out" 2>"$tmp/err"
st=$?
[ "$st" -eq 2 ] && grep -q -- "--preview does not go with --json" "$tmp/err" && t_ok "--preview with --json is refused" || t_not_ok "--preview with --json is refused" "status $st: $(cat "$tmp/err")"
"$tl" run entry --mono >"$tmp/out" 2>"$tmp/err"
st=$?
[ "$st" -eq 2 ] && grep -q -- "--mono goes with --out" "$tmp/err" && t_ok "--mono without --out is refused" || t_not_ok "--mono without --out is refused" "status $st: $(cat "$tmp/err")"

# --mono: the SVG's curves are dashed (no dash array without it)
"$tl" run entry --out "$tmp/m" --format svg --mono >/dev/null 2>"$tmp/err"
"$tl" run entry --out "$tmp/c" --format svg >/dev/null 2>"$tmp/err"
t_check "--mono: the heat figure's second curve is dashed" grep -q "stroke-dasharray:12.5,6.25" "$tmp/m/entry-v1-heat.svg"
if grep -q "stroke-dasharray:12.5,6.25" "$tmp/c/entry-v1-heat.svg"; then t_not_ok "colour figures: that curve is not dashed"
else t_ok "colour figures: that curve is not dashed"; fi
t_done
