#!/bin/sh
# The navigation lab's variant table is rebuilt from a damaged book table:
# in the interface every row with a provenance note is starred, and on such
# a row the status line says what was reconstructed (the file's note).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

ui_start
ui_expect "the main menu is up" "Chapter 1\. Launch vehicle" 10
if ui_select "Solving the navigation problem"; then t_ok "the cursor reaches the navigation lab"
else t_not_ok "the cursor reaches the navigation lab" "$(ui_dump)"; fi
ui_keys Enter
ui_expect "Enter opens the lab's variants" "Solving the navigation problem for a spacecraft"
ui_expect "variant 1 is starred" "^> *1\* "
ui_expect "the status line gives variant 1's note" "variant 1 is reconstructed: y4 reconstructed; d4 computed"
ui_type 18
ui_expect "typing 18 moves to variant 18, starred" "^> *18\* "
ui_keys Up
ui_expect "Up: variant 17, its note on the status line" "variant 17 is reconstructed: y4 reconstructed; d1 lost"
ui_keys Down
ui_expect "Down: variant 18, its note on the status line" "variant 18 is reconstructed: st.1-2 and d1 d2 from fragments"
ui_keys F10
ui_wait_exit >/dev/null
t_done
