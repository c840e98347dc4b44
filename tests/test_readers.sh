#!/bin/sh
# The CLI's readers and paths (issue 14): --table refuses a FIFO and
# /dev/zero at once and reads the units of its header; "~" in --out and
# --table is HOME, as a shell would have it; an installed trajlab reads its
# data only from its prefix or TRAJLAB_DATA, never from the source tree.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() { "$@" >"$tmp/out" 2>"$tmp/err"; st=$?; }
# a reader that blocks or reads without end fails here after 10 s
limited() { timeout 10 "$@"; }

mkfifo "$tmp/fifo.csv"
run limited "$tl" run entry2d --table "$tmp/fifo.csv"
[ "$st" -eq 2 ] && grep -q "fifo.csv: not a regular file (a FIFO)" "$tmp/err" \
    && t_ok "--table FIFO: refused at once, exit 2" \
    || t_not_ok "--table FIFO: refused at once, exit 2" "status $st: $(cat "$tmp/err")"
ln -s /dev/zero "$tmp/zero.csv"
run limited "$tl" run entry2d --table "$tmp/zero.csv"
[ "$st" -eq 2 ] && grep -q "zero.csv: not a regular file (a character device)" "$tmp/err" \
    && t_ok "--table link to /dev/zero: refused at once" \
    || t_not_ok "--table link to /dev/zero: refused at once" "status $st: $(cat "$tmp/err")"

# the same roll program in two units: t [min], roll [rad] = t [s], roll [deg]
printf 't [s],roll [deg]\n0,30\n300,60\n600,0\n' >"$tmp/deg.csv"
printf 't [min],roll [rad]\n0,0.52359877559829882\n5,1.0471975511965976\n10,0\n' >"$tmp/rad.csv"
"$tl" run entry2d --table "$tmp/deg.csv" >"$tmp/a.s" 2>"$tmp/a.err"; sa=$?
"$tl" run entry2d --table "$tmp/rad.csv" >"$tmp/b.s" 2>"$tmp/b.err"; sb=$?
# and a program in other units than it says is another program
printf 't [s],roll [rad]\n0,30\n300,60\n600,0\n' >"$tmp/lie.csv"
"$tl" run entry2d --table "$tmp/lie.csv" >"$tmp/c.s" 2>&1
[ "$sa" -eq 0 ] && [ "$sb" -eq 0 ] && grep -q "n_max" "$tmp/a.s" && cmp -s "$tmp/a.s" "$tmp/b.s" \
    && ! cmp -s "$tmp/a.s" "$tmp/c.s" \
    && t_ok "--table: minutes and radians read as the same program in s and deg" \
    || t_not_ok "--table: minutes and radians read as the same program in s and deg" \
        "status $sa $sb: $(cat "$tmp/a.err" "$tmp/b.err")"
printf 't [sec],roll\n0,1\n10,1\n' >"$tmp/sec.csv"
run "$tl" run entry2d --table "$tmp/sec.csv"
[ "$st" -eq 2 ] && grep -q '"t \[sec\]": unknown unit (the column takes s, min, h)' "$tmp/err" \
    && t_ok "--table: an unknown unit is refused by name" \
    || t_not_ok "--table: an unknown unit is refused by name" "status $st: $(cat "$tmp/err")"

# "~": HOME, whether the shell expanded it or not
mkdir "$tmp/home" "$tmp/cwd"
cp "$tmp/deg.csv" "$tmp/home/roll.csv"
(cd "$tmp/cwd" && HOME="$tmp/home" "$tl" run groundtrack --variant 3 --out '~/res' >/dev/null 2>&1)
[ -s "$tmp/home/res/groundtrack-v3.csv" ] && [ ! -e "$tmp/cwd/~" ] \
    && t_ok '--out ~/res writes into $HOME/res, no directory "~"' \
    || t_not_ok '--out ~/res writes into $HOME/res, no directory "~"' "$(ls -R "$tmp/cwd" "$tmp/home")"
(cd "$tmp/cwd" && HOME="$tmp/home" "$tl" run entry2d --table '~/roll.csv' >/dev/null 2>"$tmp/err")
[ $? -eq 0 ] && t_ok '--table ~/roll.csv reads $HOME/roll.csv' \
    || t_not_ok '--table ~/roll.csv reads $HOME/roll.csv' "$(cat "$tmp/err")"
(cd "$tmp/cwd" && env -u HOME "$tl" run groundtrack --out '~/res' >/dev/null 2>"$tmp/err")
st=$?
[ "$st" -eq 2 ] && grep -q 'HOME is not set' "$tmp/err" && [ ! -e "$tmp/cwd/~" ] \
    && t_ok '--out ~ without HOME: refused, nothing written' \
    || t_not_ok '--out ~ without HOME: refused, nothing written' "status $st: $(cat "$tmp/err")"

# an installed trajlab, its share missing: it must not find the source
# tree's data (a DESTDIR install is not at its prefix, like a moved one)
# (what `make install` puts in bindir is this binary: static libraries)
mkdir -p "$tmp/dest/bin"
bin="$tmp/dest/bin/trajlab"
cp "$tl" "$bin"
(cd "$tmp/cwd" && env -u TRAJLAB_DATA "$bin" run groundtrack --variant 3 >"$tmp/out" 2>"$tmp/err")
st=$?
[ "$st" -ne 0 ] && grep -q "variants/groundtrack.csv" "$tmp/err" && ! grep -q "$top_srcdir" "$tmp/err" \
    && t_ok "an installed trajlab without its share does not read the source tree" \
    || t_not_ok "an installed trajlab without its share does not read the source tree" \
        "status $st: $(cat "$tmp/err")"
(cd "$tmp/cwd" && TRAJLAB_DATA="$top_srcdir/share" "$bin" run groundtrack --variant 3 >/dev/null 2>"$tmp/err")
[ $? -eq 0 ] && t_ok "an installed trajlab reads TRAJLAB_DATA" \
    || t_not_ok "an installed trajlab reads TRAJLAB_DATA" "$(cat "$tmp/err")"
t_done
