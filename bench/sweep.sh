#!/usr/bin/env bash
# The growth sweep of issue 11: the bench spheres grid from about 10k to 10M triangles at 1920x1080
# (S stacks chosen per size, bench/make_scenes.py --stacks), and one grid from 640x480 to
# 7680x4320; tessera (`tessera bench --json`) and llvmpipe (`tessera_reference --bench`, buffer
# objects, tuned malloc) on each. Writes the figures as CSV (time per triangle and per pixel
# follow from them) and prints them as Markdown; bench/plot_sweep.py draws the CSV.
# Usage: bench/sweep.sh [build-dir]   (default build/release)
# Environment: FRAMES (5), WARMUP (1), THREADS (2), STACKS (the triangle sweep's S values),
#              RES_STACKS (the resolution sweep's S, 14: 104,832 triangles), RESOLUTIONS
#              ("WxH ..."), LLVMPIPE (1; 0: tessera only), OUT (CSV, default docs/images/sweep.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tessera=$build/tessera
reference=$build/tests/reference/tessera_reference
[ -x "$tessera" ] || { echo "sweep: $tessera not found (build first)" >&2; exit 2; }
frames=${FRAMES:-5} warmup=${WARMUP:-1} threads=${THREADS:-2} llvmpipe=${LLVMPIPE:-1}
# 4 S (S - 1) triangles a sphere times 144: 11,520 / 32,256 / 104,832 / 317,952 / 991,872 /
# 3,027,456 / 9,960,192.
stacks=${STACKS:-"5 8 14 24 42 73 132"}
res_stacks=${RES_STACKS:-14}
resolutions=${RESOLUTIONS:-"640x480 1280x720 1920x1080 2560x1440 3840x2160 5120x2880 7680x4320"}
out=${OUT:-docs/images/sweep.csv}
if [ "$llvmpipe" = 1 ] && [ ! -x "$reference" ]; then
  echo "sweep: $reference not found (OSMesa needed): tessera only" >&2
  llvmpipe=0
fi
tunables="glibc.malloc.trim_threshold=2147483647:glibc.malloc.mmap_threshold=1073741824"
tunables+=":glibc.malloc.top_pad=268435456"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { sed -n "s/^  \"$1\": \\([-0-9.e+]*\\),\\{0,1\\}\$/\\1/p"; }

# One CSV row per program and point: sweep, program, stacks, triangles, width, height, frame_ms,
# geometry_ms, bin_ms, raster_ms (the last three tessera's only).
measure() {  # sweep stacks width height
  local scene=$tmp/spheres_$2.json
  [ -f "$scene" ] || python3 bench/make_scenes.py --stacks "$2" -o "$scene"
  # A point that fails (out of memory, say) is reported and left out; the sweep goes on.
  if ! "$tessera" bench "$scene" --frames "$frames" --warmup "$warmup" --threads "$threads" \
       --width "$3" --height "$4" --antialias none --json > "$tmp/s.json"; then
    echo "sweep: tessera failed at S = $2, $3x$4" >&2
    return
  fi
  echo "$1,tessera,$2,$(field triangles_in < "$tmp/s.json"),$3,$4,$(field frame_ms < "$tmp/s.json"),$(
    field geometry_ms < "$tmp/s.json"),$(field bin_ms < "$tmp/s.json"),$(field raster_ms < "$tmp/s.json")" >> "$out"
  if [ "$llvmpipe" = 1 ]; then
    local line ms tris
    if ! line=$(GLIBC_TUNABLES=$tunables LP_NUM_THREADS=$threads "$reference" "$scene" \
                  --bench "$frames" --warmup "$warmup" --width "$3" --height "$4" \
                  --antialias none --vertices vbo); then
      echo "sweep: llvmpipe failed at S = $2, $3x$4" >&2
      return
    fi
    ms=$(sed -n 's/^median frame \([0-9.]*\) ms.*/\1/p' <<< "$line")
    tris=$(sed -n '1s/.*, \([0-9]*\) triangles.*/\1/p' <<< "$line")
    echo "$1,llvmpipe,$2,$tris,$3,$4,$ms,,," >> "$out"
  fi
}

mkdir -p "$(dirname "$out")"
echo "sweep,program,stacks,triangles,width,height,frame_ms,geometry_ms,bin_ms,raster_ms" > "$out"
for s in $stacks; do measure triangles "$s" 1920 1080; done
for r in $resolutions; do measure pixels "$res_stacks" "${r%x*}" "${r#*x}"; done

echo "### Growth sweep ($(date -u +%F), commit $(git rev-parse --short HEAD), $threads threads," \
     "median of $frames frames; CSV: $out)"
echo
echo "| sweep | program | triangles | resolution | frame (ms) | ns / triangle | ns / pixel |"
echo "|---|---|---:|---|---:|---:|---:|"
tail -n +2 "$out" | awk -F, '{
  c = sprintf("%d", $4); while (c ~ /[0-9][0-9][0-9][0-9]/) sub(/[0-9][0-9][0-9]($|,)/, ",&", c)
  printf "| %s | %s | %s | %dx%d | %.1f | %.1f | %.2f |\n",
         $1, $2, c, $5, $6, $7, $7 * 1e6 / $4, $7 * 1e6 / ($5 * $6) }'
