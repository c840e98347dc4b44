#!/bin/sh
# "Check my answers" in the terminal interface, driven through tmux (80 x 24):
# lab 5 (entry), variant 5, run; c on the results opens the form; the
# student's values are judged against the batch command's result
# (trajlab run entry --variant 5 --json), at the tolerance of n_max (1 %)
# and of Q (1 %):
#   - n_max typed 0.5 % off (with a decimal comma) is right,
#   - Q typed 5 % off is wrong,
#   - the count says 1 of 2, each row says right or wrong with its
#     tolerance, and trajlab's own values are not shown;
#   - a text that is not a number is refused with the quantity's name;
#   - Esc goes back to the results.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

json=$("$tl" run entry --variant 5 --json)
val() { printf '%s\n' "$json" | sed -n "s/.*\"$1\": {\"value\": \([-0-9.e+]*\).*/\1/p"; }
nmax=$(val n_max)
q=$(val Q)
# the order of the form's rows: the names of the known quantities, as check lists them
names=$("$tl" check entry --variant 5 --answer no_such=1 2>&1 | sed -n 's/.*known: //p' | tr -d ' ' | tr ',' '\n')
row() { printf '%s\n' "$names" | grep -n -x "$1" | cut -d: -f1; }
rn=$(row n_max) rq=$(row Q)
if [ -n "$nmax" ] && [ -n "$q" ] && [ -n "$rn" ] && [ -n "$rq" ]; then
    t_ok "the batch command gives n_max = $nmax, Q = $q (rows $rn, $rq)"
else
    t_not_ok "the batch command gives n_max and Q and their rows" "n_max '$nmax' Q '$q' rows '$rn' '$rq'"
fi
# the answers: n_max 0.5 % high with a decimal comma; Q 5 % high
a_n=$(awk -v v="$nmax" 'BEGIN { printf "%.4f", v * 1.005 }' | tr . ,)
a_q=$(awk -v v="$q" 'BEGIN { printf "%.3f", v * 1.05 }')
shown_q=$(awk -v v="$q" 'BEGIN { printf "%.6g", v }')

# down N: N times Down
down() { i=0; while [ $i -lt "$1" ]; do ui_keys Down; i=$((i + 1)); done; }

ui_start
if ui_open_lab entry 5; then t_ok "the entry lab's form opens at variant 5"
else t_not_ok "the entry lab's form opens at variant 5" "$(ui_dump)"; fi
ui_keys F5
ui_expect "the run shows the results" "maximum load factor n_max (4\.2)  *[0-9]" 20
ui_keys c
ui_expect "c opens the check form" "Variant 5: type your values, Enter checks them\."
ui_expect "the form has a row for n_max" "maximum load factor n_max"
ui_grab
if grep -q -- "$shown_q" "$ui_tmp/screen"; then t_not_ok "the form does not show trajlab's Q" "$(ui_dump)"
else t_ok "the form does not show trajlab's Q"; fi

down $((rn - 1))
ui_type "$a_n"
ui_keys Up
down $((rq - 1))
ui_type "$a_q"
ui_keys Enter
ui_expect "Enter checks: 1 of 2 right" "1 of 2 right\."
ui_expect "n_max within 1 % is right" "maximum load factor.*$a_n.*right  *±1 %"
ui_expect "Q 5 % off is wrong" "total heat Q.*$a_q.*wrong  *±1 %"

ui_type "x"
ui_keys Enter
ui_expect "a text that is not a number is refused, naming the quantity" "Q = \"${a_q}x\": expected a number"

ui_keys F1
ui_expect "the help names the form" "Check my answers"
ui_keys Escape
ui_wait "Variant 5: type your values" >/dev/null
ui_keys Escape
if ui_gone "type your values"; then t_ok "Esc goes back to the results"
else t_not_ok "Esc goes back to the results" "$(ui_dump)"; fi
ui_grab
keyline=$(tail -n 1 "$ui_tmp/screen")
case "$keyline" in
*"c Check"*) t_ok "the results' key line offers c Check" ;;
*) t_not_ok "the results' key line offers c Check" "key line: '$keyline'" ;;
esac
ui_keys F10
t_done
