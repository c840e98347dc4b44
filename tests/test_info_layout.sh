#!/bin/sh
# issue 14: `trajlab list` in the book's order, and the columns of `list`
# and `show` line up whatever the width of an id, a value or a unit
# ("kJ/kg", "кг/м³"). The truth: the section numbers the list prints
# (sorted numerically, chapter then section), and each problem's own
# parameters (show --json: names, values and units), against which the
# column where each label starts is found on every line of `show`.
. "$top_srcdir/tests/tap.sh"
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t in python3 gettext; do
    command -v $t >/dev/null 2>&1 || { echo "1..0 # SKIP $t is not installed"; exit 0; }
done

"$tl" list >"$tmp/list"
# the first number of each section ("1.1-1.2" -> 1.1): in order
awk '{ s = $2; sub(/-.*/, "", s); print s }' "$tmp/list" >"$tmp/sections"
if LC_ALL=C sort -t. -k1,1n -k2,2n -c "$tmp/sections" 2>"$tmp/err"; then
    t_ok "list orders the problems by section"
else
    t_not_ok "list orders the problems by section" "$(cat "$tmp/err")"
fi
if awk '{ i = index($0, $2); if (NR > 1 && i != c) exit 1; c = i }' "$tmp/list"; then
    t_ok "list: the section column starts at one place on every line"
else
    t_not_ok "list: the section column starts at one place on every line" "$(cat "$tmp/list")"
fi

# show ID in a language: every parameter line's label starts in one column
for lang in en ru; do
    bad=""
    for id in $(awk '{ print $1 }' "$tmp/list"); do
        "$tl" --lang $lang show "$id" >"$tmp/show" && "$tl" --lang $lang show "$id" --json >"$tmp/json" ||
            { bad="$bad $id(failed)"; continue; }
        python3 - "$tmp/show" "$tmp/json" $lang <<'PY' || bad="$bad $id"
import json, os, subprocess, sys
def shown_unit(u):
    """The unit as the language shows it (the build tree's catalogue)."""
    if sys.argv[3] != "ru" or not u:
        return u
    env = dict(os.environ, TEXTDOMAINDIR=os.environ["top_builddir"] + "/po", LANGUAGE="ru",
               LC_ALL="C.UTF-8")
    return subprocess.run(["gettext", "-d", "trajlab", "--", u], env=env, capture_output=True,
                          text=True).stdout
text = open(sys.argv[1], encoding="utf-8").read().split("\n")
params = json.load(open(sys.argv[2], encoding="utf-8"))["parameters"]
cols = set()
for name, p in params.items():
    head = "  " + name + " "
    lines = [l for l in text if l.startswith(head)]
    if not lines:
        continue  # the end of an interval, shown with its start
    line = lines[0]
    rest = line[len(head):].lstrip(" ")
    at = len(line) - len(rest)
    value = rest.split(" ")[0]
    at += len(value)
    rest = rest[len(value):]
    unit = shown_unit(p.get("unit") or "")
    if unit:
        rest2 = rest.lstrip(" ")
        if not rest2.startswith(unit):
            print("# %s: the unit %s is not after the value: %s" % (name, unit, line))
            sys.exit(1)
        at += len(rest) - len(rest2) + len(unit)
        rest = rest2[len(unit):]
    at += len(rest) - len(rest.lstrip(" "))
    cols.add(at)
if len(cols) > 1:
    print("# labels start at columns %s" % sorted(cols))
    sys.exit(1)
PY
    done
    if [ -z "$bad" ]; then t_ok "show ($lang): the labels of every problem line up"
    else t_not_ok "show ($lang): the labels of every problem line up" "misaligned:$bad"; fi
done
t_done
