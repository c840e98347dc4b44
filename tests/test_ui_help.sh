#!/bin/sh
# F1 on the problem screen shows the problem's theory page (the page
# file, line by line), scrolls it, and Esc goes back to the problem; the
# same in Russian (LANGUAGE=ru): the Russian page.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"
page="$top_srcdir/share/help/entry.en.txt"

ui_start
ui_expect "the main menu is up" "Chapter 1\. Launch vehicle" 10
if ui_select "Lab  *Gliding entry trajectory"; then t_ok "the cursor reaches the entry lab"
else t_not_ok "the cursor reaches the entry lab" "$(ui_dump)"; fi
ui_keys Enter
ui_expect "Enter opens the entry lab's problem screen" "Lab, section 4\.3: Gliding entry"
ui_keys F1
ui_expect "F1 shows the theory page" "theory  >  entry"
ui_expect "the page's first line is there" "^ entry: gliding entry with heating and ablation"
ui_expect "the page's first heading is there" "^ What is computed$"
ui_grab
if grep -q "^ Symbols$" "$ui_tmp/screen"; then t_not_ok "the page is longer than a screen" "$(ui_dump)"
else t_ok "the page is longer than a screen"; fi
ui_keys PgDn
ui_expect "PgDn scrolls to the symbols" "^ Symbols$"
ui_gone "^ What is computed$" 5 && t_ok "PgDn scrolled the first heading away" \
    || t_not_ok "PgDn scrolled the first heading away" "$(ui_dump)"
ui_keys End
ui_expect "End shows the screen's keys after the page" "^ Keys:$"
ui_keys PgUp
ui_expect "PgUp from the end: the page's last part, then the screen's help" "^ This screen:$"
ui_expect "the last part of the page is there" "^ What to look at$"
last=$(tail -n 1 "$page")
ui_expect "the page's last line is there" "^ $last\$"
ui_keys Home
ui_expect "Home goes back to the top" "^ What is computed$"
ui_keys Escape
ui_expect "Esc goes back to the problem screen" "Lab, section 4\.3: Gliding entry"
ui_gone "theory  >  entry" 5 && t_ok "the theory page is closed" || t_not_ok "the theory page is closed" "$(ui_dump)"
ui_keys F10
ui_wait_exit 10 >/dev/null

# in Russian: the Russian page (a fresh session, not the one just saved)
ui_state="$ui_tmp/state-ru"
ui_start LANGUAGE=ru
ui_expect "the Russian main menu is up" "Глава 1" 10
if ui_select "Расчет траектории движения КА скользящего типа"; then t_ok "the cursor reaches the entry lab (ru)"
else t_not_ok "the cursor reaches the entry lab (ru)" "$(ui_dump)"; fi
ui_keys Enter
ui_wait "скользящего типа" 5 >/dev/null
ui_keys F1
ui_expect "F1 shows the Russian theory page" "^ Что рассчитывается$"
ui_keys Escape
ui_gone "^ Что рассчитывается$" 5 && t_ok "Esc closes the Russian page" || t_not_ok "Esc closes the Russian page" "$(ui_dump)"
ui_keys F10
ui_wait_exit 10 >/dev/null
t_done
