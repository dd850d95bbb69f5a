#!/bin/sh
# run-core.sh — builds and runs the rotation-core benchmark against GLM and
# prints the table of docs/performance.md ("Rotation core against GLM") and
# the cost of repairing drift (Gram–Schmidt against normalising a
# quaternion), then the accuracy near gimbal lock.
#
#   bench/run-core.sh                  Release build in build-bench/, 20 repetitions
#   REPS=40 CPU=1 bench/run-core.sh    more repetitions, pinned to CPU 1
#   BENCH_FILTER=Slerp bench/run-core.sh   only some benchmarks
#
# Figures are CPU time per operation: the fastest of REPS short repetitions
# (MIN_TIME seconds each), randomly interleaved so that a change of load hits
# ours and GLM alike; on a machine shared with other jobs, which only ever add
# time, the fastest repetition is the least disturbed estimate. The ratio of
# medians is printed beside it as a cross-check.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-"$root/build-bench"}
reps=${REPS:-20}
min_time=${MIN_TIME:-0.1}
json="$build/bench/core-results.json"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGIMBAL_BUILD_TESTS=OFF >/dev/null
# Only our targets: someone else's half-written code elsewhere must not stop us.
make -C "$build" -j2 gimbal_bench_core gimbal_lock_accuracy >/dev/null

pin=""
if [ -n "${CPU:-}" ] && command -v taskset >/dev/null; then pin="taskset -c $CPU"; fi

$pin "$build/bench/gimbal_bench_core" \
    --benchmark_repetitions="$reps" --benchmark_min_time="$min_time" \
    --benchmark_report_aggregates_only=true \
    --benchmark_enable_random_interleaving=true \
    --benchmark_out="$json" --benchmark_out_format=json \
    ${BENCH_FILTER:+--benchmark_filter="$BENCH_FILTER"} >/dev/null

status=0
python3 - "$json" "$reps" <<'PY' || status=1
import json, sys

with open(sys.argv[1]) as f:
    data = json.load(f)
def aggregate(kind):
    return {b["run_name"]: b["cpu_time"] for b in data["benchmarks"] if b.get("aggregate_name") == kind}

fastest, median, cv = aggregate("min"), aggregate("median"), aggregate("cv")
ctx = data["context"]
print(f"{ctx['host_name']}: {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
      f"load average {' '.join(f'{x:.1f}' for x in ctx.get('load_avg', []))}, "
      f"fastest of {sys.argv[2]} repetitions, CPU ns/op\n")

def ns(name):
    return f"{fastest[name]:.1f}" if name in fastest else "–"

# The issue's four pairs first (target: ours ≤ 1.5 × GLM double), then the others.
pairs = [("EulerToQuat", True), ("QuatToEuler", True), ("QuatToMatrix", True), ("Slerp", True),
         ("EulerToMatrix", False), ("MatrixToEuler", False), ("MatrixToQuat", False)]
print("| operation | ours double | GLM double | ours / GLM | (medians) | GLM float | target ≤ 1.5× |")
print("|---|---:|---:|---:|---:|---:|---|")
missed = []
for op, target in pairs:
    ours, glm = f"{op}/ours/double", f"{op}/glm/double"
    if ours not in fastest or glm not in fastest:
        if target:
            missed.append(f"{op} (not measured)")
        continue
    ratio = fastest[ours] / fastest[glm]
    verdict = ("met" if ratio <= 1.5 else "MISSED") if target else "(not a target pair)"
    if target and ratio > 1.5:
        missed.append(f"{op} ({ratio:.2f}x)")
    print(f"| {op} | {ns(ours)} | {ns(glm)} | {ratio:.2f} | {median[ours] / median[glm]:.2f} "
          f"| {ns(op + '/glm/float')} | {verdict} |")

seqs = {"XYZ": "Tait–Bryan, intrinsic", "xyz": "Tait–Bryan, extrinsic",
        "ZXZ": "proper, intrinsic", "zxz": "proper, extrinsic"}
if any(n.startswith("QuatToEulerSeq/") for n in fastest):
    print("\nOur quatToEuler by kind of sequence:\n")
    print("| sequence | kind | ns/op |")
    print("|---|---|---:|")
    for seq, kind in seqs.items():
        print(f"| {seq} | {kind} | {ns(f'QuatToEulerSeq/ours/{seq}')} |")

if any(n.startswith("Renormalise/") for n in fastest):
    print("\nRepairing drift, per call (docs/lecture.md, step 3):\n")
    print("| precision | Gram–Schmidt 3×3 | normalise quaternion | ratio |")
    print("|---|---:|---:|---:|")
    for precision in ("float", "double"):
        gs, q = f"Renormalise/gram-schmidt/{precision}", f"Renormalise/quat-normalize/{precision}"
        if gs in fastest and q in fastest:
            print(f"| {precision} | {ns(gs)} | {ns(q)} | {fastest[gs] / fastest[q]:.1f} |")

calls = sorted(n for n in fastest if n.startswith(("Libm/", "Harness/")))
if calls:
    print("\nlibm and harness, one call per operation:\n")
    print("| call | ns/op |")
    print("|---|---:|")
    for name in calls:
        print(f"| {name} | {ns(name)} |")

if cv:
    noisiest = max(cv, key=cv.get)
    print(f"\nLargest coefficient of variation over repetitions: {100 * cv[noisiest]:.0f}% ({noisiest})")
if missed:
    print("\nover 1.5x of GLM double: " + ", ".join(missed))
    sys.exit(1)
PY

echo
"$build/bench/gimbal_lock_accuracy"
# The verdict is the last line.
if [ "$status" != 0 ]; then
  echo "FAILED: a target pair is over 1.5x of GLM double (see the table)"
  exit 1
fi
echo "passed: every target pair within 1.5x of GLM double"
