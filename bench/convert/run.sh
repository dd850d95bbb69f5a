#!/usr/bin/env bash
# bench/convert/run.sh — the speed requirement of gimbal-convert --batch: at
# least 20 times faster than a per-line Python script doing the same
# conversions with json and scipy's Rotation (scipy_convert.py).
#
# Builds gimbal-convert in Release (build-rel/ unless GIMBAL_BENCH_BUILD says
# otherwise), writes N mixed input lines (make_input.py, default 100000),
# times both tools on them in this one run (the fastest of 5 runs of ours and
# of 2 of the baseline), prints seconds, lines/s and the ratio, then checks that the two
# outputs agree (compare.py). Exits 1, saying so on its last line, when the
# 20x target is not met or the outputs disagree. Wall-clock ratio is the requirement; the CPU
# (user + sys) ratio is printed too, because other work on a shared machine
# slows both tools' wall clock unevenly.
#
# Usage: bench/convert/run.sh [N]
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
lines=${1:-100000}
build=${GIMBAL_BENCH_BUILD:-$root/build-rel}
# Debian's python has scipy 1.10.1; a pyenv python3 earlier on PATH may not.
python=/usr/bin/python3

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DGIMBAL_BUILD_TESTS=OFF -DGIMBAL_BUILD_BENCH=OFF > /dev/null
cmake --build "$build" --target gimbal-convert -j "$(nproc)" > /dev/null
tool="$build/src/cli/gimbal-convert"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" "$here/make_input.py" "$lines" > "$work/input.jsonl"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

# Prints "real user+sys" in seconds for one run of "$@" on the input.
measure() {
  local output=$1 status=0
  shift
  local TIMEFORMAT='%R %U %S'
  { time "$@" < "$work/input.jsonl" > "$output" 2> "$work/stderr" || status=$?; } 2> "$work/time"
  if [ "$status" -ne 0 ]; then
    echo "run.sh: $* failed with status $status:" >&2
    head -5 "$work/stderr" >&2
    exit 1
  fi
  awk '{ printf "%s %.3f\n", $1, $2 + $3 }' "$work/time"
}

# The fastest of several runs of each tool: on a shared machine the minimum
# is the run least slowed by others.
fastest() {
  local runs=$1 output=$2 best_real="" best_cpu="" real cpu
  shift 2
  for _ in $(seq "$runs"); do
    read -r real cpu < <(measure "$output" "$@")
    if [ -z "$best_real" ] || awk -v a="$real" -v b="$best_real" 'BEGIN { exit !(a < b) }'; then
      best_real=$real
      best_cpu=$cpu
    fi
  done
  echo "$best_real $best_cpu"
}

read -r best_real best_cpu < <(fastest 5 "$work/ours.jsonl" "$tool" --batch)
read -r scipy_real scipy_cpu < <(fastest 2 "$work/scipy.jsonl" "$python" "$here/scipy_convert.py")
# measure() reports a failed run and prints nothing from its subshell.
if [ -z "${best_real:-}" ] || [ -z "${scipy_real:-}" ]; then exit 1; fi

cpu_model=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
echo "gimbal-convert --batch vs scipy_convert.py, $lines mixed lines"
echo "machine: $(nproc) cores, $cpu_model; load average before: $load_before"
awk -v n="$lines" -v ours="$best_real" -v ours_cpu="$best_cpu" -v py="$scipy_real" -v py_cpu="$scipy_cpu" 'BEGIN {
  printf "  %-28s %8.3f s wall %10.0f lines/s   %8.3f s cpu\n", "gimbal-convert (best of 5)", ours, n / ours, ours_cpu
  printf "  %-28s %8.3f s wall %10.0f lines/s   %8.3f s cpu\n", "scipy 1.10.1 (best of 2)", py, n / py, py_cpu
  printf "  ratio: %.1fx wall, %.1fx cpu (required: 20x wall): %s\n", py / ours, py_cpu / ours_cpu, (py / ours >= 20 ? "met" : "NOT MET")
}'
met=$(awk -v ours="$best_real" -v py="$scipy_real" 'BEGIN { print (py / ours >= 20) ? 1 : 0 }')
status=0
echo "agreement:"
"$python" "$here/compare.py" "$work/ours.jsonl" "$work/scipy.jsonl" || status=1
if [ "$met" != 1 ]; then
  echo "FAILED: the 20x target is not met"
  exit 1
fi
if [ "$status" != 0 ]; then exit 1; fi
echo "passed: 20x met and every line agrees"
