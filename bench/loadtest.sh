#!/bin/sh
# `make loadtest` (not part of make check): a class on one server. SESSIONS
# (30) interface sessions in tmux walk through the ground-track lab and
# export its figures, while SESSIONS answer keys run on the command line;
# bench/loadtest.py measures and prints the goal lines.
#   bench/loadtest.sh [--log FILE] [BUILD_DIR [SESSIONS [KEYS]]]
# Bounded: a hard timeout of LOADTEST_TIMEOUT seconds (300) for the whole
# test. It cleans up after itself whatever happens: its private tmux
# server (tmux -L, its own socket) is killed and its temporary directory
# removed. Needs tmux and python3 (any: no SciPy). LOADTEST_KEY_NICE=N
# runs the answer keys under nice -n N (an experiment: what a lower
# priority of the batch runs gives the sessions).
set -u
log=/dev/null
if [ "${1:-}" = --log ]; then
    log=$2
    shift 2
fi
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
n=${2:-30}
keys=${3:-$n}
limit=${LOADTEST_TIMEOUT:-300}
TRAJLAB_DATA=${TRAJLAB_DATA:-$here/../share}
export TRAJLAB_DATA
unset TMUX
for c in tmux python3 timeout; do
    command -v $c >/dev/null 2>&1 || { echo "skip: loadtest: $c is not installed" | tee "$log"; exit 0; }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trajlab-loadtest-XXXXXX") || exit 1
sock="trajlab-loadtest-$$"
cleanup() {
    # the panes' processes (trajlab) go with the server: wait for them
    # before removing the directories they may still write to
    pids=$(tmux -L "$sock" list-panes -a -F '#{pane_pid}' 2>/dev/null)
    tmux -L "$sock" kill-server 2>/dev/null
    i=0
    for p in $pids; do
        while kill -0 "$p" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
        kill -KILL "$p" 2>/dev/null
    done
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$sock"
    rm -rf "$tmp" 2>/dev/null || { sleep 1; rm -rf "$tmp"; }
}
trap cleanup EXIT
trap 'exit 130' INT TERM
cat >"$tmp/tmux.conf" <<'CONF'
set -g status off
set -g remain-on-exit on
set -g default-terminal tmux-256color
set -g history-limit 100
CONF
# the server first, with a session that holds it up between the walks
tmux -L "$sock" -f "$tmp/tmux.conf" new-session -d -s hold "sleep $((limit + 60))"
timeout -k 10 "$limit" python3 "$here/loadtest.py" "$build/trajlab" "$tmp" "$sock" "$n" "$keys" \
    >"$tmp/out" 2>&1
rc=$?
[ $rc -eq 124 ] && echo "goal: loadtest.total_time  over the hard timeout of $limit s  MISSED" >>"$tmp/out"
cat "$tmp/out"
{
    cat "$tmp/out"
    echo
    echo "== summary: the goals of make loadtest ($n sessions, $keys answer keys)"
    grep '^goal: ' "$tmp/out" | sed 's/^goal: /  /'
    grep '^loadtest: ' "$tmp/out" | grep -v '^loadtest: session ' | sed 's/^loadtest: /  /'
} >"$log" 2>/dev/null
exit $rc
