"""SciPy peer of trajlab's entry lab (LAB 5) and ground track (LAB 2).

Reads the output of bench/bench_peer (trajlab's inputs in SI, its
reported quantities and its in-process CPU time per variant), computes the
same quantities independently with SciPy, and prints the goal lines of
`make bench` (the format of bench/bench_goal.h):
  - speed: SciPy's CPU time / trajlab's, summed over the 20 variants
    (time.process_time inside Python; CLOCK_PROCESS_CPUTIME_ID in C);
  - digits: the largest relative difference of the reported quantities.

The entry model, written again from the book (Savinov 2007) rather than
from trajlab's code: the 3-D equations of motion (4.24)-(4.25) over a
spherical non-rotating Earth with a constant roll, gravity (1.54)
g = g0 (R/r)^2, the exponential atmosphere (1.64) rho = rho0 exp(-h/h_n),
the load factor (4.2) n = sqrt(1 + K^2) sigma_x q, the heat flux (4.28)
f_k = 2.6e-5 sqrt(rho/r_n) V^3.25, the heat (4.29) Q' = f_k and the ablation
(4.33)-(4.35) delta' = max(0, f_k - eps sigma T_p^4)/(rho_m H_m).
Integrated by solve_ivp DOP853 at rtol 1e-10 (the absolute tolerances of
bench_peer.c), events: h = h_k (the end), h = h0 + 1 m (a skip-out), and
d ln q/dt = 0 (the maxima of n).

The ground track: Kepler's equation (2.45) by Newton (scipy.optimize.newton,
vectorised over the whole track, tolerance 1e-12 as trajlab's), the true
anomaly (2.42), the radius (2.16), Earth-fixed coordinates (2.52) and
latitude and longitude (2.54).

Usage: python3 scipy_peer.py PEER_OUTPUT
"""
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import newton

# the book's constants (Savinov 2007: L851, (1.54), (4.28), (4.30), L1412)
R = 6371.0e3
RHO0, HN = 1.225, 7100.0
G0 = 9.81
FK_COEF, FK_EXP = 2.6e-5, 3.25
SIGMA_SB = 5.67e-8
MU = 3.986e14
OMEGA_E = 7.292115e-5

RTOL = 1e-10
ATOL = [1e-7, 1e-12, 1e-12, 1e-5, 1e-14, 1e-14, 1e-3, 1e-13]  # bench_peer.c
DIGITS = 1e-6   # "the same digits": about 6 significant digits
SPEEDUP = 20.0  # the goal: trajlab at least 20 times faster in-process
REPS = 3


def goal(name, measured, unit, rel, target):
    ratio = measured / target if target else float("nan")
    met = math.isfinite(ratio) and (ratio >= 1.0 if rel == ">=" else ratio < 1.0)
    print("goal: %-34s %10.4g %-3s goal %-2s %-8.4g %-3s ratio %6.3f  %s"
          % (name, measured, unit, rel, target, unit, ratio, "met" if met else "MISSED"))
    sys.stdout.flush()
    return not met


def entry_solve(p, count=None):
    sx, K, roll, V0, th0, T_abl, H_abl, eps, rho_m, h0, hk, rn, tmax = p
    cg, sg = math.cos(roll), math.sin(roll)
    kn = math.sqrt(1.0 + K * K)
    thr = eps * SIGMA_SB * T_abl ** 4
    exp, sqrt, cos, sin, tan = math.exp, math.sqrt, math.cos, math.sin, math.tan

    def rhs(t, y):
        if count is not None:
            count[0] += 1
        V, th, psi, h, lam, phi = y[0], y[1], y[2], y[3], y[4], y[5]
        r = R + h
        g = G0 * (R / r) ** 2                          # (1.54)
        rho = RHO0 * exp(-h / HN)                      # (1.64)
        q = 0.5 * rho * V * V
        drag = sx * G0 * q                             # (4.3) X/m
        lift = K * drag
        ct, st = cos(th), sin(th)
        fk = FK_COEF * sqrt(rho / rn) * V ** FK_EXP    # (4.28)
        dd = (fk - thr) / (rho_m * H_abl) if fk > thr else 0.0  # (4.33)-(4.34)
        return [-drag - g * st,                                       # (4.25)
                (lift * cg - g * ct) / V + V * ct / r,
                -lift * sg / (V * ct) - V * ct / r * cos(psi) * tan(phi),
                V * st,                                               # (4.24)
                V * ct * cos(psi) / (r * cos(phi)),
                V * ct * sin(psi) / r,
                fk,                                                   # (4.29)
                dd]                                                   # (4.35)

    def end(t, y):
        return y[3] - hk
    end.terminal, end.direction = True, -1

    def skip(t, y):
        return y[3] - (h0 + 1.0)
    skip.terminal, skip.direction = True, 1

    def qmax(t, y):  # d ln q/dt = -h'/h_n + 2 V'/V
        d = rhs(t, y)
        return -d[3] / HN + 2.0 * d[0] / y[0]
    qmax.direction = -1

    sol = solve_ivp(rhs, (0.0, tmax), [V0, th0, 0.0, h0, 0.0, 0.0, 0.0, 0.0],
                    method="DOP853", rtol=RTOL, atol=ATOL, events=[end, skip, qmax])
    if sol.status != 1 or len(sol.t_events[0]) != 1:
        raise RuntimeError("entry: h_k not reached: " + sol.message)
    n_max = 0.0
    for y in sol.y_events[2]:
        n_max = max(n_max, kn * sx * 0.5 * RHO0 * math.exp(-y[3] / HN) * y[0] ** 2)
    yk = sol.y_events[0][0]
    return [n_max, yk[6], sol.t_events[0][0], yk[4] * R]


def groundtrack(p):
    raan, incl, argp, pf, e, eta0, s0, periods, step = p
    s0_angle = s0 / 3600.0 * 15.0 * math.pi / 180.0   # 15 deg per sidereal hour
    rp, ra = pf / (1.0 + e), pf / (1.0 - e)            # (2.20)-(2.21)
    a = 0.5 * (ra + rp)                                # (2.24)
    T = 2.0 * math.pi * a ** 1.5 / math.sqrt(MU)       # (2.47)
    nm = 2.0 * math.pi / T
    E0 = 2.0 * math.atan2(math.sqrt(1.0 - e) * math.sin(eta0 / 2),
                          math.sqrt(1.0 + e) * math.cos(eta0 / 2))  # (2.42)
    E0 += 2.0 * math.pi * round((eta0 - E0) / (2.0 * math.pi))
    npts = int(math.floor(periods / step + 1e-9)) + 1
    t = np.arange(npts) * (step * T)
    M = E0 - e * math.sin(E0) + nm * t
    E = newton(lambda E: E - e * np.sin(E) - M, M, fprime=lambda E: 1.0 - e * np.cos(E),
               tol=1e-12, maxiter=100)                 # (2.45)
    eta = 2.0 * np.arctan2(math.sqrt(1.0 + e) * np.sin(E / 2),
                           math.sqrt(1.0 - e) * np.cos(E / 2))  # (2.42)
    r = pf / (1.0 + e * np.cos(eta))                   # (2.16)
    u = argp + eta
    d = s0_angle + OMEGA_E * t - raan
    cu, su, cd, sd = np.cos(u), np.sin(u), np.cos(d), np.sin(d)
    ci, si = math.cos(incl), math.sin(incl)
    x = r * (cu * cd + su * ci * sd)                   # (2.52)
    y = r * (-cu * sd + su * ci * cd)
    z = r * su * si
    lat = np.arctan2(z, np.hypot(x, y))                # (2.54)
    lon = np.arctan2(y, x)
    return [T, lat.min(), lat.max(), lat[-1], lon[-1]]


def timed(f, p):
    best = []
    for _ in range(REPS):
        t0 = time.process_time()
        q = f(p)
        best.append(time.process_time() - t0)
    best.sort()
    return best[len(best) // 2], q


def rel(a, b, scale):
    return abs(a - b) / max(abs(b), scale)


def main(path):
    rows = {"entry-lab": [], "entry-tol": [], "groundtrack": []}
    with open(path) as f:
        for line in f:
            head, _, tail = line.partition("|")
            w = head.split()
            if w and w[0] in rows:
                rows[w[0]].append((int(w[1]), float(w[2]), [float(x) for x in w[3:]],
                                   [float(x) for x in tail.split()]))
    params = {n: p for n, _, _, p in rows["entry-lab"]}
    missed = 0
    names = ["n_max", "Q", "t_f", "L"]
    py_entry, py_time = {}, {}
    for n, p in params.items():
        py_time[n], py_entry[n] = timed(entry_solve, p)
    # where the time goes: the model evaluations per variant (rhs and the
    # maximum event), counted in one more run, untimed
    nev_py = nev_c = 0
    for n, _, q, _ in rows["entry-tol"]:
        cnt = [0]
        entry_solve(params[n], cnt)
        nev_py += cnt[0]
        nev_c += q[4] if len(q) > 4 else 0
    k = max(1, len(rows["entry-tol"]))
    print("note: entry model evaluations per variant at rtol 1e-10: trajlab %.0f (%.2f us each), "
          "SciPy %.0f (%.1f us each)"
          % (nev_c / k, 1e6 * sum(c for _, c, _, _ in rows["entry-tol"]) / max(1, nev_c),
             nev_py / k, 1e6 * sum(py_time.values()) / max(1, nev_py)))
    for kind, label in (("entry-tol", "equal tolerance rtol 1e-10"),
                        ("entry-lab", "the lab's run, its own tolerance")):
        tc = sum(c for _, c, _, _ in rows[kind])
        tp = sum(py_time[n] for n, _, _, _ in rows[kind])
        worst, where = 0.0, ""
        for n, _, q, _ in rows[kind]:
            for i, name in enumerate(names):
                d = rel(q[i], py_entry[n][i], 0.0)
                if d >= worst:
                    worst, where = d, "%s of variant %d" % (name, n)
        print("note: entry (%s): %d variants, trajlab %.3f ms, SciPy DOP853 %.3f ms per variant; "
              "largest difference %.2g (%s)" % (label, len(rows[kind]), 1e3 * tc / len(rows[kind]),
                                                1e3 * tp / len(rows[kind]), worst, where))
        tag = "tol" if kind == "entry-tol" else "lab"
        missed |= goal("scipy.entry_%s_speedup" % tag, tp / tc, "x", ">=", SPEEDUP)
        missed |= goal("scipy.entry_%s_digits" % tag, worst, "", "<", DIGITS)
    tc = tp = worst = 0.0
    where = ""
    for n, c, q, p in rows["groundtrack"]:
        tpn, qp = timed(groundtrack, p)
        tc, tp = tc + c, tp + tpn
        for i, name in enumerate(["T", "lat_min", "lat_max", "lat_end", "lon_end"]):
            d = rel(q[i], qp[i], 1.0 if i > 0 else 0.0)  # angles: absolute, rad
            if d >= worst:
                worst, where = d, "%s of variant %d" % (name, n)
    k = max(1, len(rows["groundtrack"]))
    print("note: groundtrack: %d variants, trajlab %.3f ms, SciPy (newton, numpy) %.3f ms per variant; "
          "largest difference %.2g (%s)" % (k, 1e3 * tc / k, 1e3 * tp / k, worst, where))
    missed |= goal("scipy.groundtrack_speedup", tp / tc if tc else float("nan"), "x", ">=", SPEEDUP)
    missed |= goal("scipy.groundtrack_digits", worst, "", "<", DIGITS)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
