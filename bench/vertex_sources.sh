#!/usr/bin/env bash
# llvmpipe's three vertex sources against each other (tessera_reference --vertices client | vbo |
# list), per bench scene: one process a round drawing from the three frame by frame in turn
# (--vertices all), so that the machine's drift hits all three alike; prints the best median of
# ROUNDS for each as a Markdown table. It decides the --bench default.
# METRIC=cpu measures CPU time a frame instead of wall time (user + system of the whole process,
# from /usr/bin/time, over FRAMES + EXTRA frames less over FRAMES frames): steadier than wall time
# while other work shares the cores, though it does not see time llvmpipe's threads spend waiting.
# Usage: bench/vertex_sources.sh [build-dir]   (default build/release)
# Environment: FRAMES (10), WARMUP (2), ROUNDS (3), THREADS ("1 2"), SCENES (the bench scenes),
#              WIDTH/HEIGHT (1920/1080), METRIC (wall | cpu), EXTRA (60, for cpu).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
reference=$build/tests/reference/tessera_reference
[ -x "$reference" ] || { echo "vertex_sources: $reference not found (OSMesa needed)" >&2; exit 2; }
frames=${FRAMES:-10} warmup=${WARMUP:-2} rounds=${ROUNDS:-3} threads=${THREADS:-"1 2"}
width=${WIDTH:-1920} height=${HEIGHT:-1080} metric=${METRIC:-wall} extra=${EXTRA:-60}
# glibc keeps freed memory (llvmpipe's per-frame allocations) instead of faulting it in again.
tunables="glibc.malloc.trim_threshold=2147483647:glibc.malloc.mmap_threshold=1073741824"
tunables+=":glibc.malloc.top_pad=268435456"
read -r -a scenes <<< "${SCENES:-bench/spheres_10k.json bench/spheres_100k.json bench/spheres_1m.json \
bench/spheres_10k_aa.json bench/spheres_100k_aa.json bench/spheres_1m_aa.json bench/textured.json \
bench/transparent.json}"
opts() {
  echo -n "--transparency submission "
  case "$1" in *_aa.json) echo "--msaa 4" ;; *) echo "--antialias none" ;; esac
}
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One figure: the median wall time of FRAMES frames, or the CPU milliseconds a frame.
measure() {  # scene threads source args...
  local scene=$1 t=$2 v=$3
  shift 3
  local run=(env GLIBC_TUNABLES="$tunables" LP_NUM_THREADS="$t" "$reference" "$scene" --warmup
             "$warmup" --width "$width" --height "$height" --vertices "$v" "$@")
  if [ "$metric" = wall ]; then
    "${run[@]}" --bench "$frames" | sed -n 's/^median frame \([0-9.]*\) ms.*/\1/p'
    return
  fi
  # CPU time: one process per source (a process's CPU time cannot be split by frame).
  /usr/bin/time -f "%U %S" -o "$tmp/short" "${run[@]}" --bench "$frames" > /dev/null
  /usr/bin/time -f "%U %S" -o "$tmp/long" "${run[@]}" --bench $((frames + extra)) > /dev/null
  awk -v e="$extra" '{ c[FILENAME] = $1 + $2 } END { printf "%.2f", (c[ARGV[2]] - c[ARGV[1]]) * 1000 / e }' \
    "$tmp/short" "$tmp/long"
}
what="medians of $frames frames (wall)"
[ "$metric" = cpu ] && what="CPU ms a frame ($extra frames' difference)"
echo "llvmpipe, tuned malloc, ${width}x${height}, best of $rounds $what"
echo
echo "| scene | threads | client arrays (ms) | buffer objects (ms) | display lists (ms) | vbo / client | list / client |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  read -r -a args <<< "$(opts "$scene")"
  for t in $threads; do
    declare -A best=()
    for ((r = 0; r < rounds; r++)); do
      if [ "$metric" = wall ]; then
        read -r -a three <<< "$(measure "$scene" "$t" all "${args[@]}" | tr '\n' ' ')"
        best[client]=$(min "${best[client]:-}" "${three[0]}")
        best[vbo]=$(min "${best[vbo]:-}" "${three[1]}")
        best[list]=$(min "${best[list]:-}" "${three[2]}")
        continue
      fi
      for v in client vbo list; do
        ms=$(measure "$scene" "$t" "$v" "${args[@]}")
        best[$v]=$(min "${best[$v]:-}" "$ms")
      done
    done
    awk -v s="${scene#bench/}" -v t="$t" -v c="${best[client]}" -v b="${best[vbo]}" \
        -v l="${best[list]}" 'BEGIN { printf "| %s | %s | %.1f | %.1f | %.1f | %.2f | %.2f |\n",
                                       s, t, c, b, l, b / c, l / c }'
    unset best
  done
done
