#!/bin/sh
# The issue's walk without colours (NO_COLOR=1) and under a non-UTF-8
# locale (LANG=C): the same screens, attributes instead of colours, and
# plain ASCII on the screen (Greek symbols by name, an ASCII preview).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

esc=$(printf '\033')
ui_walk_check() {
    case "$1:$2" in
    NO_COLOR=1:form)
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

ui_env=""
ui_lang=C
ui_walk "LANG=C"
t_done
