#!/bin/sh
# Writes the latest figures of a bench run into bench/RESULTS.md: the
# section NAME (between its begin/end markers) is replaced by the date,
# the machine, the command that produced the figures and the summary of
# the log (its "== summary" part: one line per goal); other sections stay.
#
#   bench/record-results.sh RESULTS.md NAME COMMAND LOG
set -eu
out=$1 name=$2 cmd=$3 log=$4
[ -s "$log" ] || { echo "record-results: no log $log: run $cmd first" >&2; exit 1; }
tmp=$(mktemp "${TMPDIR:-/tmp}/trajlab-results-XXXXXX")
trap 'rm -f "$tmp" "$tmp.sec"' EXIT
{
    echo "<!-- begin $name -->"
    echo "## \`$cmd\`"
    echo
    echo "$(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$(dirname "$out")" rev-parse --short HEAD 2>/dev/null || echo '?'), $(nproc) CPUs ($(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)), shared with other jobs (load average when recorded: $(cut -d' ' -f1-3 /proc/loadavg))."
    echo
    echo '```'
    sed -n '/^== summary/,$p' "$log"
    echo '```'
    echo "<!-- end $name -->"
} >"$tmp.sec"
if [ ! -f "$out" ]; then
    cat >"$out" <<'HEAD'
# trajlab benchmark results

The latest figures of `make bench` and `make loadtest` on the development
machine, written by `make bench-results` and `make loadtest-results`
(bench/record-results.sh; do not edit the sections by hand). Each line:
goal name, the measured value, the goal, their ratio (measured / goal) and
whether it is met. The benches run on a shared 2-core machine: the load
average says how busy it was.

HEAD
fi
if grep -q "^<!-- begin $name -->" "$out"; then
    awk -v name="$name" -v sec="$tmp.sec" '
        $0 == "<!-- begin " name " -->" { while ((getline l < sec) > 0) print l; skip = 1; next }
        $0 == "<!-- end " name " -->" { skip = 0; next }
        !skip' "$out" >"$tmp"
elif grep -q '^<!-- notes -->' "$out"; then
    # a new section goes before the notes written by hand
    awk -v sec="$tmp.sec" '$0 == "<!-- notes -->" { while ((getline l < sec) > 0) print l; print "" }
        { print }' "$out" >"$tmp"
else
    { cat "$out"; echo; cat "$tmp.sec"; } >"$tmp"
fi
cat "$tmp" >"$out"
