# trajlab shell tests: a tiny TAP producer. Source it, call t_ok/t_check,
# end with t_done.
t_n=0
t_failed=0
t_ok() { t_n=$((t_n + 1)); echo "ok $t_n - $1"; }
t_not_ok() {
    t_n=$((t_n + 1)); t_failed=$((t_failed + 1)); echo "not ok $t_n - $1"; shift
    for line in "$@"; do printf '# %s\n' "$line"; done
}
# t_check DESCRIPTION COMMAND...: passes when the command succeeds
t_check() { d=$1; shift; if "$@" >/dev/null 2>&1; then t_ok "$d"; else t_not_ok "$d" "failed: $*"; fi; }
t_done() { echo "1..$t_n"; [ "$t_failed" -eq 0 ]; }
