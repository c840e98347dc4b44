#!/bin/sh
# trajlab batch benchmark (issue 15, not part of make check): the wall time
# of `trajlab run ID --variant all --out DIR` (every variant of a lab, with
# all its figures, in one process on a pool of threads), median of 3 runs,
# for each of the book's five labs; then all five labs one after the other
# (the book's 100 variants with all their figures).
# Goals: a lab's 20 variants < 0.5 s wall; the 100 variants < 3 s wall.
# Usage: bench/bench_batch.sh [BUILD_DIR]   (default: build).
set -u
top_srcdir=$(cd "$(dirname "$0")/.." && pwd)
top_builddir=$(cd "${1:-$top_srcdir/build}" && pwd)
TRAJLAB_DATA=${TRAJLAB_DATA:-$top_srcdir/share}
export TRAJLAB_DATA
tl=$top_builddir/trajlab
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trajlab-bench-batch-XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
labs=$("$tl" list | awk '$3 == "lab" { print $1 }')
[ -n "$labs" ] || { echo "skip: bench_batch: trajlab list names no lab"; exit 0; }

bench_goal() { # NAME MEASURED UNIT GOAL (lower is better)
    awk -v n="$1" -v m="$2" -v u="$3" -v g="$4" 'BEGIN {
        r = m / g; printf "goal: %-34s %10.4g %-3s goal %-2s %-8.4g %-3s ratio %6.3f  %s\n",
            n, m, u, "<", g, u, r, r < 1 ? "met" : "MISSED"; exit !(r < 1) }'
}
# wall ID: the ms of one --variant all run (its files removed after)
wall() {
    rm -rf "$tmp/out"
    t0=$(date +%s%N)
    "$tl" run "$1" --variant all --out "$tmp/out" >/dev/null 2>"$tmp/err" || {
        echo "bench_batch: run $1 --variant all failed: $(head -c 300 "$tmp/err")" >&2
        echo 999999; return; }
    t1=$(date +%s%N)
    n=$(find "$tmp/out" -name '*.png' | wc -l)
    echo "note: $1: 20 variants, $n PNG files" >>"$tmp/notes"
    echo $(( (t1 - t0) / 1000000 ))
}
median3() { printf '%s\n%s\n%s\n' "$1" "$2" "$3" | sort -n | sed -n 2p; }

bad=0
total=0
for id in $labs; do
    m=$(median3 "$(wall "$id")" "$(wall "$id")" "$(wall "$id")")
    total=$((total + m))
    bench_goal "batch.${id}_20_variants" "$m" ms 500 || bad=1
done
# the whole book: the five labs in a row (the sum of their medians)
bench_goal batch.all_labs_100_variants "$total" ms 3000 || bad=1
sort -u "$tmp/notes"
echo "note: batch: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
exit $bad
