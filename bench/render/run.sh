#!/usr/bin/env bash
# bench/render/run.sh — the renderer's figures for docs/performance.md:
# whole-process time of one 1280×720 render to PNG, and gimbal-render --bench
# (which times a bare OSMesa clear-and-read-back of the same size in the same
# run) at 1280×720 and 1920×1080, for each anti-aliasing mode.
# Usage: bench/render/run.sh [FRAMES]   (default 200)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
frames="${1:-200}"
build="$root/build/bench-render"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGIMBAL_BUILD_TESTS=OFF -DGIMBAL_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target gimbal-render -j "$(nproc)" >/dev/null
render="$build/src/headless/gimbal-render"
scene="$root/assets/scenes/lock_xyz.json"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

echo "machine: $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
"$render" --gl-info | sed -n 's/^GL_RENDERER: /renderer: /p'
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

# Whole process: start, load scene and sword, render, write the PNG. Best of 5.
best=""
for _ in 1 2 3 4 5; do
  start=$(date +%s%N)
  "$render" "$scene" -o "$out/frame.png"
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
done
echo "one 1280x720 render to PNG, whole process, best of 5: ${best} ms"

for size in 1280x720 1920x1080; do
  for aa in edges fxaa none msaa; do
    for ui in "" "--ui"; do
      "$render" "$scene" --bench "$frames" --size "$size" --aa "$aa" $ui
    done
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
