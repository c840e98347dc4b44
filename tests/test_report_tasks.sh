#!/bin/sh
# Every computer task's report lists, in its Results section, the results
# the task asks for: the quantities its statement (the book's task, our
# reading of it) names, one line per task below. The tasks' descriptors
# declare no report items of their own (tl_preset has none), so a task's
# report has every output its run sets; this checks that the asked ones
# are among them, and keeps them there if report items are declared later.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/cli_lib.sh"

while read -r prob task names; do
    [ -n "$prob" ] || continue
    "$tl" report "$prob" --task "$task" --out "$tmp/$prob-$task" >/dev/null 2>"$tmp/err"
    md=$(ls "$tmp/$prob-$task"/*-report.md 2>/dev/null | head -n 1)  # -METHOD when the task asks for one
    # the Results section: from its heading to the next one
    sed -n '/^## Results$/,/^## Table of results$/p' "$md" 2>/dev/null >"$tmp/results"
    missing=""
    for n in $names; do
        grep -q "| $n |" "$tmp/results" || missing="$missing $n"
    done
    [ -s "$tmp/results" ] && [ -z "$missing" ] && t_ok "task $task ($prob): the report lists $names" ||
        t_not_ok "task $task ($prob): the report lists $names" "missing:$missing" "$(cat "$tmp/err")"
done <<'TASKS'
frames 1.1 c1_a13 c1_a33 c2_a33 c11_count
frames 1.2 alpha beta t12_a11 t12_a33
frames 1.3 alpha_n gamma_a t13_a11
sidereal 1.4 JD T S0_s S_s
tsiolkovsky 1.5 dv dv_grav
tsiolkovsky 1.6 dv_vertical d_dv_d_muk
orbit 2.1 V_query theta_query
orbit 2.2 V_pi V_a
orbit 2.3 satellite r_pi
orbit 2.4 r_a r_pi
orbit 2.5 range
orbit 2.8 raan i argp p e
orbit 2.12 T_syn
orbit 2.13 x y z vx vy vz
orbit 2.16 dp de
phasing 2.18 best_k best_dv
hohmann 2.19 h_capture dv_capture
planechange 2.21 dv1 dv2 dv
planechange 2.22 dv3_1 dv3_2 dv3_3 dv3
planechange 2.23 plane_angle
planechange 2.24 dv1 dv2 dv
planechange 2.25 di1_opt dv_opt
libration 2.26 l1_x l2_x l3_x l4_x l4_y l5_x l5_y
lsqpoly 3.1 m sigma
trilateration 3.2 X Y Z
angles 3.7 l1 m1 n1 azimuth elevation
numdiff 3.9 d_right
trilateration 3.10 X Y Z Vx Vy Vz
glonass 3.11 P n_min n_mean
coverage 3.11 E_now E_mean
deorbit 4.1 chi_opt theta_in_opt
deorbit 4.2 dv_retro V_in_retro
entryranges 4.3 L Lc
entry2d 4.4 n_max t_f
pontryagin 5.2 tk ts
pontryagin 5.3 a b J
pontryagin 5.4 tk t1 t2 J
crossrange 5.8 Lc gain
TASKS
t_done
