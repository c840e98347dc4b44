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
# the equations lie below the first screen: scroll to them
line=$(grep -n "^Equations$" "$page" | cut -d: -f1)
ui_grab
if grep -q "^ Symbols$" "$ui_tmp/screen"; then t_not_ok "the page is longer than a screen" "$(ui_dump)"
else t_ok "the page is longer than a screen"; fi
ui_keys PgDn
ui_expect "PgDn scrolls to the symbols" "^ Symbols$"
ui_gone "^ What is computed$" 5 && t_ok "PgDn scrolled the first heading away" \
    || t_not_ok "PgDn scrolled the first heading away" "$(ui_dump)"
ui_keys End
ui_expect "End shows the screen's keys after the page" "This screen:"
ui_expect "the last part of the page is there" "^ What to look at$"
ui_keys Home
ui_expect "Home goes back to the top" "^ What is computed$"
[ "$line" -gt 0 ] 2>/dev/null && t_ok "the page has its Equations heading at line $line" \
    || t_not_ok "the page has its Equations heading"
ui_keys Escape
ui_expect "Esc goes back to the problem screen" "Lab, section 4\.3: Gliding entry"
ui_gone "theory  >  entry" 5 && t_ok "the theory page is closed" || t_not_ok "the theory page is closed" "$(ui_dump)"
ui_keys F10
ui_wait_exit 10 >/dev/null

# in Russian: the Russian page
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
