#!/bin/sh
# The export screen's list of figures (issue 13), driven through tmux: every
# figure of the lab is listed and checked; Tab goes to the list, Down and
# Space uncheck one; the export then writes the others and not that one
# (checked against the files on disk); the choice is kept with the session
# (the state file's export-skip line) and restored at the next start.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

out="$ui_tmp/work/trajlab-out"
sf="$ui_state/trajlab/session"

ui_start
if ui_open_lab entry 5; then t_ok "the entry lab's form opens with variant 5"
else t_not_ok "the entry lab's form opens with variant 5" "$(ui_dump)"; fi
ui_keys F5
ui_expect "the run shows its summary" "maximum load factor n_max" 30
ui_type e
ui_expect "e opens the export" "Directory  *\./trajlab-out/"
ui_expect "the export lists the figures, all checked" "Figures  *\[x\] load  *\[x\] heat  *\[x\] hv  *\[x\] ground"
ui_expect "the fifth figure on the next line, checked" "^  *\[x\] ablation"
ui_expect "the list says how to use it" "(Tab: to the list; Space: write it or not)"
ui_keys Tab
ui_keys Down
ui_expect "Tab and Down highlight the second figure, its title shown" "heat: Heat flux f_k(t)"
ui_keys Space
ui_expect "Space unchecks it" "\[ \] heat "
ui_keys Enter
ui_expect "Enter writes the files" "Written (" 30
pngs=$(cd "$out" 2>/dev/null && ls -- *.png | LC_ALL=C sort | tr '\n' ' ')
want="entry-v5-ablation.png entry-v5-ground.png entry-v5-hv.png entry-v5-load.png "
[ "$pngs" = "$want" ] && t_ok "only the checked figures are written (not heat)" \
    || t_not_ok "only the checked figures are written (not heat)" "got '$pngs'"
[ -s "$out/entry-v5.csv" ] && t_ok "the tables are written too" || t_not_ok "the tables are written too"
# back in the directory field a space is text, not a toggle
ui_keys Tab
ui_type "my out"
ui_expect "back in the directory, Space is a space in the path" "Directory  *my out"
ui_expect "and the list is unchanged" "\[ \] heat "
ui_keys F10
ui_wait "Quit trajlab?" 2 >/dev/null && ui_keys y
ui_wait_exit 10 >/dev/null
grep -q '^export-skip entry heat$' "$sf" 2>/dev/null && t_ok "the session keeps the unchecked figure" \
    || t_not_ok "the session keeps the unchecked figure" "$(cat "$sf" 2>&1)"
# the next start restores it: heat is still unchecked
rm -rf "$out"
ui_start
ui_wait "Continue: Gliding entry" 10 >/dev/null
ui_keys Enter
ui_wait "Sym  *Parameter" 10 >/dev/null
ui_keys F5
ui_wait "maximum load factor n_max" 30 >/dev/null
ui_type e
ui_expect "after a restart the export still leaves heat out" "\[ \] heat " 10
ui_expect "and keeps load checked" "\[x\] load "
ui_keys F10
ui_wait "Quit trajlab?" 2 >/dev/null && ui_keys y
ui_wait_exit 10 >/dev/null
t_done
