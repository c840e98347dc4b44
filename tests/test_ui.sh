#!/bin/sh
# The terminal interface, driven through tmux (80 x 24, C.UTF-8, colours):
# the issue's walk (ground-track lab, variant 7, e = 1.5 refused, run,
# summary, preview, export, PNG on disk, quit); a resize during a screen
# and a window below 80 x 24; SIGHUP after an edit and the edit restored;
# the quit question; SIGTERM; Esc cancelling a long run; help.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

ui_walk "utf-8"

# colours are used when the terminal has them (NO_COLOR not set)
ui_start
ui_wait "Chapter 1" 10
ui_grab_e
if grep -q "$(printf '\033')\[[0-9;]*4[0-7]m" "$ui_tmp/screen_e"; then t_ok "colours are on by default"
else t_not_ok "colours are on by default" "$(cat -v "$ui_tmp/screen_e" | head -3)"; fi

# a digit jumps to the chapter's first problem
ui_keys 2
ui_expect "2 jumps to a problem of chapter 2" "^ \(Lab\|Task\), section 2\.[0-9]*: "
ui_keys 4
ui_expect "4 jumps to a problem of chapter 4" "^ \(Lab\|Task\), section 4\.[0-9]*: "
ui_keys Home

# a resize during a screen: the screen is laid out for the new size
ui_select "Lab  *Ground track of an Earth satellite" >/dev/null
ui_keys Enter
ui_wait "No\." >/dev/null
ui_type 7
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
tm resize-window -t ui -x 120 -y 40
if ui_wait_layout 40 "variant 7 of 20"; then t_ok "a resize to 120 x 40 redraws the form for the new size"
else t_not_ok "a resize to 120 x 40 redraws the form for the new size" "$(ui_dump)"; fi
tm resize-window -t ui -x 60 -y 20
ui_expect "below 80 x 24 the screen asks to enlarge the window" "enlarge the window"
if [ "$(wc -l <"$ui_tmp/screen")" -eq 20 ] && ! grep -q "^F1[ /]" "$ui_tmp/screen"; then
    t_ok "the small window shows only the message"; else t_not_ok "the small window shows only the message" "$(ui_dump)"; fi
tm resize-window -t ui -x 80 -y 24
ui_gone "enlarge the window" >/dev/null
if ui_wait_layout 24 "focal parameter  *25000"; then t_ok "back at 80 x 24 the form is whole again"
else t_not_ok "back at 80 x 24 the form is whole again" "$(ui_dump)"; fi

# help for the current screen, from the key table
ui_keys F1
ui_expect "F1 shows the keys of the form" "F5, \^R  *run the computation"
ui_keys Escape
ui_expect "Esc closes the help" "variant 7 of 20"

# an edit, then SIGHUP (the connection drops): saved, terminal restored
ui_field p >/dev/null
ui_type 26000
ui_keys Tab
ui_wait "^\* p .*26000" >/dev/null
kill -HUP "$(ui_pid)"
if ui_wait_exit 10 && [ "$ui_status" = 129 ]; then t_ok "SIGHUP ends trajlab (status 128 + 1)"
else t_not_ok "SIGHUP ends trajlab (status 128 + 1)" "status '$ui_status'"; fi
if ui_gone "^F1[ /]" 2; then t_ok "the terminal is restored after SIGHUP"; else t_not_ok "the terminal is restored after SIGHUP" "$(ui_dump)"; fi
sf="$ui_state/trajlab/session"
if grep -q "^problem groundtrack$" "$sf" && grep -q "^variant 7$" "$sf" && grep -q "^set p 26000$" "$sf"; then
    t_ok "the session state has the problem, the variant and the edit"
else t_not_ok "the session state has the problem, the variant and the edit" "$(cat "$sf" 2>&1)"; fi
ls -A "$ui_state/trajlab" | grep -v '^session$' >/dev/null && t_not_ok "no temporary state file is left" "$(ls -A "$ui_state/trajlab")" || t_ok "no temporary state file is left"

# the restart continues the session
ui_start
ui_expect "the restart offers to continue variant 7 with the edit" "^> Continue: Ground track of an Earth satellite, variant 7, 2 edited values" 10
ui_keys Enter
ui_expect "Enter goes straight to the form with the edit restored" "^\* p .*26000 "
ui_expect "the variant is restored" "variant 7 of 20"

# quitting asks when there are edits not exported in this session: the
# restored ones too (issue 14), and y quits
ui_keys F10
ui_expect "restored edits make quit ask" "not exported in this session: 2"
ui_keys y
if ui_wait_exit 5 && [ "$ui_status" = 0 ]; then t_ok "y quits"
else t_not_ok "y quits" "$(ui_dump)"; fi
ui_start
ui_wait "Continue" 10 >/dev/null
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
ui_field i >/dev/null
ui_type 60
ui_keys Tab
ui_wait "^\* i .*60 " >/dev/null
ui_keys q
ui_expect "q asks before dropping unexported edits" "your next session). Quit trajlab?"
ui_keys n
ui_gone "Quit trajlab?" >/dev/null
if ! ui_dead && ui_wait "variant 7 of 20"; then t_ok "n keeps trajlab running"; else t_not_ok "n keeps trajlab running" "$(ui_dump)"; fi

# Esc cancels a long run and stays in trajlab (99 periods at 0.0005 T:
# 198000 points, near the work limit of issue 14)
ui_field periods >/dev/null
ui_type 99
ui_keys Tab
ui_field step >/dev/null
ui_type 0.0005
ui_keys Tab
ui_wait "^\* .*0\.0005 " >/dev/null
ui_keys F5 Escape
ui_expect "Esc cancels a long run" "The run was cancelled" 20
if ! ui_dead && ui_wait "variant 7 of 20"; then t_ok "after the cancel the form is back"; else t_not_ok "after the cancel the form is back" "$(ui_dump)"; fi
# the same long run to its end: a progress bar, then the results
ui_keys F5
ui_expect "a long run shows its progress" "Computing: Ground track.*variant 7" 10
ui_expect "the long run ends in the results" "perigee radius r_p" 60
ui_keys Escape
ui_wait "variant 7 of 20" >/dev/null

# SIGTERM: saved too (the edited i = 60 is in the state)
kill -TERM "$(ui_pid)"
if ui_wait_exit 10 && [ "$ui_status" = 143 ]; then t_ok "SIGTERM ends trajlab (status 128 + 15)"
else t_not_ok "SIGTERM ends trajlab (status 128 + 15)" "status '$ui_status'"; fi
if grep -q "^set i 60$" "$sf"; then t_ok "SIGTERM saves the session"; else t_not_ok "SIGTERM saves the session" "$(cat "$sf")"; fi

# a hang-up while the quit question is open: the edits are saved, not lost
ui_start
ui_wait "Continue" 10 >/dev/null
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
ui_field i >/dev/null
ui_type 61
ui_keys Tab
ui_wait "^\* i .*61 " >/dev/null
ui_keys q
ui_wait "Quit trajlab?" >/dev/null
kill -HUP "$(ui_pid)"
if ui_wait_exit 10 && [ "$ui_status" = 129 ] && grep -q "^set i 61$" "$sf"; then
    t_ok "SIGHUP during the quit question saves the edits"
else t_not_ok "SIGHUP during the quit question saves the edits" "status '$ui_status'" "$(cat "$sf")"; fi

# the connection drops for real: the tmux server goes, the pty hangs up
ui_start
ui_wait "Continue" 10 >/dev/null
ui_keys Enter
ui_wait "variant 7 of 20" >/dev/null
ui_field raan >/dev/null
ui_type 100
ui_keys Tab
ui_wait "^\* .*longitude.* 100 " >/dev/null
pid=$(ui_pid)
tm kill-server
n=$((100 * ui_scale))
while [ $n -gt 0 ] && ! grep -q "^set raan 100$" "$sf" 2>/dev/null; do sleep 0.05; n=$((n - 1)); done
if grep -q "^set raan 100$" "$sf"; then t_ok "a hang-up of the terminal saves the edit"
else t_not_ok "a hang-up of the terminal saves the edit" "$(cat "$sf")"; fi
n=$((100 * ui_scale))
while [ $n -gt 0 ] && kill -0 "$pid" 2>/dev/null; do sleep 0.05; n=$((n - 1)); done
if kill -0 "$pid" 2>/dev/null; then t_not_ok "trajlab exits after the hang-up"; kill -KILL "$pid"
else t_ok "trajlab exits after the hang-up"; fi

# a damaged state file costs nothing but its damaged lines
printf 'trajlab-session 1\nproblem groundtrack\nvariant 99\n\377\377\nset e 7\n' >"$sf"
ui_start
ui_expect "a damaged state file still starts the menu" "Chapter 1\." 10
ui_keys F10
ui_wait_exit 5 >/dev/null

# a directory typed in the export screen survives a resize
rm -rf "$ui_state"
ui_start
ui_wait "Chapter 1\." 10 >/dev/null
ui_select "Lab  *Ground track of an Earth satellite" >/dev/null
ui_keys Enter
ui_wait "No\." >/dev/null
ui_keys Enter
ui_wait "variant 1 of 20" >/dev/null
ui_keys F5
ui_wait "perigee radius" 20 >/dev/null
ui_type e
ui_wait "Directory" >/dev/null
ui_keys C-u
ui_type "my-report/"
ui_wait "Directory  *my-report/" >/dev/null
tm resize-window -t ui -x 100 -y 30
if ui_wait_layout 30 "Directory  *my-report/"; then t_ok "the typed export directory survives a resize"
else t_not_ok "the typed export directory survives a resize" "$(ui_dump)"; fi
tm resize-window -t ui -x 80 -y 24
ui_keys Escape
ui_keys F10
ui_wait "Quit" >/dev/null && ui_keys y
ui_wait_exit 5 >/dev/null

# not a terminal: the batch fallback text
"$tl" </dev/null >"$ui_tmp/out" 2>&1
if grep -q "needs a terminal" "$ui_tmp/out"; then t_ok "without a terminal trajlab prints the batch help"
else t_not_ok "without a terminal trajlab prints the batch help" "$(cat "$ui_tmp/out")"; fi
t_done
