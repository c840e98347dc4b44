#!/bin/sh
# The issue's walk under valgrind (memcheck): no invalid reads or writes,
# no definite leaks ("still reachable" memory of ncurses is fine); then a
# session ended by SIGHUP after an edit, under valgrind too.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"
command -v valgrind >/dev/null 2>&1 || ui_skip_all "valgrind is not installed"
if ldd "$tl" 2>/dev/null | grep -q 'libasan\|libubsan'; then ui_skip_all "a sanitizer build"; fi

vg_log="$ui_tmp/vg.%p.log"
ui_wrap="valgrind --log-file=$vg_log --leak-check=full --show-leak-kinds=definite,indirect \
--errors-for-leak-kinds=definite --error-exitcode=99 --track-origins=yes"
ui_scale=20

# vg_check TAG: every log of this tag is clean.
vg_check() {
    bad=0
    for f in "$ui_tmp"/vg.*.log; do
        [ -f "$f" ] || continue
        grep "ERROR SUMMARY\|definitely lost\|still reachable\|total heap usage" "$f" | sed "s/^==[0-9]*== */# $1: /"
        grep -q "ERROR SUMMARY: 0 errors" "$f" || bad=1
        grep -q "definitely lost: [1-9]" "$f" && bad=1
        grep -q "Invalid \(read\|write\)" "$f" && bad=1
        [ "$bad" -eq 0 ] || { t_not_ok "$1: valgrind finds no errors and no definite leaks" "$(head -60 "$f")"; rm -f "$ui_tmp"/vg.*.log; return; }
    done
    ls "$ui_tmp"/vg.*.log >/dev/null 2>&1 && t_ok "$1: valgrind finds no errors and no definite leaks" ||
        t_not_ok "$1: valgrind finds no errors and no definite leaks" "no valgrind log"
    rm -f "$ui_tmp"/vg.*.log
}

# The batch run of the same lab first: it has no timing in it, so its
# memcheck verdict holds on any machine. Its duration also tells whether
# this machine runs valgrind fast enough for the interactive walk, whose
# steps wait a bounded time for the screen: where valgrind is much slower
# than usual (a loaded CI runner, a sandboxed kernel), the walk would fail
# on time, not on memory, so it is skipped and says why.
vg_t0=$(date +%s)
if (cd "$ui_tmp/work" && TRAJLAB_DATA="$TRAJLAB_DATA" HOME="$ui_tmp/home" \
        timeout 900 $ui_wrap "$tl" run groundtrack --variant 7 --out cli-out >/dev/null 2>&1) &&
    ui_png "$ui_tmp/work/cli-out/groundtrack-v7-map.png"; then
    t_ok "valgrind: the batch run writes the map"
else
    t_not_ok "valgrind: the batch run writes the map" "$(ls -la "$ui_tmp/work/cli-out" 2>&1)"
fi
vg_secs=$(( $(date +%s) - vg_t0 ))
vg_check "the batch run"
vg_budget=${TRAJLAB_VALGRIND_BUDGET:-20}
if [ "$vg_secs" -gt "$vg_budget" ]; then
    echo "ok $((t_n + 1)) # SKIP the interactive walk: valgrind took $vg_secs s for one batch run here (budget $vg_budget s)"
    t_n=$((t_n + 1))
    t_done
    exit
fi

ui_walk "valgrind"
vg_check "the walk"

ui_start
ui_expect "valgrind: the restart offers to continue" "^> Continue: Ground track" 10
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
ui_field p >/dev/null
ui_type 26500
ui_keys Tab
ui_expect "valgrind: the edit is marked" "^\* p .*26500 "
tm resize-window -t ui -x 100 -y 30
ui_wait "variant 7 of 20" >/dev/null
kill -HUP "$(ui_pid)"
if ui_wait_exit 10 && [ "$ui_status" = 129 ]; then t_ok "valgrind: SIGHUP ends the session cleanly"
else t_not_ok "valgrind: SIGHUP ends the session cleanly" "status '$ui_status'"; fi
grep -q "^set p 26500$" "$ui_state/trajlab/session" && t_ok "valgrind: the edit was saved" ||
    t_not_ok "valgrind: the edit was saved" "$(cat "$ui_state/trajlab/session")"
vg_check "SIGHUP"
t_done
