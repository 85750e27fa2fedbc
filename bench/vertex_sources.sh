#!/usr/bin/env bash
# llvmpipe's three vertex sources against each other (tessera_reference --vertices client | vbo |
# list), per bench scene, interleaved round by round so that the machine's drift hits all three;
# prints the best median of ROUNDS for each as a Markdown table. It decides the --bench default.
# Usage: bench/vertex_sources.sh [build-dir]   (default build/release)
# Environment: FRAMES (10), WARMUP (2), ROUNDS (3), THREADS ("1 2"), SCENES (the bench scenes),
#              WIDTH/HEIGHT (1920/1080).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
reference=$build/tests/reference/tessera_reference
[ -x "$reference" ] || { echo "vertex_sources: $reference not found (OSMesa needed)" >&2; exit 2; }
frames=${FRAMES:-10} warmup=${WARMUP:-2} rounds=${ROUNDS:-3} threads=${THREADS:-"1 2"}
width=${WIDTH:-1920} height=${HEIGHT:-1080}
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
echo "llvmpipe, tuned malloc, ${width}x${height}, best of $rounds medians of $frames frames"
echo
echo "| scene | threads | client arrays (ms) | buffer objects (ms) | display lists (ms) | vbo / client | list / client |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  read -r -a args <<< "$(opts "$scene")"
  for t in $threads; do
    declare -A best=()
    for ((r = 0; r < rounds; r++)); do
      for v in client vbo list; do
        ms=$(GLIBC_TUNABLES=$tunables LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" \
               --warmup "$warmup" --width "$width" --height "$height" --vertices "$v" "${args[@]}" |
             sed -n 's/^median frame \([0-9.]*\) ms.*/\1/p')
        best[$v]=$(min "${best[$v]:-}" "$ms")
      done
    done
    awk -v s="${scene#bench/}" -v t="$t" -v c="${best[client]}" -v b="${best[vbo]}" \
        -v l="${best[list]}" 'BEGIN { printf "| %s | %s | %.1f | %.1f | %.1f | %.2f | %.2f |\n",
                                       s, t, c, b, l, b / c, l / c }'
    unset best
  done
done
