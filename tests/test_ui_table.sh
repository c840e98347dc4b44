#!/bin/sh
# The table input of task 4.4 (entry2d: a roll program gamma(t)) in the
# terminal interface, driven through tmux: F4 in the form opens the table
# screen; a missing file is refused inline and the table in use stays; the
# loaded table drives the runs, which is checked against independent truths:
#   (a) a constant table gamma = 45 deg (two rows) gives the same maximum
#       load factor as the run without a table and roll = 45 in the form,
#       while the form's roll is back at the variant's 30 deg;
#   (b) a varying table gives another n_max, the one the batch command
#       (trajlab run entry2d --table FILE) prints for the same file;
#   (c) the headers of the form and of the results name the table;
#   (d) after SIGHUP the state file has the table line and the restart runs
#       with the table again;
#   (e) an empty path clears it: the run is the one of roll = 30 again.
# Then a table that no longer loads at the restart is dropped with a message,
# and opening another problem drops the table (its form has no F4).
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/test_ui_lib.sh"

work="$ui_tmp/work"
sf="$ui_state/trajlab/session"
printf 't [s],roll [deg]\n0,45\n1000,45\n' >"$work/roll45.csv"
printf '# a bank reversal program\nt [s],roll [deg]\n0,0\n120,60\n400,90\n' >"$work/ramp.csv"
printf 't [s],roll [deg]\n5,10\n5,20\n' >"$work/repeat.csv"

# nmax: the maximum load factor on the results screen now.
nmax() {
    ui_grab
    sed -n 's/^ *maximum load factor n_max (4\.2)  *\([-+0-9.e]*\).*/\1/p' "$ui_tmp/screen" | head -n 1
}

# run_nmax TAG: F5 in the form; the results' n_max into $got (empty on failure).
run_nmax() {
    got=
    ui_keys F5
    if ui_wait "^ *maximum load factor n_max (4\.2)  *[0-9]" 20; then got=$(nmax); fi
    if [ -n "$got" ]; then t_ok "$1: the run shows n_max = $got"
    else t_not_ok "$1: the run shows n_max" "$(ui_dump)"; fi
}

# same A B: the two summary numbers are equal (as printed, %.8g).
same() { [ -n "$1" ] && [ "$1" = "$2" ]; }
# close A B: equal to 8 significant digits (the batch command prints 10).
close() {
    [ -n "$1" ] && [ -n "$2" ] &&
        awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; m = a < 0 ? -a : a
            exit !(d <= 1e-7 * m) }'
}

# back_to_form: Esc from the results, until the form of task 4.4 is back.
back_to_form() {
    ui_keys Escape
    ui_wait "variant 1 of 20" >/dev/null
}

# open_table: F4 in the form, until the table screen is up.
open_table() {
    ui_keys F4
    ui_wait "Table input of Task 4\.4" >/dev/null
}

# ---- the form of task 4.4 and its key ---------------------------------------
ui_start
ui_expect "the main menu is up" "Chapter 1\. Launch vehicle" 10
if ui_select "Task  *Planar entry with a roll program"; then t_ok "the cursor reaches task 4.4"
else t_not_ok "the cursor reaches task 4.4" "$(ui_dump)"; fi
ui_keys Enter
ui_expect "Enter opens task 4.4" "Task, section 4\.4: Planar entry with a roll program"
ui_keys Enter
ui_expect "Enter opens the form with variant 1" "variant 1 of 20"
ui_expect "the form has the variant's roll of 30 deg" "^  γ  *roll angle.*\( \|▶\)30  *deg"
ui_grab
keyline=$(tail -n 1 "$ui_tmp/screen")
case "$keyline" in
"F1 Help"*"F4 Table"*"F10 Quit") t_ok "the key line of the form offers F4 Table (and keeps Help, Back, Quit)" ;;
*) t_not_ok "the key line of the form offers F4 Table (and keeps Help, Back, Quit)" "key line: '$keyline'" ;;
esac
if head -n 1 "$ui_tmp/screen" | grep -q "table:"; then t_not_ok "no table is named before one is loaded" "$(ui_dump)"
else t_ok "no table is named before one is loaded"; fi
ui_keys F1
ui_expect "the form's help lists F4" "F4, ^T  *load the problem's table input from a CSV file"
ui_keys Escape
ui_wait "variant 1 of 20" >/dev/null

# ---- the truths without a table: roll 30 (the variant) and roll 45 ----------
run_nmax "roll = 30, no table"
n30=$got
if head -n 1 "$ui_tmp/screen" | grep -q "table:"; then t_not_ok "the results of a run without a table name none" "$(ui_dump)"
else t_ok "the results of a run without a table name none"; fi
back_to_form
ui_field roll >/dev/null
ui_type 45
ui_keys Enter
ui_expect "roll = 45 is taken" "^\* γ  *roll angle.* 45  *deg"
run_nmax "roll = 45, no table"
n45=$got
if [ -n "$n30" ] && [ -n "$n45" ] && [ "$n30" != "$n45" ]; then t_ok "the roll changes n_max ($n30 against $n45)"
else t_not_ok "the roll changes n_max ($n30 against $n45)"; fi
back_to_form
ui_field roll >/dev/null
ui_keys F2
ui_expect "F2 sets roll back to the variant's 30" "^  γ  *roll angle.*\( \|▶\)30  *deg"

# ---- the table screen: a missing file is refused inline ----------------------
open_table
ui_expect "F4 opens the table screen with what the table is" "roll program γ(t): columns t \[s\] and roll \[deg\]"
ui_expect "the table screen says nothing is loaded" "Loaded now  *no table"
ui_keys F1
ui_expect "the table screen's help lists Enter" "Enter  *load the file"
ui_keys Escape
ui_wait "Table input of Task 4\.4" >/dev/null
ui_type missing.csv
ui_keys Enter
ui_expect "a missing file is refused inline, named" "missing\.csv: No such file or directory"
ui_expect "the refused file leaves the screen up" "Table input of Task 4\.4"

# ---- (a) a constant table equals the constant parameter ------------------------
ui_type roll45.csv
ui_keys Enter
ui_expect "Enter loads the table and says so" "Table loaded: roll45\.csv (2 rows)"
ui_expect "(c) the form's header names the table" "^ trajlab .*parameters  |  table: roll45\.csv, 2 rows"
ui_expect "the form's roll is still 30" "^  γ  *roll angle.*\( \|▶\)30  *deg"
run_nmax "constant table 45, roll = 30"
if same "$got" "$n45"; then t_ok "(a) the constant table gives the n_max of roll = 45 ($got)"
else t_not_ok "(a) the constant table gives the n_max of roll = 45" "table: '$got', roll 45: '$n45', roll 30: '$n30'"; fi
if head -n 1 "$ui_tmp/screen" | grep -q "results  |  table: roll45\.csv, 2 rows"; then
    t_ok "(c) the results' header names the table"
else t_not_ok "(c) the results' header names the table" "$(ui_dump)"; fi

# ---- (b) a varying table: another n_max, the batch command's -------------------
back_to_form
open_table
ui_expect "the table screen shows the table in use" "Loaded now  *table: roll45\.csv, 2 rows"
ui_type ramp.csv
ui_keys Enter
ui_expect "the varying table is loaded" "Table loaded: ramp\.csv (3 rows)"
run_nmax "varying table"
nramp=$got
if [ -n "$nramp" ] && [ "$nramp" != "$n45" ] && [ "$nramp" != "$n30" ]; then
    t_ok "(b) the varying table changes n_max ($nramp)"
else t_not_ok "(b) the varying table changes n_max" "ramp '$nramp', 45 '$n45', 30 '$n30'"; fi
cli=$(cd "$work" && LC_ALL=C.UTF-8 LANGUAGE= "$tl" run entry2d --variant 1 --table ramp.csv 2>&1 |
    sed -n 's/^ *maximum load factor n_max (4\.2)  *\([-+0-9.e]*\).*/\1/p')
if close "$nramp" "$cli"; then t_ok "(b) n_max is the batch command's for the same table ($cli)"
else t_not_ok "(b) n_max is the batch command's for the same table" "interface '$nramp', batch '$cli'"; fi
# the export of that result: its own file names and the table in the PNG
ui_type e
ui_expect "the export names the files of a run with a table" "(entry2d-v1-table\*\.csv)"
ui_keys Enter
ui_expect "the export writes them" "trajlab-out/entry2d-v1-table-roll\.png" 30
if LC_ALL=C grep -aq "trajlab:table.t \[s\], roll \[deg\]: 0 0; 120 60; 400 90" \
    "$work/trajlab-out/entry2d-v1-table-roll.png" 2>/dev/null; then
    t_ok "the exported PNG carries the table the run used"
else t_not_ok "the exported PNG carries the table the run used" "$(ls "$work/trajlab-out" 2>&1)"; fi
ui_keys Escape
ui_wait "^ trajlab .*results" >/dev/null

# a file that does not load keeps the table in use
back_to_form
open_table
ui_type missing.csv
ui_keys Enter
ui_wait "missing\.csv: No such file" >/dev/null
# a table that a run would refuse is refused at once, with the run's reason
ui_keys C-u
ui_type repeat.csv
ui_keys Enter
ui_expect "a table with repeated times is refused when loaded" \
    "roll table: node 2: t = 5 s is not after t = 5 s of node 1 (times must"
ui_keys Escape
ui_expect "after a refused file the old table is still in use" "^ trajlab .*parameters  |  table: ramp\.csv, 3 rows"

# ---- (d) SIGHUP and the restart ------------------------------------------------------
kill -HUP "$(ui_pid)"
if ui_wait_exit 10 && [ "$ui_status" = 129 ]; then t_ok "SIGHUP ends trajlab"
else t_not_ok "SIGHUP ends trajlab" "status '$ui_status'"; fi
saved=$(sed -n 's/^table //p' "$sf" 2>/dev/null)
case "$saved" in
/*) if [ "$saved" -ef "$work/ramp.csv" ]; then t_ok "(d) the state file has the table's absolute path"
    else t_not_ok "(d) the state file has the table's absolute path" "$(cat "$sf")"; fi ;;
*) t_not_ok "(d) the state file has the table's absolute path" "$(cat "$sf" 2>&1)" ;;
esac
ui_start
ui_expect "the restart offers to continue task 4.4" "^> Continue: Planar entry with a roll program" 10
ui_keys Enter
ui_expect "(d) the restored form names the table" "^ trajlab .*parameters  |  table: ramp\.csv, 3 rows"
run_nmax "the restored table"
if same "$got" "$nramp"; then t_ok "(d) the restored table gives the same n_max"
else t_not_ok "(d) the restored table gives the same n_max" "now '$got', before '$nramp'"; fi

# ---- (e) an empty path clears the table -----------------------------------------------
back_to_form
open_table
ui_keys C-u
ui_keys Enter
ui_expect "(e) an empty path clears the table" "No table: the runs use the parameters alone\."
if head -n 1 "$ui_tmp/screen" | grep -q "table:"; then t_not_ok "(e) the header names no table" "$(ui_dump)"
else t_ok "(e) the header names no table"; fi
run_nmax "cleared table"
if same "$got" "$n30"; then t_ok "(e) without the table the run is roll = 30's again"
else t_not_ok "(e) without the table the run is roll = 30's again" "now '$got', roll 30 '$n30'"; fi

# ---- a table that no longer loads at the restart is dropped ----------------------------
back_to_form
open_table
ui_type ramp.csv
ui_keys Enter
ui_wait "Table loaded: ramp\.csv" >/dev/null
ui_keys F10
if ui_wait_exit 10 && [ "$ui_status" = 0 ] && grep -q "^table /.*/ramp\.csv$" "$sf"; then
    t_ok "quitting saves the table line"
else t_not_ok "quitting saves the table line" "status '$ui_status'" "$(cat "$sf" 2>&1)"; fi
mv "$work/ramp.csv" "$work/ramp-moved.csv"
ui_start
ui_expect "a table that no longer loads is dropped with the reason" "^Table dropped: /.*/ramp\.csv: No such file or directory" 10
ui_keys Enter
ui_expect "the session goes on without the table" "variant 1 of 20"
if head -n 1 "$ui_tmp/screen" | grep -q "table:"; then t_not_ok "the dropped table is not named" "$(ui_dump)"
else t_ok "the dropped table is not named"; fi
kill -HUP "$(ui_pid)"
ui_wait_exit 10 >/dev/null
if grep -q "^table " "$sf"; then t_not_ok "the dropped table is not saved again" "$(cat "$sf")"
else t_ok "the dropped table is not saved again"; fi

# ---- another problem drops the table; its form has no F4 -------------------------------
mv "$work/ramp-moved.csv" "$work/ramp.csv"
ui_start
ui_wait "Continue" 10 >/dev/null
ui_keys Enter
ui_wait "variant 1 of 20" >/dev/null
open_table
ui_type ramp.csv
ui_keys Enter
ui_wait "parameters  |  table: ramp\.csv" >/dev/null
ui_keys Escape
ui_wait "No\." >/dev/null
ui_keys Escape
ui_wait "Chapter 1\." >/dev/null
ui_keys Home
ui_select "Lab  *Ground track of an Earth satellite" >/dev/null
ui_keys Enter
ui_wait "Lab, section 2\.4: Ground track" >/dev/null
ui_keys Enter
ui_expect "the ground-track form opens" "variant 1 of 20"
ui_grab
keyline=$(tail -n 1 "$ui_tmp/screen")
case "$keyline" in
*F4*) t_not_ok "a problem without a table input has no F4 on the key line" "key line: '$keyline'" ;;
"F1 Help"*"F6 Results"*"F10 Quit") t_ok "a problem without a table input has no F4 on the key line" ;;
*) t_not_ok "a problem without a table input has no F4 on the key line" "key line: '$keyline'" ;;
esac
ui_keys F4
ui_expect "F4 there says the problem takes no table" "This problem takes no table input\."
ui_keys Escape
ui_wait "No\." >/dev/null
ui_keys Escape
ui_wait "Chapter 1\." >/dev/null
ui_select "Task  *Planar entry with a roll program" >/dev/null
ui_keys Enter
ui_wait "Task, section 4\.4: Planar entry" >/dev/null
ui_keys Enter
ui_expect "task 4.4 opens again" "variant 1 of 20"
if head -n 1 "$ui_tmp/screen" | grep -q "table:"; then t_not_ok "opening another problem dropped the table" "$(ui_dump)"
else t_ok "opening another problem dropped the table"; fi
ui_keys F10
if ui_wait_exit 10 && [ "$ui_status" = 0 ]; then t_ok "F10 quits"
else t_not_ok "F10 quits" "status '$ui_status'" "$(ui_dump)"; fi
t_done
