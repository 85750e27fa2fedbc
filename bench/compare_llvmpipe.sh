#!/usr/bin/env bash
# tessera against Mesa's llvmpipe, scene by scene, with the same thread count on both sides.
# For each scene (bench/spheres_*.json and the gallery, all at 1920x1080) and each thread count T:
#   tessera:  tessera bench SCENE --threads T            (median frame time)
#   llvmpipe: LP_NUM_THREADS=T tessera_reference SCENE --bench N (vertices from buffer objects
#             made once, --bench's default), once with glibc's default malloc and once with
#             GLIBC_TUNABLES that keep freed memory (llvmpipe loses to page faults when glibc
#             hands its per-frame memory back); the faster of the two is quoted.
# bench/run_all.sh is issue 11's version: the two programs alternated, best of several medians.
# Prints a Markdown table: median ms of each, and the ratio tessera / llvmpipe (< 1: tessera is
# faster). Scenes the reference refuses (per-pixel shading, lighting models past Phong's:
# tests/reference/reference.h) get no llvmpipe figure; the reasons follow the table.
# Anti-aliased scenes (bench/*_aa.json) run with tessera's A-buffer against llvmpipe's 4x MSAA
# (its best); every other scene runs without anti-aliasing on both sides. llvmpipe blends
# transparent surfaces in submission order, as an OpenGL application without sorting would
# (tessera_reference --transparency submission); tessera resolves them in depth order.
#
# Usage: bench/compare_llvmpipe.sh [build-dir]     (default: build)
# Environment: FRAMES (default 10), WARMUP (default 2), THREADS (default "1 2"),
#              SCENES (default: the sphere files and the gallery), WIDTH/HEIGHT (1920/1080).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tessera=$build/tessera
reference=$build/tests/reference/tessera_reference
for exe in "$tessera" "$reference"; do
  if [ ! -x "$exe" ]; then
    echo "compare_llvmpipe: $exe not found (build first; OSMesa needed)" >&2
    exit 2
  fi
done
frames=${FRAMES:-10}
warmup=${WARMUP:-2}
threads=${THREADS:-"1 2"}
width=${WIDTH:-1920}
height=${HEIGHT:-1080}
tunables="glibc.malloc.trim_threshold=2147483647:glibc.malloc.mmap_threshold=1073741824"
tunables+=":glibc.malloc.top_pad=268435456"
if [ -n "${SCENES:-}" ]; then
  read -r -a scenes <<< "$SCENES"
else
  scenes=(bench/spheres_10k.json bench/spheres_100k.json bench/spheres_1m.json
          bench/spheres_10k_aa.json bench/spheres_100k_aa.json bench/spheres_1m_aa.json
          bench/textured.json bench/transparent.json)
  # The gallery's scene names, from the PNGs `tessera render` writes for it (tiny, so it is quick).
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  "$tessera" render -o "$tmp" --width 8 --height 8 > /dev/null
  for png in "$tmp"/*.png; do scenes+=("gallery:$(basename "$png" .png)"); done
fi

# Per scene: the options of each side. The gallery turns on anti-aliasing; outside the *_aa
# scenes both sides draw one sample a pixel.
ours_opts() { case "$1" in *_aa.json) ;; *) echo "--antialias none" ;; esac; }
theirs_opts() {
  echo -n "--transparency submission "
  case "$1" in *_aa.json) echo "--msaa 4" ;; *) echo "--antialias none" ;; esac
}

# The median from a "median frame X ms" line.
median() { sed -n 's/^median frame \([0-9.]*\) ms.*/\1/p'; }

echo "tessera: $("$tessera" --version); llvmpipe: $(LP_NUM_THREADS=1 "$reference" bench/spheres_10k.json \
  --bench 1 --warmup 0 --width 64 --height 64 | sed -n '1s/.*warm-up, //p')"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')
echo "${width}x${height}, median of $frames frames after $warmup warm-up; $(nproc) cores: $cpu"
echo
echo -n "| scene | triangles | threads | tessera (ms) | llvmpipe (ms) "
echo "| llvmpipe, tuned malloc (ms) | tessera / llvmpipe |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  for t in $threads; do
    read -r -a ours_args <<< "$(ours_opts "$scene")"
    read -r -a theirs_args <<< "$(theirs_opts "$scene")"
    out=$("$tessera" bench "$scene" --threads "$t" --frames "$frames" --warmup "$warmup" \
          --width "$width" --height "$height" "${ours_args[@]}")
    ours=$(median <<< "$out")
    tris=$(sed -n '1s/.*, \([0-9]*\) triangles.*/\1/p' <<< "$out")
    if plain=$(LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" --warmup "$warmup" \
                 --width "$width" --height "$height" "${theirs_args[@]}" 2> /dev/null | median) &&
       [ -n "$plain" ]; then
      tuned=$(GLIBC_TUNABLES=$tunables LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" \
                --warmup "$warmup" --width "$width" --height "$height" "${theirs_args[@]}" | median)
      best=$(awk -v a="$plain" -v b="$tuned" 'BEGIN { print (a < b) ? a : b }')
      ratio=$(awk -v a="$ours" -v b="$best" 'BEGIN { printf "%.2f", a / b }')
      plain_cell=$plain tuned_cell=$tuned
      # The faster llvmpipe figure, the one the ratio uses, in bold.
      if awk -v a="$plain" -v b="$tuned" 'BEGIN { exit !(a < b) }'; then
        plain_cell="**$plain**"
      else
        tuned_cell="**$tuned**"
      fi
    else
      plain_cell="n/a (see below)" tuned_cell="n/a" ratio="n/a"
    fi
    echo "| ${scene#bench/} | $tris | $t | $ours | $plain_cell | $tuned_cell | $ratio |"
  done
done
echo
for scene in "${scenes[@]}"; do
  read -r -a theirs_args <<< "$(theirs_opts "$scene")"
  why=$(LP_NUM_THREADS=1 "$reference" "$scene" --bench 1 --warmup 0 --width 64 --height 64 \
        "${theirs_args[@]}" 2>&1 > /dev/null) ||
    echo "- ${scene#bench/}: ${why#tessera_reference: error: reference: }"
done
