#!/bin/sh
# The Russian interface's figure preview: the figure's own texts in Russian
# and its legend symbols as in English (issue 14: "h" once came out as "ч",
# hours, and "m" as "м", metres, because a symbol went through the
# catalogue as a word); in English the same symbols. The preview is what
# the student sees of a figure before exporting it.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

# legend LANG: the ascent lab's altitude and mass previews, checked
legend() {
    tag=$1
    rm -rf "$ui_state"
    ui_start
    ui_wait "1\." 10 >/dev/null
    ui_keys 1
    ui_keys Enter
    ui_wait "20" 5 >/dev/null
    ui_keys Enter
    ui_wait "^F5" 5 >/dev/null
    ui_keys F5
    # the results' key line (Tab: the next pane), then the list of figures
    ui_wait "^F1.*Tab" 30 >/dev/null
    ui_keys f
    ui_select "altitude" >/dev/null
    ui_keys p
    if [ "$tag" = ru ]; then
        ui_expect "ru: the preview's title and axis are Russian" "Высота h(t): высота h, км" 10
        ui_expect "ru: the x axis is Russian" "время t, с"
    else
        ui_expect "en: the preview's title and axis" "Altitude h(t): altitude h, km" 10
    fi
    ui_expect "$tag: the altitude legend is the symbol h" "^   ⠒⠒⠒⠒ h *$"
    ui_grab
    if grep -q "⠒⠒⠒⠒ ч" "$ui_tmp/screen"; then
        t_not_ok "$tag: no 'ч' (hours) in the altitude legend" "$(ui_dump)"
    else t_ok "$tag: no 'ч' (hours) in the altitude legend"; fi
    ui_keys Right Right Right
    ui_expect "$tag: the mass legend is the symbol m" "^   ⠒⠒⠒⠒ m *$"
    ui_keys F10
    ui_wait_exit >/dev/null 2>&1
}

ui_env=""
legend en
ui_env="LANGUAGE=ru TRAJLAB_LOCALEDIR='$top_builddir/po'"
legend ru
t_done
