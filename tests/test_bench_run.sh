#!/bin/sh
# The harness of `make bench` (bench/run-benches.sh, bench/record-results.sh)
# on fake benches whose outcome is known: every bench runs even after one
# misses its goal, each goal gets its line, a failure without a goal line
# and a skip are reported as such, the exit status says whether all goals
# were met; RESULTS.md keeps the other sections when one is replaced.
set -u
. "$top_srcdir/tests/tap.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
mkdir bench
# the goal format of bench/bench_goal.h
cat >bench/a_missed.sh <<'B'
echo "goal: a.slow          12 ms  goal <  5 ms  ratio  2.400  MISSED"
echo "goal: a.fine           1 ms  goal <  5 ms  ratio  0.200  met"
exit 1
B
cat >bench/b_met.sh <<'B'
echo "b ran"
echo "goal: b.fast           2 ms  goal <  5 ms  ratio  0.400  met"
B
printf 'echo cannot measure >&2\nexit 3\n' >bench/c_broken.sh
printf 'echo "skip: c: no tool here"\n' >bench/d_skip.sh
run=$top_srcdir/bench/run-benches.sh
sh "$run" --log all.log bench/a_missed.sh bench/b_met.sh bench/c_broken.sh bench/d_skip.sh >out 2>&1
rc=$?
if [ $rc -ne 0 ]; then t_ok "a missed goal makes the exit status non-zero"
else t_not_ok "a missed goal makes the exit status non-zero" "exit $rc"; fi
if grep -q "^b ran" out && grep -q "^  b.fast .* met$" out; then t_ok "the benches after a missed goal still run"
else t_not_ok "the benches after a missed goal still run" "$(cat out)"; fi
if grep -q "^  a.slow .*MISSED$" out && grep -q "^  a.fine .*met$" out; then
    t_ok "every goal of a bench gets its line in the summary"
else t_not_ok "every goal of a bench gets its line in the summary" "$(cat out)"; fi
if grep -q "^  c_broken.sh  *exit 3 .*MISSED$" out; then t_ok "a bench that fails without a goal line is a missed goal"
else t_not_ok "a bench that fails without a goal line is a missed goal" "$(cat out)"; fi
if grep -q "^  d_skip.sh SKIPPED: c: no tool here" out; then t_ok "a skipped bench says why"
else t_not_ok "a skipped bench says why" "$(cat out)"; fi
if grep -q "^== summary: 5 goals, 2 met, 2 missed, 1 skipped" out; then t_ok "the summary counts the goals"
else t_not_ok "the summary counts the goals" "$(grep summary out)"; fi
if cmp -s out all.log; then t_ok "the log has the whole output"; else t_not_ok "the log has the whole output"; fi
sh "$run" bench/b_met.sh >out2 2>&1
rc=$?
if [ $rc -eq 0 ]; then t_ok "all goals met: exit status 0"; else t_not_ok "all goals met: exit status 0" "exit $rc"; fi

rec=$top_srcdir/bench/record-results.sh
sh "$rec" R.md bench "make bench" all.log
printf '== summary: 1 goals\n  l.x  1 s goal < 2 s ratio 0.5 met\n' >lt.log
sh "$rec" R.md loadtest "make loadtest" lt.log
sh "$rec" R.md bench "make bench" all.log
if [ "$(grep -c '^<!-- begin bench -->' R.md)" = 1 ] && grep -q "^  l.x  1 s" R.md &&
    grep -q '^## `make bench`' R.md && grep -q "^  a.slow .*MISSED$" R.md; then
    t_ok "RESULTS.md: a section replaced, the other kept, the command named"
else t_not_ok "RESULTS.md: a section replaced, the other kept, the command named" "$(cat R.md)"; fi
printf '# r\n\n<!-- notes -->\n## notes by hand\n' >N.md
sh "$rec" N.md loadtest "make loadtest" lt.log
if [ "$(sed -n '$p' N.md)" = "## notes by hand" ] && grep -q "^  l.x  1 s" N.md; then
    t_ok "RESULTS.md: a new section goes before the notes written by hand"
else t_not_ok "RESULTS.md: a new section goes before the notes written by hand" "$(cat N.md)"; fi
if sh "$rec" R.md bench "make bench" missing.log 2>/dev/null; then t_not_ok "no log: refused"
else t_ok "no log: refused"; fi
t_done
