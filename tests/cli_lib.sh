# trajlab CLI tests: the program, a temporary directory removed at the
# exit, and run / expect. Source it after tap.sh.
tl="$top_builddir/trajlab"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# run COMMAND...: its stdout in $tmp/out, stderr in $tmp/err, status in $st
run() { "$@" >"$tmp/out" 2>"$tmp/err"; st=$?; }
# expect STATUS PATTERN DESCRIPTION COMMAND...: exits STATUS, says PATTERN on stderr
expect() {
    want=$1 pat=$2 d=$3; shift 3
    run "$@"
    if [ "$st" -eq "$want" ] && grep -q -- "$pat" "$tmp/err"; then t_ok "$d"
    else t_not_ok "$d" "status $st (wanted $want), stderr: $(cat "$tmp/err")"; fi
}
