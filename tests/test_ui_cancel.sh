#!/bin/sh
# Esc cancels the slowest run the form allows within 0.2 s (issue 9): the
# ascent lab with the book's method (RK4) and dt = 1e-3 s, the smallest
# step its work limit allows (issue 14), which takes seconds to its end. The run is let go for a second, then Esc is sent and
# the pane is captured every 10 ms until the form says the run was
# cancelled; the time from the key to that screen must be under 0.2 s.
# The progress callback polls the keyboard by the clock (every 20 ms at
# most), so this holds as long as the engine reports progress at least
# every few milliseconds.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

limit_ms=${TRAJLAB_CANCEL_MS:-200}

ui_start
if ui_open_lab ascent 1; then t_ok "the ascent lab's form opens"
else t_not_ok "the ascent lab's form opens" "$(ui_dump)"; fi
ui_field dt >/dev/null
ui_type 1e-3
ui_keys Tab
ui_expect "dt = 1e-3 is taken" "^\* .* 0\.001 *s "
ui_keys F7
ui_expect "the book's method is chosen" "|  the book's method ("
# One cancel: start the run, let it go, press Esc and time the screen's
# answer. The time includes tmux's own work (a process per key and per
# capture), which a loaded machine can slow: up to three tries are made,
# and the best counts; a program slower than the limit fails all three.
cancel_once() {
    ui_keys F5
    if ! ui_wait "Computing: " 10 >/dev/null; then seen=0; dt_ms=-1; return; fi
    sleep 1
    ui_grab
    grep -q "Computing: " "$ui_tmp/screen" || still=0
    t0=$(ui_ms)
    ui_keys Escape
    seen=0
    while [ $(( $(ui_ms) - t0 )) -lt 5000 ]; do
        tm capture-pane -p -t ui >"$ui_tmp/screen" 2>/dev/null
        if grep -q "The run was cancelled" "$ui_tmp/screen"; then seen=1; break; fi
        sleep 0.01
    done
    dt_ms=$(( $(ui_ms) - t0 ))
}
times="" still=1
for try in 1 2 3; do
    cancel_once
    times="$times ${dt_ms}ms"
    [ "$seen" = 1 ] || break
    [ "$dt_ms" -lt "$limit_ms" ] && break
    ui_wait "|  the book's method (" 2 >/dev/null
done
if [ "$dt_ms" -ge 0 ] && [ "$still" = 1 ]; then t_ok "the run shows its progress and is still going after 1 s"
else t_not_ok "the run shows its progress and is still going after 1 s" "$(ui_dump)"; fi
if [ "$seen" = 1 ] && [ "$dt_ms" -lt "$limit_ms" ]; then
    t_ok "Esc cancels the run in $dt_ms ms (under $limit_ms ms; tries:$times)"
elif [ "$seen" = 1 ]; then
    t_not_ok "Esc cancels the run within $limit_ms ms" "tries:$times"
else
    t_not_ok "Esc cancels the run within $limit_ms ms" "no cancel (tries:$times):" "$(ui_dump)"
fi
if [ "$seen" = 1 ] && ui_wait "|  the book's method (" 2; then t_ok "the form is back after the cancel"
else t_not_ok "the form is back after the cancel" "$(ui_dump)"; fi
pid=$(ui_pid)
ui_keys F10
ui_wait "Quit trajlab?" 2 >/dev/null && ui_keys y
ui_wait_exit 5 >/dev/null || kill -KILL "$pid" 2>/dev/null
t_done
