#!/bin/sh
# Issue 14, the engine's bounded work and honest results, from the batch
# CLI: every accepted input runs in bounded time (a refused one exits 2 at
# once, naming the parameters and the limit), a diverging integration
# fails (exit 1) instead of reporting nonsense, and messages name the
# user's parameters with numbers in %g style.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# run CMD...: at most 20 s (the bound: each of these took 5-270 s or
# tens of GB before), stdout in $tmp/out, stderr in $tmp/err, status $st
run() { timeout 20 "$@" >"$tmp/out" 2>"$tmp/err"; st=$?; }
# expect STATUS PATTERN DESCRIPTION CMD...: exit status and a stderr text
expect() {
    want=$1 pat=$2 d=$3; shift 3
    run "$@"
    if [ "$st" -eq "$want" ] && grep -q -- "$pat" "$tmp/err"; then t_ok "$d"
    else t_not_ok "$d" "status $st (wanted $want), stderr: $(cat "$tmp/err")"; fi
}

# ---- work bounded before the run, the parameters and the limit named ----
expect 2 "step = 1e-05 s.*rows.*more than 200000" \
    "ascent step=1e-5 is refused by its rows (it took 126 s and 8.4 GB)" \
    "$tl" run ascent --set step=1e-5
expect 2 "dt = 1e-05 s.*RK4 steps.*more than 500000" \
    "ascent --method book dt=1e-5 is refused by its RK4 steps (it took 270 s)" \
    "$tl" run ascent --method book --set dt=1e-5
expect 2 "periods = 99 with step = 0.0001 T.*more than 200000" \
    "groundtrack periods=99 step=0.0001 is refused by its points" \
    "$tl" run groundtrack --set periods=99 --set step=0.0001 --out "$tmp/gt"
[ ! -e "$tmp/gt" ] && t_ok "the refused groundtrack wrote nothing" ||
    t_not_ok "the refused groundtrack wrote nothing" "$(ls "$tmp/gt")"
expect 2 "tmax = 9999 s with dt = 0.01 s.*more than 200000" \
    "entry dt = print = 0.01 s over tmax 9999 s is refused (it wrote 103 MB)" \
    "$tl" run entry --set dt=0.01 --set print=0.01 --set tmax=9999 --out "$tmp/en"
expect 2 "maxiter = 10000 sweeps" \
    "rendezvous --method book maxiter=10000 is refused by its work" \
    "$tl" run rendezvous --method book --set maxiter=10000
expect 2 "sweeps = 2000 with n_direct = 16" \
    "minheat sweeps=2000 is refused by the direct method's work" \
    "$tl" run minheat --method direct --set sweeps=2000
expect 2 "step = 1e-06 s over a landing" \
    "lunar step=1e-6 is refused by its rows (it took 4.5 GB in 30 s)" \
    "$tl" run lunar --set step=1e-6
# what a student may want still runs
run "$tl" run ascent --method book --set dt=0.01
[ "$st" -eq 0 ] && t_ok "ascent --method book dt=0.01 still runs" ||
    t_not_ok "ascent --method book dt=0.01 still runs" "status $st: $(cat "$tmp/err")"
run "$tl" run groundtrack --set periods=100 --set step=0.001
[ "$st" -eq 0 ] && t_ok "groundtrack over 100 periods at step 0.001 still runs" ||
    t_not_ok "groundtrack over 100 periods at step 0.001 still runs" "status $st: $(cat "$tmp/err")"

# ---- a diverging integration fails, with the time and the reason ----
expect 1 "diverged at t = .* s: the speed V = .*take a shorter RK4 step dt" \
    "ascent --method book m01=0.001 fails (it said ok with V = -4.99e22 m/s)" \
    "$tl" run ascent --method book --set m01=0.001 --json
if grep -q '"status": *"ok"' "$tmp/out"; then
    t_not_ok "the diverged ascent's JSON does not say ok" "$(head -c 300 "$tmp/out")"
else t_ok "the diverged ascent's JSON does not say ok"; fi
expect 1 "diverged at t = " "ascent --method book m01=0.0001 fails too" \
    "$tl" run ascent --method book --set m01=0.0001 --json

# ---- messages name the user's parameters; 2 invalid input, 1 a failure ----
expect 2 "n02 = 1e-08" "ascent n02=1e-8 names n02 (it said out_step)" \
    "$tl" run ascent --set n02=1e-8
if grep -q "out_step\|rk4_step" "$tmp/err"; then
    t_not_ok "ascent n02=1e-8 does not name out_step" "$(cat "$tmp/err")"
else t_ok "ascent n02=1e-8 does not name out_step"; fi
expect 2 "n02 = 1e-08" "ascent --method book n02=1e-8 is refused (exit 2), naming n02 (it said rk4_step, exit 1)" \
    "$tl" run ascent --method book --set n02=1e-8
expect 2 "p = 1e-300 km" "groundtrack p=1e-300 is refused naming p (it said Kepler, exit 2)" \
    "$tl" run groundtrack --set p=1e-300
expect 1 "fixed-point iteration (2.46).*e = 0.999999999.*accurate method" \
    "groundtrack --method book e=0.999999999 fails naming e and the method (exit 1)" \
    "$tl" run groundtrack --set e=0.999999999 --method book
expect 2 "L4, L5" "libration with a frame too fast for d is refused (its L4 was NaN)" \
    "$tl" run libration --set d=3785622
expect 2 "pericentre r_π" "orbit with r = 3.9 km is refused (V_π was 4e7 m/s)" \
    "$tl" run orbit --set r=3.9
# found by the property test (seeds 358, 359): a velocity of 9e7 m/s from
# radar rates, and a rendezvous whose RK4 flight burned below zero mass
expect 2 "|V| = .* km/s, more than 1000 km/s" "angles refuses rates that give a speed beyond any spacecraft" \
    "$tl" run angles --set what=4 --set D=1000000 --set adot=-100 --set gdot=-84.75
run "$tl" run rendezvous --method book --set tguess=15146.138910879454 --json
mk=$(sed -n 's/.*"m_k": {"value": \([-0-9.e+]*\).*/\1/p' "$tmp/out")
awk -v m="$mk" 'BEGIN { exit !(m != "" && m > 0) }' && t_ok "rendezvous never reports a negative final mass (m_k = $mk kg)" ||
    t_not_ok "rendezvous never reports a negative final mass" "status $st, m_k '$mk'"

# ---- numbers in %g style: no 300-digit %f ----
run "$tl" run groundtrack --set p=1e-300
if grep -q '[0-9]\{40\}' "$tmp/err"; then t_not_ok "no 40-digit number in a message" "$(cat "$tmp/err")"
else t_ok "no 40-digit number in a message"; fi
t_done
