#!/bin/sh
# run's figure options (issue 13): --figures writes exactly the figures
# named, --dpi and --size give the PNG the pixels asked (read from its IHDR
# chunk), --compare-method and --overlay-variant write one figure of two
# runs, and every bad value or combination is refused by name (exit 2).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/cli_lib.sh"
export LANGUAGE=en

# pngs DIR: the figure files written there, sorted, on one line
pngs() { (cd "$1" && ls -- *.png 2>/dev/null | LC_ALL=C sort | tr '\n' ' '); }
# ihdr FILE: "WIDTH HEIGHT" from the PNG's IHDR (bytes 16-23, big-endian)
ihdr() {
    od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%d %d\n", (($1*256+$2)*256+$3)*256+$4, (($5*256+$6)*256+$7)*256+$8 }'
}
# is FILE A B DESCRIPTION: the file's text is "A B"
same() {
    if [ "$1" = "$2" ]; then t_ok "$3"; else t_not_ok "$3" "got '$1', wanted '$2'"; fi
}

# --figures
run "$tl" run entry -v 5 --figures load,heat --out "$tmp/f"
same "$st $(pngs "$tmp/f")" "0 entry-v5-heat.png entry-v5-load.png " \
    "--figures load,heat writes those two figures and no other"
run "$tl" run entry -v 5 --figures ground --out "$tmp/g"
same "$(pngs "$tmp/g")" "entry-v5-ground.png " "--figures ground writes the map alone"
run "$tl" run entry -v 5 --out "$tmp/all"
same "$(pngs "$tmp/all" | wc -w)" "5" "without --figures every figure of entry (5) is written"
expect 2 'entry has no figure "nope"; its figures: load, heat, hv, ground, ablation' \
    "an unknown figure is refused, naming the known ones" \
    "$tl" run entry --figures load,nope --out "$tmp/x"
expect 2 '--figures ""' "an empty --figures is refused" "$tl" run entry --figures "" --out "$tmp/x"
expect 2 'entry has no figure ""' "an empty item of --figures is refused" \
    "$tl" run entry --figures load, --out "$tmp/x"
expect 2 '--figures chooses the figures written: it goes with --out' \
    "--figures without --out is refused" "$tl" run entry --figures load
[ ! -e "$tmp/x" ] && t_ok "a refused --figures writes nothing" || t_not_ok "a refused --figures writes nothing"

# --dpi and --size: the IHDR; 170 x 110 mm at 300 dpi is round(170 / 25.4 * 300) = 2008 by
# round(110 / 25.4 * 300) = 1299 pixels
run "$tl" run entry -v 5 --figures load --dpi 300 --out "$tmp/d"
same "$(ihdr "$tmp/d/entry-v5-load.png")" "2008 1299" "--dpi 300 gives a 2008 x 1299 PNG"
run "$tl" run entry -v 5 --figures load --out "$tmp/d0"
same "$(ihdr "$tmp/d0/entry-v5-load.png")" "1004 650" "the default 150 dpi gives 1004 x 650"
run "$tl" run entry -v 5 --figures load --size 1200x800 --out "$tmp/s"
same "$(ihdr "$tmp/s/entry-v5-load.png")" "1200 800" "--size 1200x800 gives a 1200 x 800 PNG"
run "$tl" run entry -v 5 --figures load --size 640x480 --dpi 96 --out "$tmp/s2"
same "$(ihdr "$tmp/s2/entry-v5-load.png")" "640 480" "--size 640x480 --dpi 96 gives 640 x 480"
expect 2 '--dpi "49": allowed 50 to 600' "--dpi 49 is refused with the range" \
    "$tl" run entry --dpi 49 --out "$tmp/x"
expect 2 '--dpi "601": allowed 50 to 600' "--dpi 601 is refused" "$tl" run entry --dpi 601 --out "$tmp/x"
expect 2 '--dpi "abc"' "--dpi abc is refused" "$tl" run entry --dpi abc --out "$tmp/x"
expect 2 '--size 199x800: width and height allowed 200 to 6000' "--size 199x800 is refused" \
    "$tl" run entry --size 199x800 --out "$tmp/x"
expect 2 '--size 800x6001' "--size 800x6001 is refused" "$tl" run entry --size 800x6001 --out "$tmp/x"
expect 2 '--size "800": give WIDTHxHEIGHT' "--size 800 is refused" "$tl" run entry --size 800 --out "$tmp/x"
expect 2 '--dpi sets the pixels of PNG figures: it goes with --format png' \
    "--dpi with --format svg is refused" "$tl" run entry --dpi 300 --format svg --out "$tmp/x"

# one figure, two runs
run "$tl" run entry -v 5 --compare-method --figures load --out "$tmp/c"
same "$st $(pngs "$tmp/c")" "0 entry-v5-load-vs-book.png " \
    "--compare-method writes the figure of both methods, named for the other one"
run "$tl" run entry -v 5 --method book --compare-method --figures load --out "$tmp/c2"
same "$(pngs "$tmp/c2")" "entry-v5-book-load-vs-accurate.png " \
    "--compare-method from the book's method draws the accurate one beside it" 
run "$tl" run groundtrack -v 7 --overlay-variant 9 --out "$tmp/o"
same "$st $(pngs "$tmp/o")" "0 groundtrack-v7-map-vs-v9.png " \
    "--overlay-variant 9 writes variant 7's map with variant 9's"
run "$tl" run pontryagin --compare-method --out "$tmp/p"
t_check "a problem of other methods compares them too (pontryagin: analytic vs shooting)" \
    sh -c "ls '$tmp/p' | grep -q -- '-vs-shooting\.png\$'"
expect 2 '--compare-method: transfer has one method only' \
    "--compare-method of a one-method problem is refused" \
    "$tl" run transfer --compare-method --out "$tmp/x"
expect 2 '--overlay-variant: hohmann has no variants to overlay' \
    "--overlay-variant of a problem without variants is refused" \
    "$tl" run hohmann --overlay-variant 2 --out "$tmp/x"
expect 2 '--overlay-variant 21: groundtrack has variants 1 to 20' \
    "--overlay-variant out of range is refused with the range" \
    "$tl" run groundtrack --overlay-variant 21 --out "$tmp/x"
expect 2 '--overlay-variant 7: that is the variant run' \
    "--overlay-variant of the variant run itself is refused" \
    "$tl" run groundtrack -v 7 --overlay-variant 7 --out "$tmp/x"
expect 2 '--overlay-variant "0"' "--overlay-variant 0 is refused" \
    "$tl" run groundtrack --overlay-variant 0 --out "$tmp/x"
expect 2 '--compare-method and --overlay-variant cannot be used together' \
    "both options together are refused" \
    "$tl" run groundtrack --compare-method --overlay-variant 3 --out "$tmp/x"
expect 2 '--compare-method chooses the figures written: it goes with --out' \
    "--compare-method without --out is refused" "$tl" run entry --compare-method
[ ! -e "$tmp/x" ] && t_ok "refused combinations write nothing" || t_not_ok "refused combinations write nothing"

# the options are in the man page and in Russian
run "$tl" run --help
for o in --figures --dpi --size --compare-method --overlay-variant; do
    t_check "run --help has $o" grep -q -- "$o" "$tmp/out"
    t_check "the man page has $o" grep -q -- "$(echo "$o" | sed 's/-/\\\\-/g')" "$top_srcdir/man/trajlab.1"
done
LANGUAGE=ru "$tl" run --help >"$tmp/ru" 2>&1
t_check "run --help in Russian explains --compare-method" sh -c "grep -- '--compare-method' '$tmp/ru' | grep -q 'метод'"
LANGUAGE=ru "$tl" run groundtrack --overlay-variant 21 --out "$tmp/x" 2>"$tmp/err"
t_check "the refusal is said in Russian" grep -q "вариант" "$tmp/err"
t_done
