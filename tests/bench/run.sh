#!/bin/sh
# run.sh - `make bench`: the machine, the driver's figures and the NumPy
# reference, in one run whose output docs/performance.md quotes.
#
#   sh tests/bench/run.sh DRIVER [CLI]
#
# DRIVER is build/bench/bench; CLI (examples/cagefree) is measured by the
# memory figure when it runs. The whole output is also kept in
# build/bench/bench.txt. NumPy and SciPy come from Debian's python3-numpy
# and python3-scipy for /usr/bin/python3: as root they are installed when
# missing (as tests/deps.sh does); otherwise the reference row is skipped
# with a message. Goals not met are reported, not failed: the run fails
# only when a figure cannot be produced or a check in it fails.
set -u

driver=$1
cli=${2:-}
out=build/bench
repeats=${BENCH_REPEATS:-7}
python=/usr/bin/python3
mkdir -p "$out"

machine() {
    echo "== MACHINE"
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "nproc: $(nproc)"
    echo "cpu: $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -n 1)"
    echo "compiler: $(${CC:-cc} --version | head -n 1)"
    echo "library flags: ${LIB_FLAGS:-see the Makefile (-O2 -g)}"
    echo "load average at start: $(cut -d ' ' -f 1-3 /proc/loadavg)"
}

# 0 when /usr/bin/python3 has numpy and scipy, installing them as root.
python_deps() {
    check="import numpy, scipy"
    "$python" -c "$check" 2>/dev/null && return 0
    if [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null 2>&1; then
        echo "reference skipped: $python lacks numpy or scipy;" \
            "as root: apt-get install python3-numpy python3-scipy"
        return 1
    fi
    echo "installing python3-numpy python3-scipy"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get update && apt-get install -y python3-numpy python3-scipy; } >"$out/apt.log" 2>&1
    "$python" -c "$check" 2>/dev/null || { echo "reference skipped: install failed" \
        "($out/apt.log)"; return 1; }
}

run_all() {
    status=0
    machine
    set -- --repeats "$repeats" --dir "$out"
    [ -n "$cli" ] && set -- "$@" --cli "$cli"
    "$driver" "$@" || status=1
    if command -v gnuplot >/dev/null 2>&1 && [ -f "$out/work_precision.csv" ]; then
        gnuplot -e "dir='$out'" tests/bench/work_precision.gp &&
            echo "work-precision diagrams: $out/work_precision.png"
    fi
    if python_deps; then
        "$python" tests/bench/reference.py --repeats "$repeats" || status=1
    fi
    echo
    echo "load average at the end: $(cut -d ' ' -f 1-3 /proc/loadavg)"
    return $status
}

# The output is collected in a part file that becomes bench.txt once
# complete; the goals are gathered from it at the end.
part=$out/bench.txt.part
{ run_all; echo $? >"$out/status"; } 2>&1 | tee "$part"
{ echo; echo "== GOALS"; sed -n 's/^goal: //p' "$part"; } | tee -a "$part"
mv "$part" "$out/bench.txt"
exit "$(cat "$out/status")"
