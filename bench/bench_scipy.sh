#!/bin/sh
# The SciPy peer of `make bench`: bench/bench_peer (trajlab, in process)
# against bench/scipy_peer.py (SciPy) on every variant of the entry lab and
# of the ground track: the speed ratio and the same digits.
#   bench/bench_scipy.sh [BUILD_DIR]
# Needs python3 with SciPy: Debian's python3-scipy is installed when
# missing (as root or through sudo, as tools/bootstrap installs its
# packages); when it cannot be, one "skip:" line says why, exit 0.
set -u
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
TRAJLAB_DATA=${TRAJLAB_DATA:-$here/../share}
export TRAJLAB_DATA

has_scipy() { "$1" -c 'import scipy.integrate, scipy.optimize, numpy' 2>/dev/null; }
find_python() {
    # Debian's python3 first: python3-scipy installs into it
    for py in /usr/bin/python3 python3; do
        command -v "$py" >/dev/null 2>&1 && has_scipy "$py" && { echo "$py"; return 0; }
    done
    return 1
}

if ! py=$(find_python); then
    if [ "$(id -u)" -eq 0 ]; then as_root=""
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then as_root="sudo -n"
    else
        echo "skip: scipy peer: python3-scipy is missing and I am not root (no sudo): apt-get install python3-scipy"
        exit 0
    fi
    echo "bench_scipy: installing python3-scipy (Debian)"
    $as_root apt-get update -qq >/dev/null 2>&1
    DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -qq --no-install-recommends \
        python3-scipy >/dev/null 2>&1
    if ! py=$(find_python); then
        echo "skip: scipy peer: python3-scipy could not be installed (apt-get install python3-scipy failed)"
        exit 0
    fi
fi
echo "bench_scipy: $("$py" -c 'import sys, scipy, numpy; print("Python", sys.version.split()[0], "SciPy", scipy.__version__, "NumPy", numpy.__version__)')"

out=$(mktemp "${TMPDIR:-/tmp}/trajlab-peer-XXXXXX") || exit 1
trap 'rm -f "$out"' EXIT
if ! "$build/bench/bench_peer" >"$out"; then
    echo "bench_scipy: bench/bench_peer failed"
    exit 1
fi
"$py" "$here/scipy_peer.py" "$out"
