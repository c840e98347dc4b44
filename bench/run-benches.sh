#!/bin/sh
# Runs every benchmark of `make bench`, each to its end whatever the others
# did, and prints a summary: one line per goal (name, measured, goal,
# ratio, met/MISSED; the format of bench/bench_goal.h), one MISSED line
# for a bench that failed without reporting a goal, and one SKIPPED line
# for a bench that could not run here (its "skip: REASON" line), then the
# benches' "note: " lines (what a figure means). Exit
# status: 0 when every goal is met (or skipped), 1 otherwise.
#
#   bench/run-benches.sh [--log FILE] BENCH...
#
# A BENCH ending in .sh is run with sh and the build directory (the
# current one) as its argument (found here or under $BENCH_SRCDIR, the
# source tree); any other is a program of the build directory. FILE gets the
# whole output (bench/record-results.sh turns it into bench/RESULTS.md).
set -u
log=/dev/null
if [ "${1:-}" = --log ]; then
    log=$2
    shift 2
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trajlab-bench-run-XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/goals"
: >"$tmp/notes"
: >"$tmp/all"
t0=$(date +%s)
i=0
for b in "$@"; do
    i=$((i + 1))
    out=$tmp/out.$i
    : >"$out"
    name=$(basename "$b")
    echo "== $name" | tee -a "$tmp/all"
    case $b in
    *.sh)
        script=$b
        [ -f "$script" ] || script=${BENCH_SRCDIR:-.}/$b
        sh "$script" "$(pwd)" >"$out" 2>&1 &
        ;;
    *) "./$b" >"$out" 2>&1 & ;;
    esac
    pid=$!
    # follow the output while it runs
    tail -n +1 -s 0.1 -f --pid=$pid "$out" 2>/dev/null
    wait $pid
    rc=$?
    cat "$out" >>"$tmp/all"
    grep '^goal: ' "$out" >"$tmp/these"
    sed -n 's/^skip: \(.*\)/goal: '"$name"' SKIPPED: \1/p' "$out" >>"$tmp/these"
    if grep -q ' SKIPPED: ' "$tmp/these"; then
        :
    elif [ "$rc" -ne 0 ] && ! grep -q ' MISSED$' "$tmp/these"; then
        # a failure that is not a missed goal: the bench could not measure
        printf 'goal: %-34s %10s %-3s goal %-2s %-8s %-3s ratio %6s  %s\n' \
            "$name" "exit $rc" "" "=" "exit 0" "" "-" MISSED >>"$tmp/these"
    elif [ ! -s "$tmp/these" ]; then
        printf 'goal: %-34s %10s %-3s goal %-2s %-8s %-3s ratio %6s  %s\n' \
            "$name" "exit 0" "" "=" "exit 0" "" "-" met >>"$tmp/these"
    fi
    cat "$tmp/these" >>"$tmp/goals"
    grep '^note: ' "$out" >>"$tmp/notes"
done
t1=$(date +%s)
n=$(wc -l <"$tmp/goals")
missed=$(grep -c ' MISSED$' "$tmp/goals")
skipped=$(grep -c ' SKIPPED: ' "$tmp/goals")
{
    echo
    echo "== summary: $n goals, $((n - missed - skipped)) met, $missed missed, $skipped skipped ($((t1 - t0)) s wall;" \
        "$(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg))"
    sed 's/^goal: /  /' "$tmp/goals"
    sed 's/^note: /  (/; s/$/)/' "$tmp/notes"
} | tee -a "$tmp/all"
cp "$tmp/all" "$log" 2>/dev/null
[ "$missed" -eq 0 ]
