#!/bin/sh
# The iterations of chapter 5 are shown live and Esc keeps the best
# iterate (issue 12): minheat's gradient method with the stopping rule
# (5.56) switched off (eps_J = delta_u = 0) and its largest iteration
# limit, 5000, which runs to the method's work budget: a few seconds.
# While it runs the screen shows the iteration number, the functional, the violation and the step, and the functional's curve
# grows (braille dots); the iteration number rises between two looks. Esc
# then stops it: the time from the key to the results screen saying the
# best iterate is kept is measured as in test_ui_cancel.sh (best of three
# tries, under 0.2 s), and the results are those of a finished run (the
# summary with Q, the figures).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

limit_ms=${TRAJLAB_CANCEL_MS:-200}

# minheat's row in chapter 5 (its id is cut off by the title at 80 columns)
open_minheat() {
    ui_wait "Chapter 1" 10 >/dev/null || return 1
    ui_keys 5
    ui_wait "Chapter 5" 5 >/dev/null || return 1
    ui_select "Minimum-heat roll program" || return 1
    ui_keys Enter
    ui_wait "Sym  *Parameter\|default values (the book" >/dev/null || return 1
    ui_grab
    grep -q "Sym  *Parameter" "$ui_tmp/screen" || ui_keys Enter
    ui_wait "Sym  *Parameter" >/dev/null
}
ui_start
if open_minheat; then t_ok "minheat's form opens"
else t_not_ok "minheat's form opens" "$(ui_dump)"; fi
set_field() {
    ui_field "$1" >/dev/null
    ui_type "$2"
    ui_keys Tab
}
set_field max_iter 5000
set_field eps_J 0
set_field delta_u 0
ui_expect "the stopping rule is off and the limit is 5000" "^\* .*5000 "

iteration_now() { grep -o "^ *iteration [0-9]*" "$ui_tmp/screen" | grep -o "[0-9]*$"; }

stop_once() {
    ui_keys F5
    if ! ui_wait "Computing: " 10 >/dev/null; then seen=0; dt_ms=-1; return; fi
    sleep 1
    ui_grab
    it1=$(iteration_now)
    cp "$ui_tmp/screen" "$ui_tmp/live1"
    sleep 0.5
    ui_grab
    it2=$(iteration_now)
    cp "$ui_tmp/screen" "$ui_tmp/live"
    t0=$(ui_ms)
    ui_keys Escape
    seen=0
    while [ $(( $(ui_ms) - t0 )) -lt 5000 ]; do
        tm capture-pane -p -t ui >"$ui_tmp/screen" 2>/dev/null
        if grep -q "Stopped at your request" "$ui_tmp/screen"; then seen=1; break; fi
        sleep 0.01
    done
    dt_ms=$(( $(ui_ms) - t0 ))
}

times=""
for try in 1 2 3; do
    stop_once
    times="$times ${dt_ms}ms"
    [ "$seen" = 1 ] || break
    [ "$dt_ms" -lt "$limit_ms" ] && break
    # back to the form for the next try
    ui_keys Escape
    ui_wait "Sym  *Parameter" 5 >/dev/null
done
cp "$ui_tmp/screen" "$ui_tmp/after"
cp "$ui_tmp/live" "$ui_tmp/screen"
# on_screen DESCRIPTION PATTERN: the saved screen has the pattern
on_screen() {
    if grep -q "$2" "$ui_tmp/screen"; then t_ok "$1"
    else t_not_ok "$1" "wanted /$2/ on the screen:" "$(ui_dump)"; fi
}
on_screen "the run screen shows the iteration and the functional" "^ *functional [0-9.e+-]*$"
on_screen "the run screen shows the violation and the step" "^ *violation [0-9.e+-]* *step [0-9.e+-]*"
if grep -q "$(printf '\342\240')" "$ui_tmp/live"; then t_ok "the functional's curve is drawn (braille)"
else t_not_ok "the functional's curve is drawn (braille)" "$(ui_dump)"; fi
on_screen "Esc is said to keep the best iterate" "Esc stops the iterations and keeps the best iterate"
if [ -n "$it1" ] && [ -n "$it2" ] && [ "$it2" -gt "$it1" ]; then
    t_ok "the iterations come in live ($it1, then $it2 half a second later)"
else
    t_not_ok "the iterations come in live" "iteration '$it1' then '$it2'"
fi
cp "$ui_tmp/after" "$ui_tmp/screen"
if [ "$seen" = 1 ] && [ "$dt_ms" -lt "$limit_ms" ]; then
    t_ok "Esc stops the iterations in $dt_ms ms (under $limit_ms ms; tries:$times)"
elif [ "$seen" = 1 ]; then
    t_not_ok "Esc stops the iterations within $limit_ms ms" "tries:$times"
else
    t_not_ok "Esc stops the iterations within $limit_ms ms" "no stop (tries:$times):" "$(ui_dump)"
fi
on_screen "the results of the best iterate are shown" "Q of the final program"
on_screen "the status line says the iterations were stopped" "Stopped at your request after [0-9]* iterations"
pid=$(ui_pid)
ui_keys F10
ui_wait "Quit trajlab?" 2 >/dev/null && ui_keys y
ui_wait_exit 5 >/dev/null || kill -KILL "$pid" 2>/dev/null
t_done
