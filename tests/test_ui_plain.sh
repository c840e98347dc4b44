#!/bin/sh
# The issue's walk without colours (NO_COLOR=1, and a monochrome terminal)
# and under a non-UTF-8 locale (LANG=C): the same screens, attributes
# instead of colours, and plain ASCII on the screen (Greek symbols by name,
# an ASCII preview). Then the interface in Russian (LANGUAGE=ru).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

esc=$(printf '\033')
ui_walk_check() {
    case "$1:$2" in
    NO_COLOR=1:form|monochrome:form)
        ui_grab_e
        # 39 and 49 are the default colours (resets), not colours
        if grep -q "$esc\[\([0-9;]*;\)\{0,1\}[34][0-7]m\|$esc\[[0-9;]*[34]8;" "$ui_tmp/screen_e"; then
            t_not_ok "$1: no colour codes on the screen" "$(cat -v "$ui_tmp/screen_e" | head -3)"
        else t_ok "$1: no colour codes on the screen"; fi
        if grep -q "$esc\[[0-9;]*7m" "$ui_tmp/screen_e"; then t_ok "$1: reverse video marks the bars"
        else t_not_ok "$1: reverse video marks the bars" "$(cat -v "$ui_tmp/screen_e" | head -3)"; fi ;;
    LANG=C:form)
        if LC_ALL=C grep -q '[^ -~]' "$ui_tmp/screen"; then
            t_not_ok "$1: only ASCII on the screen" "$(LC_ALL=C grep -n '[^ -~]' "$ui_tmp/screen" | cat -v | head -3)"
        else t_ok "$1: only ASCII on the screen"; fi
        if grep -q "^  Omega  *longitude" "$ui_tmp/screen" && grep -q "^  eta0  *initial true" "$ui_tmp/screen"; then
            t_ok "$1: Greek symbols are spelled out"; else t_not_ok "$1: Greek symbols are spelled out" "$(ui_dump)"; fi ;;
    LANG=C:preview)
        if LC_ALL=C grep -q '[^ -~]' "$ui_tmp/screen"; then t_not_ok "$1: the preview is ASCII" "$(ui_dump)"
        elif grep -q "[.:']" "$ui_tmp/screen"; then t_ok "$1: the preview is ASCII"
        else t_not_ok "$1: the preview is ASCII" "$(ui_dump)"; fi ;;
    esac
}

ui_env="NO_COLOR=1"
ui_walk "NO_COLOR=1"

# a terminal without colours (its terminfo entry has none)
ui_env="TERM=xterm-mono"
ui_walk "monochrome"

ui_env=""
ui_lang=C
ui_walk "LANG=C"

# Russian (gettext, LANGUAGE=ru under C.UTF-8): the book's titles and the
# interface's words; under LANG=C the same request stays English ASCII.
ui_lang=C.UTF-8
ui_env="LANGUAGE=ru TRAJLAB_LOCALEDIR='$top_builddir/po'"
rm -rf "$ui_state"
ui_start
ui_expect "ru: the chapters carry the book's Russian titles" "Глава 1\. Выведение ракеты-носителя на околоземную орбиту" 10
ui_expect "ru: the key line is Russian" "^F1[ /].*Справка .*F10[ /].*Выход"
if ui_select "Лаб.*Расчет трассы искусственного спутника Земли"; then t_ok "ru: the lab has its Russian title"
else t_not_ok "ru: the lab has its Russian title" "$(ui_dump)"; fi
ui_keys Enter
ui_expect "ru: the problem screen is Russian" "Вариантов: 20"
ui_type 7
ui_keys Enter
ui_expect "ru: the form is Russian" "вариант 7 из 20"
ui_expect "ru: the parameters have Russian labels and units" "фокальный параметр  *25000  *км"
ui_field e >/dev/null
ui_type 1.5
ui_keys Enter
ui_expect "ru: an out-of-range value is refused in Russian, with the value and the range" \
    "e = 1\.5 вне пределов: допустимо 0 <= e < 1"
ui_type 0.3
ui_keys Enter
ui_gone "вне пределов" >/dev/null
ui_keys F5
ui_expect "ru: the summary has Russian labels and units" "радиус перигея r_p  *19230\.769  *км" 20
ui_expect "ru: the same run gives the same period" "период обращения T  *12\.587997  *ч"
ui_keys F10
ui_wait "Выйти" >/dev/null
ui_keys y
ui_wait_exit 5 >/dev/null
ui_lang=C
rm -rf "$ui_state"
ui_start
ui_expect "ru under LANG=C: English ASCII" "Chapter 1\. Launch vehicle: powered flight" 10
ui_keys F10
ui_wait_exit 5 >/dev/null
t_done
