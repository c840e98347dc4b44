#!/bin/sh
# The batch CLI: commands, exit statuses, messages, files. Each check runs
# the installed-layout binary against the source tree's share/.
. "$top_srcdir/tests/tap.sh"
. "$top_srcdir/tests/cli_lib.sh"

# run and expect: tests/cli_lib.sh
run "$tl" --version
t_check "--version names the package and version" grep -q "^trajlab 0" "$tmp/out"
run "$tl" --help
t_check "--help lists the run command" grep -q "run " "$tmp/out"
# the man page keeps step with --help: every long option of both is in the other
for c in run assign key check; do
run "$tl" $c --help
missing=""
for o in $(grep -o -- '--[a-z]*' "$tmp/out" | sort -u); do
    grep -q -- "$(echo "$o" | sed 's/-/\\\\-/g')" "$top_srcdir/man/trajlab.1" || missing="$missing $o"
done
[ -z "$missing" ] && t_ok "the man page has every option of $c --help" || t_not_ok "the man page has every option of $c --help" "missing:$missing"
done
run "$tl" list
t_check "list shows groundtrack with its section" grep -q "^groundtrack *2.4" "$tmp/out"
run "$tl" list --json
t_check "list --json starts a JSON array" grep -q '^\[{"id": ' "$tmp/out"
t_check "list --json has groundtrack with chapter and section" grep -q '{"id": "groundtrack", "chapter": 2, "section": "2.4", "kind": "lab"' "$tmp/out"
t_check "list --json ends the array" sh -c "tail -n 1 '$tmp/out' | grep -q '}]\$'"
run "$tl" variants groundtrack
[ "$(tail -n +2 "$tmp/out" | wc -l)" -eq 20 ] && t_ok "variants lists 20 rows" || t_not_ok "variants lists 20 rows" "$(cat "$tmp/out")"
run "$tl" variants transfer
t_check "variants shows the transfer lab's swept interval as lo..hi (variant 1 sweeps chi1)" \
    grep -q '^1  *7500  *0\.1  *9000  *0\.2  *0  *0  *0\.15  *0\.\.1\.047$' "$tmp/out"
run "$tl" variants groundtrack --json
t_check "variants --json has variant 20 with p = 12000" grep -q '{"variant": 20, "raan": 150, "i": 28, "argp": 75, "p": 12000, "e": 0.1' "$tmp/out"
run "$tl" show groundtrack --variant 7
t_check "show --variant 7 gives p = 25000 km" grep -q "^  p  *25000  *km" "$tmp/out"
run "$tl" show navigation --variant 1
t_check "show marks a reconstructed variant with its provenance" grep -q "^Variant 1: y4 reconstructed; d4 computed (the book's table is damaged" "$tmp/out"
run "$tl" show groundtrack --variant 7
t_check "show of a book variant has no provenance line" grep -q "^Variant 7\.\$" "$tmp/out"
run "$tl" run navigation --variant 1
sed -n 2p "$tmp/out" >"$tmp/line"
t_check "run says a reconstructed variant's provenance under its header" grep -q "^Variant 1: y4 reconstructed; d4 computed (the book's table is damaged" "$tmp/line"
run "$tl" variants navigation
t_check "variants shows the provenance column" grep -q "^18 .*synthesised" "$tmp/out"
run "$tl" show navigation --variant 17 --json
t_check "show --json has the provenance" grep -q '"provenance": "y4 reconstructed; d1 lost' "$tmp/out"
run "$tl" show groundtrack --variant 7 --json
t_check "show --json has value and unit" grep -q '"e": {"value": 0.05, "unit": ""' "$tmp/out"

# invalid input: exit 2 with the parameter, the value and the range
# a step so small that the step count overflows a long is refused, with
# the count in %g (not 300 digits), not run into nonsense
expect 2 "hours / step = 8.64e+304 steps: at most" "glonass refuses a step of 1e-300 s by the count" \
    "$tl" run glonass --set step=1e-300
expect 2 "hours / step = 1.44e+303 steps: at most" "coverage refuses a step of 1e-300 min by the count" \
    "$tl" run coverage --set step=1e-300
expect 2 "step = 1e-300 T gives 3e+300 points of the track, more than" "groundtrack says a huge point count in %g" \
    "$tl" run groundtrack --set step=1e-300
expect 2 "help: 'foo' is neither a command nor a problem; the commands are: list, variants, tasks, show, run, .*help; the problems are: frames, sidereal, ascent, " \
    "help of an unknown command (or problem) is a usage error" "$tl" help foo
run "$tl" help run
[ "$st" -eq 0 ] && grep -q "^Usage: trajlab run ID" "$tmp/out" && t_ok "help run shows run's help" ||
    t_not_ok "help run shows run's help" "$(cat "$tmp/out" "$tmp/err")"
expect 2 '--out "": the directory name is empty' "an empty --out is refused by name" \
    "$tl" run groundtrack --out ""
expect 2 "e = 1.5 is out of range: allowed 0 <= e < 1" "e >= 1 is refused" \
    "$tl" run groundtrack --set e=1.5
expect 2 "e = 1 is out of range" "e = 1 exactly is refused" "$tl" run groundtrack --set e=1
expect 2 "p = -5 is out of range: allowed 0 < p <= 1000000 km" "p <= 0 is refused" \
    "$tl" run groundtrack --set p=-5
expect 2 "p = 0 is out of range" "p = 0 is refused" "$tl" run groundtrack --set p=0
expect 2 "variant = 21 is out of range: allowed 1 <= variant <= 20" "a missing variant is refused" \
    "$tl" run groundtrack --variant 21
expect 2 'expected a variant number' "a variant that is not a number is refused" \
    "$tl" run groundtrack --variant seven
expect 2 'unknown parameter "ecc" for groundtrack; known: raan, i' "an unknown parameter is refused" \
    "$tl" run groundtrack --set ecc=0.1
expect 2 'e = "0.1x" is not a number: allowed 0 <= e < 1' "a malformed number is refused" \
    "$tl" run groundtrack --set e=0.1x
expect 2 'e = "nan" is not a number' "nan is refused" "$tl" run groundtrack --set e=nan
expect 2 "expected NAME=VALUE" "--set without = is refused" "$tl" run groundtrack --set e
expect 2 "unknown problem 'nosuch'" "an unknown problem is refused" "$tl" run nosuch
expect 2 "unknown command 'frobnicate'" "an unknown command is refused" "$tl" frobnicate
expect 2 '--method "fast" for groundtrack: allowed accurate, book' "an unknown method is refused with the problem's methods" \
    "$tl" run groundtrack --method fast
expect 2 "allowed png, svg, pdf" "an unknown format is refused" "$tl" run groundtrack --format gif
expect 2 "points of the track, more than" "too many points are refused" "$tl" run groundtrack --set step=1e-7

# entry inputs that make no physical sense are refused with the reason
expect 2 "theta0 = 1 is out of range: allowed -89 <= theta0 <= 0 deg (a positive angle means climbing out" \
    "a positive entry angle is refused with the reason" "$tl" run entry --set theta0=1
expect 2 "sigma_x = 0 is out of range" "sigma_x <= 0 is refused" "$tl" run entry --set sigma_x=0
expect 2 "eps = 1.2 is out of range: allowed 0 < eps <= 1" "emissivity above 1 is refused" "$tl" run entry --set eps=1.2
expect 2 "the end altitude must be below the entry altitude" "an end height above the entry height is refused" \
    "$tl" run entry --set hk=130

expect 2 '--lang "xx": allowed en, ru' "an unknown language is refused" "$tl" --lang xx list
run "$tl" --lang ru run groundtrack --variant 2 --json
[ "$st" -eq 0 ] && grep -q '"variant": 2' "$tmp/out" && t_ok "--lang before a command is taken" || t_not_ok "--lang before a command is taken" "status $st"

# a damaged variant file: file:line: column: what is wrong
mkdir -p "$tmp/data/variants" "$tmp/data/maps"
sed '8s/,25000,/,25x00,/' "$TRAJLAB_DATA/variants/groundtrack.csv" >"$tmp/data/variants/groundtrack.csv"
expect 2 "groundtrack.csv:8: p_km: \"25x00\" is not a number" "a damaged variant file names file, line and column" \
    env TRAJLAB_DATA="$tmp/data" "$tl" run groundtrack --variant 1
sed '1s/,e,/,ecc,/' "$TRAJLAB_DATA/variants/groundtrack.csv" >"$tmp/data/variants/groundtrack.csv"
expect 2 "groundtrack.csv:1: e: missing column" "a missing column is named" \
    env TRAJLAB_DATA="$tmp/data" "$tl" variants groundtrack
sed '4s/,0.7,/,1.7,/' "$TRAJLAB_DATA/variants/groundtrack.csv" >"$tmp/data/variants/groundtrack.csv"
expect 2 "groundtrack.csv:4: e: e = 1.7 is out of range" "an out-of-range cell is named" \
    env TRAJLAB_DATA="$tmp/data" "$tl" show groundtrack
: >"$tmp/data/variants/groundtrack.csv"
expect 2 "groundtrack.csv:1: header: the file is empty" "an empty variant file is named" \
    env TRAJLAB_DATA="$tmp/data" "$tl" variants groundtrack

# a run: summary, JSON, files
run "$tl" run groundtrack --variant 7
t_check "run prints the period in hours" grep -q "period T  *10.96" "$tmp/out"
run "$tl" run groundtrack --variant 7 --json --out "$tmp/o"
t_check "run --json has problem, variant, inputs and results" \
    grep -q '^{"problem": "groundtrack", "variant": 7, "task": null, "inputs": {"raan": {"value": 90, "unit": "deg"}' "$tmp/out"
t_check "run --json reports status ok and the files" grep -q '"status": "ok".*"files": \[".*groundtrack-v7.csv", ".*groundtrack-v7-map.png"\]' "$tmp/out"
t_check "the CSV has a header with units" grep -q '^t \[s\],E \[rad\],eta \[deg\],r \[km\],X \[km\],Y \[km\],Z \[km\],lat \[deg\],lon \[deg\],rev$' "$tmp/o/groundtrack-v7.csv"
[ "$(wc -l <"$tmp/o/groundtrack-v7.csv")" -eq 302 ] && t_ok "3 periods at 0.01 T give 301 rows" || t_not_ok "3 periods at 0.01 T give 301 rows" "$(wc -l <"$tmp/o/groundtrack-v7.csv")"
t_check "the PNG starts with the PNG signature" sh -c "head -c 8 '$tmp/o/groundtrack-v7-map.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
ls -A "$tmp/o" | grep -q '\.tmp\|XXXXXX\|\.[A-Za-z0-9]\{6\}$' && t_not_ok "no temporary files are left" "$(ls "$tmp/o")" || t_ok "no temporary files are left"
run "$tl" run groundtrack --variant 7 --method book --json
t_check "--method book is reported by id and label" grep -q '"method": "book", "method_label": "the book' "$tmp/out"
run "$tl" run groundtrack --variant 7 --method book
t_check "the text names the method id and the run's account of it" grep -q "^method: book, book: fixed-point Kepler iteration, tolerance 1e-3" "$tmp/out"
run "$tl" run hohmann
t_check "a problem of one method names no method id, only the run's account" grep -q "^method: closed forms" "$tmp/out"

# every variant runs and writes its files
all=0
for v in $(seq 1 20); do
    "$tl" run groundtrack --variant "$v" --out "$tmp/all" >/dev/null 2>"$tmp/err" || all=$v
    [ -s "$tmp/all/groundtrack-v$v-map.png" ] && [ -s "$tmp/all/groundtrack-v$v.csv" ] || all=$v
done
[ "$all" -eq 0 ] && t_ok "all 20 variants run with --out" || t_not_ok "all 20 variants run with --out" "variant $all: $(cat "$tmp/err")"

# a table input: a constant roll program equals the constant roll parameter
printf 't [s],roll [deg]\n0,30\n2000,30\n' >"$tmp/roll30.csv"
run "$tl" run entry2d --variant 3 --set roll=30 --json
want=$(grep -o '"n_max": {[^}]*}' "$tmp/out")
run "$tl" run entry2d --variant 3 --set roll=0 --table "$tmp/roll30.csv" --json
got=$(grep -o '"n_max": {[^}]*}' "$tmp/out")
[ -n "$want" ] && [ "$got" = "$want" ] && t_ok "a constant roll table gives the constant-roll result" ||
    t_not_ok "a constant roll table gives the constant-roll result" "wanted $want, got $got"
printf 't,roll\n0,0\n150,90\n' >"$tmp/rollv.csv"
run "$tl" run entry2d --variant 3 --table "$tmp/rollv.csv" --json
[ "$st" -eq 0 ] && ! grep -q "$want" "$tmp/out" && t_ok "a varying roll table changes the result" ||
    t_not_ok "a varying roll table changes the result" "status $st"
# the export of a run with a table: its own file names, the table in the
# PNG's metadata, row by row as the file gave it
run "$tl" run entry2d --variant 3 --table "$tmp/rollv.csv" --out "$tmp/tab"
png="$tmp/tab/entry2d-v3-table-roll.png"
[ "$st" -eq 0 ] && [ -s "$png" ] && [ -s "$tmp/tab/entry2d-v3-table.csv" ] && [ ! -e "$tmp/tab/entry2d-v3.csv" ] &&
    t_ok "an export with a table names its files <id>-v<N>-table" ||
    t_not_ok "an export with a table names its files <id>-v<N>-table" "$(ls "$tmp/tab" 2>&1)"
LC_ALL=C grep -aq "trajlab:table.t \[s\], roll \[deg\]: 0 0; 150 90" "$png" &&
    t_ok "the PNG's metadata has the table in the file's units" ||
    t_not_ok "the PNG's metadata has the table in the file's units" "$(LC_ALL=C strings "$png" | grep -a -A1 trajlab:table)"
run "$tl" run entry2d --variant 3 --out "$tmp/notab"
! LC_ALL=C grep -aq "trajlab:table" "$tmp/notab/entry2d-v3-roll.png" && t_ok "without a table the PNG has no table entry" ||
    t_not_ok "without a table the PNG has no table entry"
awk 'BEGIN { print "t,roll"; for (i = 0; i < 3000; i++) print i, ",", i % 90 }' | tr -d ' ' >"$tmp/long.csv"
run "$tl" run entry2d --variant 3 --table "$tmp/long.csv" --out "$tmp/long"
LC_ALL=C grep -aq "; 1 1; 2 2; .* \.\.\. (3000 rows in all)" "$tmp/long/entry2d-v3-table-roll.png" &&
    t_ok "a long table's metadata ends with its row count" ||
    t_not_ok "a long table's metadata ends with its row count" "status $st"
expect 2 "entryranges takes no table input" "a table for a problem without one is refused" \
    "$tl" run entryranges --table "$tmp/roll30.csv"
printf 't,rol\n0,1\n' >"$tmp/bad.csv"
expect 2 "bad.csv:1: roll: missing column" "a table without its column is refused" \
    "$tl" run entry2d --table "$tmp/bad.csv"
printf 't,roll\n0,1\n5,x\n' >"$tmp/bad.csv"
expect 2 'bad.csv:3: roll: "x" is not a number' "a bad table cell names file, line and column" \
    "$tl" run entry2d --table "$tmp/bad.csv"
printf 't,roll\n5,1\n5,2\n' >"$tmp/bad.csv"
expect 2 "times must increase" "a table with repeated times is refused" "$tl" run entry2d --table "$tmp/bad.csv"
expect 2 "No such file" "a missing table file is named" "$tl" run entry2d --table "$tmp/none.csv"

# parameter kinds in show and --json
run "$tl" show groundtrack --variant 7 --json
t_check "show --json names each parameter's kind" grep -q '"e": {"value": 0.05, "unit": "", "label": "eccentricity", "min": 0, "max": 1, "kind": "number"}' "$tmp/out"
t_check "show --json says the variant and no task" grep -q '^{"problem": "groundtrack", "variant": 7, "task": null' "$tmp/out"
# --json without the one number that differs between two runs: the CPU time
no_cpu() { sed 's/"compute_s": [-0-9.e+]*/"compute_s": T/' "$1"; }
# "stats" (issue 15): the book's RK4 evaluates the rhs 4 times a step; the
# three events that need the model (ablation, the two maxima) share one
# evaluation a point, where unshared they would cost 3 besides the rhs
run "$tl" run entry --variant 3 --method book --json
stats=$(grep -o '"stats": {"compute_s": [0-9.e-]*, "steps": [0-9]*, "rhs_evals": [0-9]*, "event_evals": [0-9]*, "model_evals": [0-9]*}' "$tmp/out")
stat() { printf '%s' "$stats" | sed "s/.*\"$1\": \([0-9]*\).*/\1/"; }
[ "$st" -eq 0 ] && [ -n "$stats" ] && [ "$(stat rhs_evals)" -ge $((4 * $(stat steps))) ] &&
    [ "$(stat model_evals)" -lt $(($(stat rhs_evals) + 3 * $(stat event_evals))) ] &&
    t_ok "run --json has the stats: rhs >= 4 RK4 steps, the events share the model" ||
    t_not_ok "run --json has the stats: rhs >= 4 RK4 steps, the events share the model" "$stats"
run "$tl" show ascent --json
flat=$(grep -o '{"name": "flat", "label": "[^"]*", "value": [-0-9.e]*}' "$tmp/out" | sed 's/.*"value": //; s/}//')
if [ -n "$flat" ]; then
    run "$tl" run ascent --set gmodel=flat --json; no_cpu "$tmp/out" >"$tmp/by-name"
    run "$tl" run ascent --set "gmodel=$flat" --json
    [ "$st" -eq 0 ] && no_cpu "$tmp/out" | cmp -s "$tmp/by-name" - && grep -q '"gmodel": {"value": "flat"' "$tmp/out" &&
        t_ok "--set gmodel=flat and the old number $flat give the same run" ||
        t_not_ok "--set gmodel=flat and the old number $flat give the same run" "status $st"
    expect 2 'gmodel = "round" is not one of the options: ' "an unknown option names the options" \
        "$tl" run ascent --set gmodel=round
    run "$tl" show ascent
    t_check "show lists a choice's options with their labels" grep -q "^      flat  *= $flat " "$tmp/out"
else
    t_ok "--set gmodel=flat # SKIP gmodel is not a choice on this branch"
fi

# methods and tasks
expect 2 "run: --task and --variant cannot be used together" "--task with --variant is a usage error" \
    "$tl" run groundtrack --task 1.1 --variant 2
expect 2 '--task "99.99": ' "an unknown task is refused" "$tl" run groundtrack --task 99.99
expect 2 "show: --task and --variant cannot be used together" "show: --task with --variant is a usage error" \
    "$tl" show groundtrack --task 1.1 --variant 2
expect 2 "run: --series goes with --json" "--series without --json is a usage error" \
    "$tl" run groundtrack --series
run "$tl" tasks
[ "$st" -eq 0 ] && t_ok "tasks lists the book's tasks" || t_not_ok "tasks lists the book's tasks" "status $st"
first=$(head -n 1 "$tmp/out")
if [ -n "$first" ]; then
    task=$(echo "$first" | awk '{print $1}') prob=$(echo "$first" | awk '{print $2}')
    run "$tl" run "$prob" --task "$task" --json
    t_check "run --task $task says the task in --json" grep -q "^{\"problem\": \"$prob\", \"variant\": null, \"task\": \"$task\"" "$tmp/out"
    run "$tl" run "$prob" --task "$task"
    [ "$st" -eq 0 ] && head -n 1 "$tmp/out" | grep -q "^$prob, task $task: " && ! grep -q "default values" "$tmp/out" &&
        t_ok "run --task $task names the task, not the default values" ||
        t_not_ok "run --task $task names the task, not the default values" "$(head -n 3 "$tmp/out")"
    run "$tl" show "$prob" --task "$task"
    t_check "show --task $task names the task" grep -q "^Task $task: " "$tmp/out"
    run "$tl" run "$prob" --task "$task" --out "$tmp/task"
    [ "$st" -eq 0 ] && ls "$tmp/task" | grep -q "^$prob-t$task[-.]" && ! ls "$tmp/task" | grep -q -- "-v[0-9]" &&
        t_ok "an export of a task names its files <id>-t<task>" ||
        t_not_ok "an export of a task names its files <id>-t<task>" "$(ls "$tmp/task")"
    run "$tl" run "$prob" --task nosuch
    [ "$st" -eq 2 ] && grep -q "known: .*$task" "$tmp/err" && t_ok "an unknown task names the known ones" ||
        t_not_ok "an unknown task names the known ones" "$(cat "$tmp/err")"
    run "$tl" tasks "$prob" --json
    t_check "tasks ID --json has the statement" grep -q "\"task\": \"$task\", \"problem\": \"$prob\", .*\"statement\": " "$tmp/out"
else
    t_ok "run --task # SKIP no problem serves a task on this branch"
fi

# an edit, another method: their own files, the plain variant's kept
run "$tl" run groundtrack --variant 7 --out "$tmp/keep"
cp "$tmp/keep/groundtrack-v7.csv" "$tmp/v7.csv"; cp "$tmp/keep/groundtrack-v7-summary.csv" "$tmp/v7-summary.csv"
run "$tl" run groundtrack --variant 7 --set e=0.2 --out "$tmp/keep"
run "$tl" run groundtrack --variant 7 --method book --set step=0.02 --out "$tmp/keep"
run "$tl" run groundtrack --variant 7 --set e=0.05 --out "$tmp/keep"
[ -s "$tmp/keep/groundtrack-v7-edited.csv" ] && [ -s "$tmp/keep/groundtrack-v7-book-edited-summary.csv" ] &&
    [ ! -e "$tmp/keep/groundtrack-v7-book.csv" ] && t_ok "an edit and another method name their files -edited, -book" ||
    t_not_ok "an edit and another method name their files -edited, -book" "$(ls "$tmp/keep")"
cmp -s "$tmp/v7.csv" "$tmp/keep/groundtrack-v7.csv" && cmp -s "$tmp/v7-summary.csv" "$tmp/keep/groundtrack-v7-summary.csv" &&
    ! cmp -s "$tmp/v7.csv" "$tmp/keep/groundtrack-v7-edited.csv" &&
    t_ok "runs with an edit or another method leave the plain variant's files as they were" ||
    t_not_ok "runs with an edit or another method leave the plain variant's files as they were"
grep -q "^e,0.05," "$tmp/keep/groundtrack-v7-params.csv" && grep -q "^e,0.2," "$tmp/keep/groundtrack-v7-edited-params.csv" &&
    grep -q "^trajlab:method,book," "$tmp/keep/groundtrack-v7-book-edited-params.csv" &&
    t_ok "each export records the values and the method it was made from" ||
    t_not_ok "each export records the values and the method it was made from"
LC_ALL=C grep -aq "trajlab:method.book" "$tmp/keep/groundtrack-v7-book-edited-map.png" &&
    LC_ALL=C grep -aq "trajlab:method.accurate" "$tmp/keep/groundtrack-v7-map.png" &&
    t_ok "the PNG's metadata names the method" || t_not_ok "the PNG's metadata names the method"
# the summary CSV: name,label,value,unit in the shown unit; checked against
# the conic of variant 7 (p = 25000 km, e = 0.05): r_p = p/(1+e), T = 2 pi sqrt(a^3/mu)
sum="$tmp/keep/groundtrack-v7-summary.csv"
head -n 1 "$sum" | grep -q '^name,label,value,unit$' &&
    awk -F, '$1 == "rp" { ok = ($4 == "km" && ($3 - 25000 / 1.05)^2 < 1e-10) } END { exit !ok }' "$sum" &&
    awk -F, '$1 == "T_h" { a = 25000 / (1 - 0.05^2); T = 2 * 3.141592653589793 * sqrt(a^3 / 398600.4418) / 3600;
        ok = ($4 == "h" && (($3 - T) / T)^2 < 1e-12) } END { exit !ok }' "$sum" &&
    t_ok "the summary CSV has r_p and T in km and h, as the conic gives them" ||
    t_not_ok "the summary CSV has r_p and T in km and h, as the conic gives them" "$(cat "$sum")"
run "$tl" run groundtrack --variant 7
[ "$(($(wc -l <"$sum") - 1))" -eq "$(grep -c '^  ' "$tmp/out")" ] && t_ok "the summary CSV has a row for every summary line" ||
    t_not_ok "the summary CSV has a row for every summary line"

# every series and the iteration history: files and --json --series
run "$tl" run ascent --out "$tmp/asc" --json --series
[ "$st" -eq 0 ] && [ -s "$tmp/asc/ascent-v1.csv" ] && [ -s "$tmp/asc/ascent-v1-losses.csv" ] &&
    [ -s "$tmp/asc/ascent-v1-history.csv" ] && [ -s "$tmp/asc/ascent-v1-summary.csv" ] &&
    t_ok "the ascent's export has its losses table, its targeting history and its summary" ||
    t_not_ok "the ascent's export has its losses table, its targeting history and its summary" "$(ls "$tmp/asc")"
t_check "--json --series has every series with its columns and units" grep -q '"series": \[{"name": "[a-z]*", "label": [^,]*, "columns": \[{"name": "[^"]*", "unit": "[^"]*"}' "$tmp/out"
t_check "--json --series has the ascent's losses" grep -q '{"name": "losses", ' "$tmp/out"
t_check "--json --series has the iteration history" grep -q '"history": {"name": ' "$tmp/out"
rows=$(grep -o '{"name": "losses", .*' "$tmp/out" | sed 's/\]}.*//' | grep -o '\], \[' | wc -l)
[ "$((rows + 1))" -eq "$(($(wc -l <"$tmp/asc/ascent-v1-losses.csv") - 1))" ] &&
    t_ok "--json --series has as many loss rows as the CSV" ||
    t_not_ok "--json --series has as many loss rows as the CSV" "json $((rows + 1)), csv $(wc -l <"$tmp/asc/ascent-v1-losses.csv")"
run "$tl" run groundtrack --variant 7 --json --series
t_check "a run without iterations has a null history" grep -q '"history": null' "$tmp/out"

# output errors: an unwritable directory, a full standard output
expect 1 "cannot create the directory" "an impossible --out directory fails with exit 1" \
    "$tl" run groundtrack --out /proc/nonexistent/dir
if [ -w /dev/full ]; then
    "$tl" list >/dev/full 2>"$tmp/err"; st=$?
    [ "$st" -ne 0 ] && grep -q "write error" "$tmp/err" && t_ok "list > /dev/full fails" || t_not_ok "list > /dev/full fails" "status $st"
fi
# Russian: the same run said in the book's language, with the same numbers;
# --json stays the same machine interface in every language
export TRAJLAB_LOCALEDIR="$top_builddir/po"
# Cyrillic in UTF-8: a lead byte 0xD0 or 0xD1 (no locale's ranges needed)
cyr_re=$(printf '[\320\321]')
cyr() { LC_ALL=C grep -q "$cyr_re" "$1"; }
no_cyr_lines() { LC_ALL=C grep -v '^$' | LC_ALL=C grep -vc "$cyr_re"; }
nums() { grep -o '[-0-9][0-9.e+-]*' "$1" | grep '[0-9]'; }
run "$tl" --lang ru run groundtrack --set e=1.5
[ "$st" -eq 2 ] && cyr "$tmp/err" && grep -q "e = 1\.5 .*0 <= e < 1" "$tmp/err" &&
    t_ok "--lang ru: an out-of-range value is refused in Russian, with the value and the range" ||
    t_not_ok "--lang ru: an out-of-range value is refused in Russian, with the value and the range" \
        "status $st" "$(cat "$tmp/err")"
run "$tl" --lang ru run groundtrack --set i=200
grep -q "180 град" "$tmp/err" && t_ok "--lang ru: the range has its unit in Russian" ||
    t_not_ok "--lang ru: the range has its unit in Russian" "$(cat "$tmp/err")"
run "$tl" --lang ru run groundtrack --set i=x
[ "$st" -eq 2 ] && cyr "$tmp/err" && grep -q '«x»\|"x"' "$tmp/err" &&
    t_ok "--lang ru: a value that is not a number is refused in Russian" ||
    t_not_ok "--lang ru: a value that is not a number is refused in Russian" "$(cat "$tmp/err")"
# a message with a clause of its own (the advice) is said whole, in both
# languages: deorbit's dv = 0 from its circular 300 km orbit names the
# smallest retro dv that reaches the 120 km boundary, V_c(300) minus the
# apogee speed of the 120 x 300 km ellipse (vis-viva; mu = 3.986e14)
need=$(awk 'BEGIN { mu = 3.986e14; ra = 6671e3; rp = 6491e3;
    printf "%.1f", sqrt(mu / ra) - sqrt(mu * (2 / ra - 2 / (ra + rp))) }')
run "$tl" run deorbit --set dv=0
got=$(grep -o "the smallest dv that reaches it at this chi is [0-9.]*" "$tmp/err" | grep -o "[0-9.]*$")
[ "$st" -eq 1 ] && grep -q "above h_atm = 120 km; the smallest dv" "$tmp/err" &&
    awk -v a="$got" -v b="$need" 'BEGIN { exit !(a != "" && a - b < 0.05 && b - a < 0.05) }' &&
    t_ok "deorbit dv=0: the message names the smallest dv that reaches the atmosphere" ||
    t_not_ok "deorbit dv=0: the message names the smallest dv that reaches the atmosphere" "status $st, wanted $need m/s" "$(cat "$tmp/err")"
run "$tl" --lang ru run deorbit --set dv=0
[ "$st" -eq 1 ] && grep -q "120 км; наименьший импульс, достигающий её при этом χ, равен $got" "$tmp/err" &&
    t_ok "--lang ru: deorbit dv=0 says the whole message in Russian" ||
    t_not_ok "--lang ru: deorbit dv=0 says the whole message in Russian" "status $st" "$(cat "$tmp/err")"
# a successful run's note (how the targeting converged) is printed, and said
# in Russian with its arguments
run "$tl" run ascent
grep -q "^note: converged (Newton): Δh = " "$tmp/out" && t_ok "run prints a successful run's note" ||
    t_not_ok "run prints a successful run's note" "$(cat "$tmp/out")"
run "$tl" --lang ru run ascent
grep -q "^примечание: сошёлся (метод Ньютона): Δh = .* м, " "$tmp/out" &&
    t_ok "--lang ru: the note is said in Russian" || t_not_ok "--lang ru: the note is said in Russian" "$(grep примеч "$tmp/out")"
run "$tl" run groundtrack --variant 7
cp "$tmp/out" "$tmp/en"
run "$tl" --lang ru run groundtrack --variant 7
cp "$tmp/out" "$tmp/ru"
if [ "$st" -eq 0 ] && grep -q "Расчет трассы" "$tmp/ru" && [ "$(grep -c . "$tmp/ru")" -eq "$(grep -c . "$tmp/en")" ] &&
    [ "$(sed 1,2d "$tmp/ru" | no_cyr_lines)" -eq 0 ]; then
    t_ok "--lang ru: the summary has the book's title and a Russian label on every line"
else
    t_not_ok "--lang ru: the summary has the book's title and a Russian label on every line" "$(cat "$tmp/ru")"
fi
nums "$tmp/en" >"$tmp/en.n"; nums "$tmp/ru" >"$tmp/ru.n"
cmp -s "$tmp/en.n" "$tmp/ru.n" && t_ok "--lang ru: the summary has the same numbers as in English" ||
    t_not_ok "--lang ru: the summary has the same numbers as in English" "$(diff "$tmp/en.n" "$tmp/ru.n")"
run "$tl" run entry --variant 3 --json
no_cpu "$tmp/out" >"$tmp/en.json"
run "$tl" --lang ru run entry --variant 3 --json
no_cpu "$tmp/out" | cmp -s "$tmp/en.json" - && t_ok "--lang ru: --json is the same as in English" ||
    t_not_ok "--lang ru: --json is the same as in English"
run "$tl" --lang ru show entry --variant 3
[ "$st" -eq 0 ] && [ "$(sed 1,4d "$tmp/out" | no_cyr_lines)" -eq 0 ] &&
    t_ok "--lang ru: show labels every parameter in Russian" ||
    t_not_ok "--lang ru: show labels every parameter in Russian" "$(cat "$tmp/out")"
# the help in Russian lists the same options as in English
opts() { grep -o -- '-[a-zA-Z], --[a-z]*\|--lang' "$1" | sort -u; }
for c in "" run assign key check; do
    run "$tl" $c --help
    opts "$tmp/out" >"$tmp/o.en"
    run "$tl" --lang ru $c --help
    opts "$tmp/out" >"$tmp/o.ru"
    if [ "$st" -eq 0 ] && cyr "$tmp/out" && [ -s "$tmp/o.en" ] && cmp -s "$tmp/o.en" "$tmp/o.ru"; then
        t_ok "--lang ru: '$c --help' is Russian with every option of the English"
    else
        t_not_ok "--lang ru: '$c --help' is Russian with every option of the English" "$(diff "$tmp/o.en" "$tmp/o.ru")"
    fi
done
unset TRAJLAB_LOCALEDIR
run "$tl"
[ "$st" -eq 0 ] && t_ok "trajlab with no arguments does not fail" || t_not_ok "trajlab with no arguments does not fail" "status $st"
t_done
