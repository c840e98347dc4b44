#!/bin/sh
# trajlab UI benchmark (not part of make check):
#   1. start-up to the main menu: the wall time of a whole session that
#      draws the main menu and quits at once ('q' waiting on the terminal
#      before the program starts), under script(1), best of N runs;
#   2. the peak resident memory (VmHWM) of a session that opens the
#      ground-track lab, runs variant 7, previews the map and exports the
#      PNG, read from /proc before quitting (through tmux).
# Usage: bench/bench_ui.sh [BUILD_DIR]   (default: build). Limits of the
# issue: start-up < 100 ms, resident memory < 20 MB.
set -u
top_srcdir=$(cd "$(dirname "$0")/.." && pwd)
top_builddir=$(cd "${1:-$top_srcdir/build}" && pwd)
TRAJLAB_DATA=${TRAJLAB_DATA:-$top_srcdir/share}
export top_srcdir top_builddir TRAJLAB_DATA
command -v tmux >/dev/null 2>&1 || { echo "skip: bench_ui: tmux is not installed"; exit 0; }
command -v script >/dev/null 2>&1 || { echo "skip: bench_ui: script(1) is not installed"; exit 0; }
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

runs=20
best=999999
for i in $(seq 1 $runs); do
    t0=$(date +%s%N)
    printf q | env -i PATH=/usr/bin:/bin HOME="$ui_tmp/home" XDG_STATE_HOME="$ui_tmp/bench" \
        TERM=xterm-256color LANG=C.UTF-8 LC_ALL=C.UTF-8 TRAJLAB_DATA="$TRAJLAB_DATA" \
        script -qfec "$tl" "$ui_tmp/typescript" >/dev/null 2>&1
    t1=$(date +%s%N)
    ms=$(( (t1 - t0) / 1000000 ))
    [ "$ms" -lt "$best" ] && best=$ms
done
grep -aq "Chapter 1" "$ui_tmp/typescript" || { echo "bench_ui: the main menu was not drawn"; exit 1; }
echo "start-up to the main menu and quit: best of $runs sessions: $best ms (limit 100 ms)"

ui_start
ui_wait "Chapter 1" 10 || { echo "bench_ui: no main menu"; exit 1; }
pid=$(ui_pid)
ui_select "Lab  *Ground track of an Earth satellite" >/dev/null
ui_keys Enter
ui_wait "No\." >/dev/null
ui_type 7
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
ui_keys F5
ui_wait "perigee radius" 20 >/dev/null
ui_type f
ui_keys Enter
ui_wait "Ground track: latitude" 10 >/dev/null
ui_type e
ui_wait "Directory" >/dev/null
ui_keys Enter
ui_wait "groundtrack-v7-map.png" 30 >/dev/null
ui_grab; [ -r "/proc/$pid/status" ] || { echo "bench_ui: pid $pid gone"; ui_dump; }
hwm=$(sed -n 's/^VmHWM:[[:space:]]*\([0-9]*\) kB/\1/p' "/proc/$pid/status")
rss=$(sed -n 's/^VmRSS:[[:space:]]*\([0-9]*\) kB/\1/p' "/proc/$pid/status")
ui_keys F10
ui_wait_exit 10 >/dev/null
echo "a session (run, preview, export of groundtrack v7): peak resident $hwm kB, now $rss kB (limit 20480 kB)"
# the goal lines of bench/bench_goal.h
bench_goal() { # NAME MEASURED UNIT GOAL (lower is better)
    awk -v n="$1" -v m="$2" -v u="$3" -v g="$4" 'BEGIN {
        r = m / g; printf "goal: %-34s %10.4g %-3s goal %-2s %-8.4g %-3s ratio %6.3f  %s\n",
            n, m, u, "<", g, u, r, r < 1 ? "met" : "MISSED"; exit !(r < 1) }'
}
bench_goal ui.startup_to_menu "$best" ms 100; a=$?
bench_goal ui.session_peak_rss "$(awk -v k="${hwm:-99999}" 'BEGIN { print k / 1024 }')" MB 20; b=$?
[ $a -eq 0 ] && [ $b -eq 0 ]
