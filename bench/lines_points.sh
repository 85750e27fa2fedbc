#!/usr/bin/env bash
# Lines and points against llvmpipe (issue 16): a point cloud and a field of random segments of
# every slope, made by bench/make_scenes.py into a temporary folder, drawn by `tessera bench` and
# by llvmpipe through the reference program (`tessera_reference --bench`, which draws lines and
# points from client arrays; docs/benchmarks.md measured client arrays level with buffer objects
# for these sizes), with glibc's default malloc and tuned, programs alternated round by round,
# the best of ROUNDS medians of FRAMES frames. Prints Markdown for docs/benchmarks.md.
# Usage: bench/lines_points.sh [build-dir]   (default build/release)
# Environment: ROUNDS (3), FRAMES (8), WARMUP (2), THREADS ("2"), POINTS ("100000 1000000"),
#              LINES ("10000 100000"), WIDTH/HEIGHT (1920x1080).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tessera=$build/tessera
reference=$build/tests/reference/tessera_reference
rounds=${ROUNDS:-3} frames=${FRAMES:-8} warmup=${WARMUP:-2} threads=${THREADS:-2}
width=${WIDTH:-1920} height=${HEIGHT:-1080}
tunables="glibc.malloc.trim_threshold=2147483647:glibc.malloc.mmap_threshold=1073741824"  # run_all.sh's
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sed -n 's/^median frame \([0-9.]*\) ms.*/\1/p'; }
lower() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }'; }

echo "### Lines and points, ${width}x${height}: best of $rounds medians of $frames frames, programs alternated"
echo
echo "Commit $(git rev-parse --short HEAD), $(date -u '+%F %H:%M') UTC, load average at the start $(cut -d' ' -f1-3 /proc/loadavg)."
echo
echo "| scene | primitives | pixels a side | threads | tessera (ms) | llvmpipe (ms) | llvmpipe, tuned malloc (ms) | tessera / llvmpipe |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
run() {  # kind count size
  local kind=$1 n=$2 size=$3 scene="$tmp/$1_$2_$3.json"
  /usr/bin/python3 bench/make_scenes.py "--$kind" "$n" --size "$size" --width "$width" \
    --height "$height" -o "$scene"
  for t in $threads; do
    local ours="" plain="" tuned="" ms
    for ((r = 0; r < rounds; r++)); do
      ms=$("$tessera" bench "$scene" --threads "$t" --frames "$frames" --warmup "$warmup" | median)
      ours=$(lower "$ours" "$ms")
      ms=$(LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" --warmup "$warmup" | median)
      plain=$(lower "$plain" "$ms")
      ms=$(GLIBC_TUNABLES=$tunables LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" \
             --warmup "$warmup" | median)
      tuned=$(lower "$tuned" "$ms")
    done
    local best
    best=$(lower "$plain" "$tuned")
    echo "| $kind | $n | $size | $t | $ours | $plain | $tuned | $(awk -v a="$ours" -v b="$best" 'BEGIN { printf "%.2f", a / b }') |"
  done
}
for n in ${POINTS:-100000 1000000}; do run points "$n" 2; done
for n in ${LINES:-10000 100000}; do run lines "$n" 1; done
echo
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
