#!/bin/sh
# The program starts without the figure libraries (issue 15): trajlab has
# no NEEDED entry for cairo, pango, libpng, fontconfig or X11 (they were
# three quarters of its start-up), a run without figures loads none of
# them (the dynamic loader's own account, LD_DEBUG=libs), and the first
# figure loads them with trajlab-figures.so and is written whole.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export LANGUAGE=en
heavy='lib(cairo|pango[a-z0-9]*|png16|fontconfig|X11|xcb|glib|gobject|harfbuzz|freetype)[-.]'

needed=$(readelf -d "$tl" 2>&1 | grep NEEDED | grep -E "$heavy" | tr '\n' ' ')
if [ -z "$needed" ] && readelf -d "$tl" | grep -q NEEDED; then t_ok "trajlab needs no figure library"
else t_not_ok "trajlab needs no figure library" "NEEDED: $needed"; fi

# loaded FILE: the libraries the loader opened, by name, on one line
loaded() { grep -E 'calling init: ' "$1" | sed 's|.*/||' | tr '\n' ' '; }
for args in "--version" "run entry" "run entry --json" "list"; do
    # shellcheck disable=SC2086
    LD_DEBUG=libs "$tl" $args >"$tmp/out" 2>"$tmp/dbg"; st=$?
    libs=$(loaded "$tmp/dbg")
    if [ "$st" -eq 0 ] && ! echo "$libs" | grep -qE "$heavy|trajlab-figures"; then
        t_ok "trajlab $args loads no figure library"
    else t_not_ok "trajlab $args loads no figure library" "status $st, loaded: $libs"; fi
done

LD_DEBUG=libs "$tl" run entry --figures load --out "$tmp/d" >"$tmp/out" 2>"$tmp/dbg"; st=$?
libs=$(loaded "$tmp/dbg")
if [ "$st" -eq 0 ] && echo "$libs" | grep -q 'trajlab-figures.so' && echo "$libs" | grep -q 'libcairo'; then
    t_ok "the first figure loads trajlab-figures.so and cairo"
else t_not_ok "the first figure loads trajlab-figures.so and cairo" "status $st, loaded: $libs"; fi
# a PNG: its signature, and its IEND chunk last
sig=$(od -An -tx1 -N8 "$tmp/d/entry-v1-load.png" 2>/dev/null | tr -d ' \n')
end=$(tail -c 8 "$tmp/d/entry-v1-load.png" 2>/dev/null | od -An -c | tr -d ' \n')
if [ "$sig" = 89504e470d0a1a0a ] && [ "$end" = 'IEND256B`202' ]; then t_ok "the figure is a whole PNG"
else t_not_ok "the figure is a whole PNG" "signature $sig, end $end"; fi
t_done
