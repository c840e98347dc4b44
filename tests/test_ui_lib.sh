# trajlab UI tests: drive the interface in a detached tmux session (80 x 24,
# a private server socket, a clean environment, a temporary HOME and
# XDG_STATE_HOME) and poll the pane until the expected text appears.
# Source after tests/tap.sh; set ui_lang (default C.UTF-8) and ui_env
# (extra VAR=value words for the program) before ui_start.
tl="$top_builddir/trajlab"
ui_tmp=$(mktemp -d)
ui_base="trajlab-test-$$"
ui_n=0
ui_sock="$ui_base-0"
ui_lang=${ui_lang:-C.UTF-8}
ui_env=${ui_env:-}
ui_wrap=${ui_wrap:-}
# Waits end as soon as the screen is right; the scale only bounds how long
# a slow machine (a loaded CI runner, a sanitizer build) may take.
ui_scale=${ui_scale:-3}
unset TMUX
mkdir -p "$ui_tmp/home" "$ui_tmp/work"
ui_state="$ui_tmp/state"
cat >"$ui_tmp/tmux.conf" <<'EOF'
set -g status off
set -g remain-on-exit on
set -g default-terminal tmux-256color
set -g history-limit 100
EOF

ui_cleanup() {
    i=0
    while [ $i -le $ui_n ]; do tmux -L "$ui_base-$i" kill-server 2>/dev/null; i=$((i + 1)); done
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$ui_base-"*
    rm -rf "$ui_tmp"
}
trap ui_cleanup EXIT

# ui_skip_all REASON: no tmux (or the like): one skipped test, exit 0.
ui_skip_all() { echo "1..0 # SKIP $1"; exit 0; }
command -v tmux >/dev/null 2>&1 || ui_skip_all "tmux is not installed"
[ -x "$tl" ] || ui_skip_all "no trajlab binary at $tl"

tm() { tmux -L "$ui_sock" "$@"; }

# ui_start [VAR=value]...: a fresh session running trajlab in $ui_tmp/work,
# on a server of its own (a new socket: no race with the old server's exit).
ui_start() {
    tm kill-server 2>/dev/null
    ui_n=$((ui_n + 1))
    ui_sock="$ui_base-$ui_n"
    # shellcheck disable=SC2086
    tm -f "$ui_tmp/tmux.conf" new-session -d -x 80 -y 24 -s ui \
        "cd '$ui_tmp/work' && exec env -i PATH=/usr/bin:/bin HOME='$ui_tmp/home' \
XDG_STATE_HOME='$ui_state' TERM=tmux-256color LANG=$ui_lang LC_ALL=$ui_lang \
TRAJLAB_DATA='$TRAJLAB_DATA' $ui_env $* $ui_wrap '$tl'"
}

ui_keys() { tm send-keys -t ui "$@"; }
# ui_type TEXT: literal characters
ui_type() { tm send-keys -t ui -l "$1"; }
ui_grab() { tm capture-pane -p -t ui >"$ui_tmp/screen" 2>/dev/null; }
ui_grab_e() { tm capture-pane -p -e -t ui >"$ui_tmp/screen_e" 2>/dev/null; }
ui_pane() { tm display-message -p -t ui "$1" 2>/dev/null; }

# ui_wait PATTERN [SECONDS]: 0 once the pane shows the grep pattern.
ui_wait() {
    n=$(( ${2:-5} * 20 * ui_scale ))
    while [ "$n" -gt 0 ]; do
        ui_grab
        grep -q -- "$1" "$ui_tmp/screen" && return 0
        sleep 0.05
        n=$((n - 1))
    done
    return 1
}

# ui_gone PATTERN [SECONDS]: 0 once the pane no longer shows it.
ui_gone() {
    n=$(( ${2:-5} * 20 * ui_scale ))
    while [ "$n" -gt 0 ]; do
        ui_grab
        grep -q -- "$1" "$ui_tmp/screen" || return 0
        sleep 0.05
        n=$((n - 1))
    done
    return 1
}

ui_dump() { sed 's/^/| /' "$ui_tmp/screen"; }

# ui_expect DESCRIPTION PATTERN [SECONDS]
ui_expect() {
    if ui_wait "$2" "${3:-5}"; then t_ok "$1"
    else t_not_ok "$1" "wanted /$2/ on the screen:" "$(ui_dump)"; fi
}

# ui_select GLOB: Down until the highlighted ("> ") line matches; after
# each key, wait for the highlight to move (slow runs under valgrind).
ui_select() {
    i=0
    ui_grab
    cur=$(grep "^> " "$ui_tmp/screen")
    while [ $i -lt 80 ]; do
        case "$cur" in *$1*) return 0 ;; esac
        ui_keys Down
        n=$(( 2 * 20 * ui_scale ))
        # a pane caught mid-redraw has no highlighted line: wait for one
        while [ "$n" -gt 0 ]; do
            ui_grab
            now=$(grep "^> " "$ui_tmp/screen")
            [ -n "$now" ] && [ "$now" != "$cur" ] && break
            sleep 0.05
            n=$((n - 1))
        done
        [ -z "$now" ] || [ "$now" = "$cur" ] && return 1
        cur=$now
        i=$((i + 1))
    done
    return 1
}

# ui_status_line: the line above the key line.
ui_status_line() { ui_grab; tail -n 2 "$ui_tmp/screen" | head -n 1; }

# ui_field NAME: Tab until the status line names the field.
ui_field() {
    i=0
    cur=$(ui_status_line)
    while [ $i -lt 60 ]; do
        case "$cur" in "$1: "*) return 0 ;; esac
        ui_keys Tab
        n=$(( 2 * 20 * ui_scale ))
        while [ "$n" -gt 0 ]; do
            now=$(ui_status_line)
            [ "$now" != "$cur" ] && break
            sleep 0.05
            n=$((n - 1))
        done
        cur=$now
        i=$((i + 1))
    done
    return 1
}

ui_dead() { [ "$(ui_pane '#{pane_dead}')" = 1 ]; }
# ui_wait_exit [SECONDS]: 0 once trajlab has exited; $ui_status is its status.
# tmux can miss the SIGCHLD of a pane (its libutempter handler, tmux issue
# 311): then the pane is dead without a status, and a SIGCHLD to the
# server makes it reap the child.
ui_wait_exit() {
    n=$(( ${1:-5} * 20 * ui_scale ))
    while [ "$n" -gt 0 ]; do
        if ui_dead; then
            ui_status=$(ui_pane '#{pane_dead_status}')
            [ -n "$ui_status" ] && return 0
            kill -CHLD "$(ui_pane '#{pid}')" 2>/dev/null
        fi
        sleep 0.05
        n=$((n - 1))
    done
    ui_status=
    return 1
}
ui_pid() { ui_pane '#{pane_pid}'; }

# ui_screen_ok N: the pane has N rows, the title on the first and the key
# line on the last.
ui_screen_ok() {
    ui_grab
    [ "$(wc -l <"$ui_tmp/screen")" -eq "$1" ] &&
        head -n 1 "$ui_tmp/screen" | grep -q "^ trajlab " &&
        tail -n 1 "$ui_tmp/screen" | grep -q "^F1[ /].*Help"
}

# ui_wait_layout N PATTERN: 0 once the pane shows PATTERN laid out whole
# for N rows (a redraw after a resize may be seen half done).
ui_wait_layout() {
    n=$(( 5 * 20 * ui_scale ))
    while [ "$n" -gt 0 ]; do
        ui_screen_ok "$1" && grep -q -- "$2" "$ui_tmp/screen" && return 0
        sleep 0.05
        n=$((n - 1))
    done
    return 1
}

# ui_png FILE: the file starts with the PNG signature.
ui_png() { [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

# ui_walk_check TAG STAGE: called at the stages "form" and "preview" of the
# walk with the screen just grabbed; tests redefine it.
ui_walk_check() { :; }

# ui_walk TAG: the issue's walk: the ground-track lab, variant 7, e = 1.5
# refused inline, corrected, run, summary, figure preview, export, PNG on
# disk, quit. Leaves trajlab stopped.
ui_walk() {
    w=$1
    rm -rf "$ui_tmp/work/trajlab-out"
    ui_start
    ui_expect "$w: the main menu shows the chapters" "Chapter 1\. Launch vehicle: powered flight" 10
    if ui_select "Lab  *Ground track of an Earth satellite"; then t_ok "$w: the cursor reaches the ground-track lab"
    else t_not_ok "$w: the cursor reaches the ground-track lab" "$(ui_dump)"; fi
    ui_keys Enter
    ui_expect "$w: Enter opens the lab with its description" "Lab, section 2\.4: Ground track of an Earth satellite"
    ui_expect "$w: the variant table has the key parameters" "No\..*p .*e "
    ui_type 7
    ui_expect "$w: typing 7 jumps to variant 7" "^>  *7  .*25000  *0\.05"
    ui_keys Enter
    ui_expect "$w: Enter opens the form with variant 7" "variant 7 of 20"
    ui_expect "$w: the form shows p = 25000 km" "focal parameter  *25000  *km"
    ui_walk_check "$w" form
    if ui_field e; then t_ok "$w: Tab reaches the field e"
    else t_not_ok "$w: Tab reaches the field e" "$(ui_dump)"; fi
    ui_type 1.5
    ui_keys Enter
    ui_expect "$w: e = 1.5 is refused with the reason" "e = 1\.5 is out of range: allowed 0 <= e < 1"
    ui_expect "$w: the refused field is marked inline" "^! e .*1\.5 .*allowed 0 <= e < 1"
    ui_keys F5
    ui_expect "$w: F5 is refused while e is invalid" "Cannot run: e = 1\.5 is out of range"
    ui_type 0.3
    ui_keys Enter
    ui_expect "$w: the corrected e is taken and marked edited" "^\* e .* 0\.3 "
    if ui_gone "out of range"; then t_ok "$w: the error is gone"; else t_not_ok "$w: the error is gone" "$(ui_dump)"; fi
    ui_keys F5
    ui_expect "$w: the run shows the summary" "perigee radius r_p  *19230\.769 km" 20
    ui_expect "$w: the summary has the period in hours" "period T  *12\.587997 h"
    ui_type f
    ui_expect "$w: the figures pane lists the map" "> map  *Ground track"
    ui_keys Enter
    ui_expect "$w: the preview shows the ground track" "Ground track: latitude" 10
    ui_expect "$w: the preview has the longitude range" "-180 .*longitude.* 180"
    ui_walk_check "$w" preview
    ui_type e
    ui_expect "$w: e opens the export with ./trajlab-out/" "Directory  *\./trajlab-out/"
    ui_keys Enter
    ui_expect "$w: the export lists the PNG written" "$ui_tmp/work/trajlab-out/groundtrack-v7-edited-map\.png" 30
    if ui_png "$ui_tmp/work/trajlab-out/groundtrack-v7-edited-map.png"; then t_ok "$w: the PNG is on disk"
    else t_not_ok "$w: the PNG is on disk" "$(ls -la "$ui_tmp/work/trajlab-out" 2>&1)"; fi
    if grep -q '^t \[s\],E \[rad\]' "$ui_tmp/work/trajlab-out/groundtrack-v7-edited.csv" 2>/dev/null; then
        t_ok "$w: the CSV is on disk"; else t_not_ok "$w: the CSV is on disk"; fi
    ui_keys F10
    if ui_wait_exit 10 && [ "$ui_status" = 0 ]; then t_ok "$w: F10 quits at once after an export"
    else t_not_ok "$w: F10 quits at once after an export" "status '$ui_status'" "$(ui_dump)"; fi
    if ui_gone "^F1[ /]" 2; then t_ok "$w: the terminal is restored after quitting"
    else t_not_ok "$w: the terminal is restored after quitting" "$(ui_dump)"; fi
}

# ui_skip DESCRIPTION REASON: a check that cannot be made yet (TAP SKIP).
ui_skip() { t_n=$((t_n + 1)); echo "ok $t_n - $1 # SKIP $2"; }

# ui_open_lab ID [VARIANT]: from the main menu to the form of problem ID
# (its "[ID]" row), variant VARIANT (Enter on the first one otherwise).
ui_open_lab() {
    ui_wait "Chapter 1" 10 >/dev/null
    ui_select "[[]$1]" || return 1
    ui_keys Enter
    ui_wait "No\.\|default values (the book" >/dev/null || return 1
    [ -n "${2:-}" ] && ui_type "$2"
    ui_keys Enter
    ui_wait "Sym  *Parameter" >/dev/null
}

# ui_ms: milliseconds of a monotonic-enough clock.
ui_ms() { echo $(( $(date +%s%N) / 1000000 )); }
