#!/usr/bin/env bash
# The frame a CLI user waits for (issue 11): the first frame of a fresh process against a warm one,
# per bench scene, and the whole `tessera render` process against a minimal GL program drawing the
# same spheres through llvmpipe (bench/gl_spheres.cpp), PNG encoding included. Prints Markdown.
#   cold: `tessera render SCENE -o PNG --stats=json`, one fresh process per run; its frame_ms
#         (and the geometry / binning / raster split; minor page faults of the whole process)
#   warm: `tessera bench SCENE --json`: the median frame after warm-up frames, one Renderer
#   whole process: wall time of `tessera render bench/spheres_100k.json -o PNG` and of
#         `gl_spheres --stacks 14 -o PNG` (plain and tuned malloc), alternated, best and median;
#         and what PNG encoding costs by zlib level, filter and strategy (libpng's; tessera's own
#         encoder, and gl_spheres by default, use level 1, Paeth, run-length, in bands)
# Usage: bench/cold_frame.sh [build-dir]   (default build/release)
# Environment: RUNS (fresh processes per figure, 5), FRAMES (warm frames, 10), THREADS (2),
#              SCENES (default: the bench scenes), WHOLE (1: the whole-process table; 0: skip it).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tessera=$build/tessera
gl=$build/bench/gl_spheres
[ -x "$tessera" ] || { echo "cold_frame: $tessera not found (build first)" >&2; exit 2; }
runs=${RUNS:-5} frames=${FRAMES:-10} threads=${THREADS:-2} whole=${WHOLE:-1}
read -r -a scenes <<< "${SCENES:-bench/spheres_10k.json bench/spheres_100k.json bench/spheres_1m.json \
bench/spheres_10k_aa.json bench/spheres_100k_aa.json bench/spheres_1m_aa.json bench/textured.json \
bench/transparent.json}"
tunables="glibc.malloc.trim_threshold=2147483647:glibc.malloc.mmap_threshold=1073741824"
tunables+=":glibc.malloc.top_pad=268435456"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# A top-level number of tessera's stats JSON (two-space indent: the top level).
field() { sed -n "s/^  \"$1\": \\([-0-9.e+]*\\),\\{0,1\\}\$/\\1/p"; }
# The median and the minimum of numbers, one a line.
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
minimum() { sort -g | head -1; }
# Outside the *_aa scenes both programs draw one sample a pixel (as bench/compare_llvmpipe.sh).
aa_opts() { case "$1" in *_aa.json) ;; *) echo "--antialias none" ;; esac; }
now() { echo "${EPOCHREALTIME/[.,]/}"; }  # microseconds

echo "### Cold and warm frames ($(date -u +%F), commit $(git rev-parse --short HEAD), $threads threads)"
echo
echo "cold: median of $runs fresh \`tessera render\` processes; warm: median of $frames frames of \`tessera bench\`."
echo
echo "| scene | cold frame (ms) | cold geometry / binning / raster / rest (ms) | warm frame (ms) | warm geometry / binning / raster / rest (ms) | cold / warm | minor faults, cold process |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  read -r -a aa <<< "$(aa_opts "$scene")"
  : > "$tmp/cold"
  for ((r = 0; r < runs; r++)); do
    # /usr/bin/time appends the process's minor page faults to its own file.
    /usr/bin/time -f "%R" -o "$tmp/faults" "$tessera" render "$scene" -o "$tmp/cold.png" \
      --stats=json --threads "$threads" "${aa[@]}" > "$tmp/stats.json"
    echo "$(field frame_ms < "$tmp/stats.json") $(field geometry_ms < "$tmp/stats.json")" \
         "$(field bin_ms < "$tmp/stats.json") $(field raster_ms < "$tmp/stats.json")" \
         "$(tail -1 "$tmp/faults")" >> "$tmp/cold"
  done
  # The run with the median frame gives the split and the faults.
  cold_row=$(sort -g "$tmp/cold" | awk '{ v[NR] = $0 } END { print v[int((NR + 1) / 2)] }')
  "$tessera" bench "$scene" --frames "$frames" --warmup 2 --threads "$threads" "${aa[@]}" \
    --json > "$tmp/warm.json"
  warm="$(field frame_ms < "$tmp/warm.json") $(field geometry_ms < "$tmp/warm.json")"
  warm+=" $(field bin_ms < "$tmp/warm.json") $(field raster_ms < "$tmp/warm.json")"
  label=${scene#bench/}
  awk -v s="${label%.json}" -v c="$cold_row" -v w="$warm" 'BEGIN {
    split(c, a, " "); split(w, b, " ")
    printf "| %s | %.1f | %.1f / %.1f / %.1f / %.1f | %.1f | %.1f / %.1f / %.1f / %.1f | %.2f | %d |\n",
           s, a[1], a[2], a[3], a[4], a[1] - a[2] - a[3] - a[4], b[1], b[2], b[3], b[4],
           b[1] - b[2] - b[3] - b[4], a[1] / b[1], a[5] }'
done
echo
echo "(The frame's time is tessera's own \`frame_ms\`; rest: the part of it outside the three phases."
echo "What the frame does not cover of a process, loading the scene and writing the PNG, is in the"
echo "whole-process table.)"

[ "$whole" = 1 ] || exit 0
if [ ! -x "$gl" ]; then
  echo "cold_frame: $gl not found (built only where OSMesa is): no whole-process table" >&2
  exit 0
fi
echo
echo "### Whole process: spheres_100k to PNG, 1920x1080 ($runs runs each, alternated)"
echo
: > "$tmp/t" ; : > "$tmp/g" ; : > "$tmp/gt"
for ((r = 0; r < runs; r++)); do
  t0=$(now); "$tessera" render bench/spheres_100k.json -o "$tmp/tessera.png" > /dev/null; t1=$(now)
  echo $(((t1 - t0) / 1000)) >> "$tmp/t"
  t0=$(now); "$gl" --stacks 14 -o "$tmp/gl.png" > "$tmp/gl.txt"; t1=$(now)
  echo $(((t1 - t0) / 1000)) >> "$tmp/g"
  t0=$(now); GLIBC_TUNABLES=$tunables "$gl" --stacks 14 -o "$tmp/gl.png" > /dev/null; t1=$(now)
  echo $(((t1 - t0) / 1000)) >> "$tmp/gt"
done
size() { stat -c %s "$1"; }
echo "| program | best (ms) | median (ms) | PNG bytes |"
echo "|---|---:|---:|---:|"
echo "| tessera render (all cores) | $(minimum < "$tmp/t") | $(median < "$tmp/t") | $(size "$tmp/tessera.png") |"
echo "| gl_spheres, llvmpipe (all cores) | $(minimum < "$tmp/g") | $(median < "$tmp/g") | $(size "$tmp/gl.png") |"
echo "| gl_spheres, tuned malloc | $(minimum < "$tmp/gt") | $(median < "$tmp/gt") | $(size "$tmp/gl.png") |"
best_t=$(minimum < "$tmp/t")
best_g=$(cat "$tmp/g" "$tmp/gt" | minimum)
echo
awk -v t="$best_t" -v g="$best_g" 'BEGIN { printf "tessera / llvmpipe, whole process (best of each): %.2f\n", t / g }'
echo "gl_spheres' own split (last run): $(sed 's/^wrote [^:]*: //' "$tmp/gl.txt")"

# What the PNG costs of the whole process, by zlib level and row filter (libpng's, as tessera's
# write_png uses): the same 1080p image each time, the encoding's own milliseconds.
echo
echo "### PNG encoding of the spheres_100k image (gl_spheres, libpng; best of $runs)"
echo
echo "| zlib level | filter | zlib strategy | encode (ms) | bytes |"
echo "|---:|---|---|---:|---:|"
# tessera's (level 1, Paeth, run-length) first, then the alternatives it was chosen from.
for cfg in "1 paeth rle" "1 up rle" "1 up default" "1 sub default" "1 adaptive default" \
  "1 none default" "3 adaptive default" "3 none default" "6 adaptive default"; do
  read -r level filter strategy <<< "$cfg"
  flag=()
  [ "$strategy" = default ] && flag=(--png-zlib-default)
  : > "$tmp/p"
  for ((r = 0; r < runs; r++)); do
    "$gl" --stacks 14 --png-level "$level" --png-filter "$filter" "${flag[@]}" -o "$tmp/p.png" |
      sed -n 's/.*png \([0-9.]*\) ms.*/\1/p' >> "$tmp/p"
  done
  echo "| $level | $filter | $strategy | $(minimum < "$tmp/p") | $(size "$tmp/p.png") |"
done
