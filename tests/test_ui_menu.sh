#!/bin/sh
# The main menu offers every registered problem and every task preset:
# the cursor is stepped through the whole menu, the heading of the info
# pane read at each line, and each entry of `trajlab list` ("Lab, section
# S: Title") and of `trajlab tasks` ("Task N: Title") must be among them.
# Then each problem of the list is opened from the menu, run with its
# defaults (its first variant for a lab) and its results screen shown.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

# ui_quit: F10, and "y" if trajlab asks (it asks only with edits to lose);
# returns once it has exited.
ui_quit() {
    ui_keys F10
    n=$(( 10 * 20 * ui_scale ))
    while [ "$n" -gt 0 ] && ! ui_dead; do
        ui_grab
        grep -q "Quit trajlab?" "$ui_tmp/screen" && ui_keys y
        sleep 0.05
        n=$((n - 1))
    done
    ui_wait_exit 10 >/dev/null
}

heads="$ui_tmp/heads"
: >"$heads"
ui_start
ui_wait "Chapter 1" 10 >/dev/null
ui_keys Home
ui_grab
cur=$(grep "^> " "$ui_tmp/screen")
i=0
while [ $i -lt 400 ]; do
    sed -n '/^────/{n;p;q}' "$ui_tmp/screen" >>"$heads"
    ui_keys Down
    n=$(( 2 * 20 * ui_scale ))
    while [ "$n" -gt 0 ]; do
        ui_grab
        now=$(grep "^> " "$ui_tmp/screen")
        [ -n "$now" ] && [ "$now" != "$cur" ] && break
        sleep 0.05
        n=$((n - 1))
    done
    [ "$now" = "$cur" ] && break
    cur=$now
    i=$((i + 1))
done

# in_heads TEXT: some heading starts with TEXT (cut at 70 columns: the
# pane is 80 wide, a long title ends in "…").
in_heads() {
    want=$(printf ' %s' "$1" | cut -c1-70)
    cut -c1-70 "$heads" | grep -qxF -- "$want" ||
        grep -qF -- "$want" "$heads"
}

"$tl" list >"$ui_tmp/list" || t_not_ok "trajlab list runs"
while read -r id section kind title; do
    case $kind in lab) k=Lab ;; *) k=Task ;; esac
    if in_heads "$k, section $section: $title"; then t_ok "the menu offers $id ($k, section $section)"
    else t_not_ok "the menu offers $id ($k, section $section)" "$(sed 's/^/| /' "$heads")"; fi
done <"$ui_tmp/list"

"$tl" tasks >"$ui_tmp/tasks" || t_not_ok "trajlab tasks runs"
while read -r task id title; do
    if in_heads "Task $task: $title"; then t_ok "the menu offers task $task ($id)"
    else t_not_ok "the menu offers task $task ($id)" "$(sed 's/^/| /' "$heads")"; fi
done <"$ui_tmp/tasks"
ui_quit

# every problem opens from the menu (its chapter's key, then the cursor),
# runs with its defaults or its first variant, and shows each of its
# figures as a preview (Right steps to the next)
while read -r id section kind title; do
    rm -rf "$ui_state"
    ui_start
    ui_wait "Chapter 1" 10 >/dev/null
    ch=${section%%.*}
    ui_type "$ch"
    case $kind in lab) k=Lab ;; *) k=Task ;; esac
    short=$(printf '%s' "$title" | cut -c1-30)
    # the chapter key lands on the chapter's first lab: a task listed
    # before it is reached from the chapter before (or the top)
    found=0
    ui_select "  $k  *$short" && found=1
    if [ $found = 0 ]; then
        if [ "$ch" -gt 1 ]; then ui_type $((ch - 1)); else ui_keys Home; fi
        sleep 0.3
        ui_select "  $k  *$short" && found=1
    fi
    if [ $found = 0 ]; then
        t_not_ok "$id: the cursor reaches it" "$(ui_dump)"
        continue
    fi
    ui_keys Enter
    ui_wait "^ $k, section $section" 5 >/dev/null
    ui_keys Enter
    if ! ui_wait "F5 Run" 5; then t_not_ok "$id: the form opens" "$(ui_dump)"; continue; fi
    ui_keys F5
    if ui_wait "Summary" 60; then t_ok "$id: runs from the interface and shows its results"
    else t_not_ok "$id: runs from the interface and shows its results" "$(ui_dump)"; continue; fi
    ui_type f
    ui_wait "This problem draws no figures\.\|Enter or p: preview" 10 >/dev/null
    if grep -q "This problem draws no figures\." "$ui_tmp/screen"; then
        t_ok "$id: the figures pane says it draws none"
        ui_quit
        continue
    fi
    ui_keys Enter
    if ui_wait "preview  >  figure 1/" 10; then
        nfig=$(sed -n 's/.*preview  >  figure 1\/\([0-9]*\).*/\1/p' "$ui_tmp/screen" | head -n 1)
        f=2
        while [ "$f" -le "$nfig" ]; do
            ui_keys Right
            ui_wait "preview  >  figure $f/$nfig" 10 >/dev/null || break
            f=$((f + 1))
        done
        if [ "$f" -gt "$nfig" ]; then t_ok "$id: its $nfig figure(s) preview in the interface"
        else t_not_ok "$id: its figure $f of $nfig previews" "$(ui_dump)"; fi
    else
        t_not_ok "$id: its figures preview in the interface" "$(ui_dump)"
    fi
    ui_quit
done <"$ui_tmp/list"
t_done
