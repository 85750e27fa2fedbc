#!/usr/bin/env bash
# Issue 11's measurements in one command, printed as Markdown for docs/benchmarks.md: the
# comparison table (tessera against llvmpipe per bench scene, the two programs alternated round by
# round, best of ROUNDS medians), tessera's per-stage split, then cold frames
# (bench/cold_frame.sh), peak memory (bench/memory.sh) and the growth sweep (bench/sweep.sh,
# drawn by bench/plot_sweep.py into docs/images/sweep.png). Header: date, machine, commit, compilers.
# Usage: nice bench/run_all.sh [build-dir]   (default build/release; a Release build with OSMesa)
# Environment: ROUNDS (3), FRAMES (8), WARMUP (2), THREADS ("2"), WIDTH/HEIGHT (1920/1080),
#              SCENES (the bench scenes), PARTS ("table cold memory sweep": which sections),
#              VERTICES (llvmpipe's vertex source, vbo), and the sub-scripts' own (STACKS,
#              RESOLUTIONS, SIZES, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tessera=$build/tessera
reference=$build/tests/reference/tessera_reference
gl=$build/bench/gl_spheres
for exe in "$tessera" "$reference"; do
  [ -x "$exe" ] || { echo "run_all: $exe not found (build first; OSMesa needed)" >&2; exit 2; }
done
rounds=${ROUNDS:-3} frames=${FRAMES:-8} warmup=${WARMUP:-2} threads=${THREADS:-2}
width=${WIDTH:-1920} height=${HEIGHT:-1080} parts=${PARTS:-"table cold memory sweep"}
read -r -a scenes <<< "${SCENES:-bench/spheres_10k.json bench/spheres_100k.json bench/spheres_1m.json \
bench/spheres_10k_aa.json bench/spheres_100k_aa.json bench/spheres_1m_aa.json bench/textured.json \
bench/transparent.json}"
# glibc keeps the memory llvmpipe frees every frame instead of faulting it in again.
tunables="glibc.malloc.trim_threshold=2147483647:glibc.malloc.mmap_threshold=1073741824"
tunables+=":glibc.malloc.top_pad=268435456"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

field() { sed -n "s/^  \"$1\": \\([-0-9.e+]*\\),\\{0,1\\}\$/\\1/p"; }
stage() { sed -n "s/^    \"$1\": \\([-0-9.e+]*\\),\\{0,1\\}\$/\\1/p"; }
median() { sed -n 's/^median frame \([0-9.]*\) ms.*/\1/p'; }
lower() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }'; }
ours_opts() { case "$1" in *_aa.json) ;; *) echo "--antialias none" ;; esac; }
# llvmpipe: buffer objects made once (its best case, docs/benchmarks.md), transparent surfaces
# blended unsorted in submission order, 4x MSAA (its best) for the anti-aliased scenes.
theirs_opts() {
  echo -n "--vertices ${VERTICES:-vbo} --transparency submission "
  case "$1" in *_aa.json) echo "--msaa 4" ;; *) echo "--antialias none" ;; esac
}
# The stacks of the opaque sphere grids, which bench/gl_spheres draws too (one shared buffer
# object, 16-bit indices: the least an application could ask of llvmpipe); none for the others.
gl_stacks() {
  case "$1" in
    bench/spheres_10k.json) echo 5 ;; bench/spheres_100k.json) echo 14 ;;
    bench/spheres_1m.json) echo 42 ;; *) echo "" ;;
  esac
}
# tessera reports the SIMD target it dispatched to once it has one; until then the build is
# the x86-64 baseline.
simd_of() { sed -n 's/^  "simd_target": "\([^"]*\)",\{0,1\}$/\1/p' "$1" | grep . || echo "baseline (SSE2)"; }

compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")
dirty=$(git diff --quiet HEAD -- src include app 2> /dev/null || echo " (with uncommitted changes)")
llvmpipe=$(LP_NUM_THREADS=1 "$reference" bench/spheres_10k.json --bench 1 --warmup 0 --width 64 \
             --height 64 | sed -n '1s/.*vertices from [a-z]*, //p')
echo "## $(date -u '+%F %H:%M') UTC: tessera against llvmpipe (bench/run_all.sh)"
echo
echo "- Commit: $(git rev-parse --short HEAD)$dirty on $(git rev-parse --abbrev-ref HEAD)."
echo "- Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')," \
     "$(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo)," \
     "Debian $(cat /etc/debian_version), kernel $(uname -r)."
echo "- Build: $build_type, $("$compiler" --version | head -1); llvmpipe: $llvmpipe."
echo "- Load average at the start: $(cut -d' ' -f1-3 /proc/loadavg) (other work on the machine makes every figure noisy)."
echo

if [[ " $parts " == *" table "* ]]; then
  echo "### Frame times, ${width}x${height}: best of $rounds medians of $frames frames, programs alternated"
  echo
  echo "tessera: \`tessera bench SCENE --threads T\`; llvmpipe: \`LP_NUM_THREADS=T tessera_reference SCENE --bench N $(theirs_opts x)\`"
  echo "(buffer objects made before the clock runs), with glibc's default malloc and with tuned malloc;"
  echo "for the opaque sphere grids also the minimal GL program \`bench/gl_spheres --frames N\` (tuned"
  echo "malloc). The ratio takes the fastest llvmpipe figure, in bold. Budgets: llvmpipe's best times"
  echo "0.5 (the target of issue 11; 1.0 for the transparent scene, whose llvmpipe side does not"
  echo "sort) and 0.25."
  echo
  echo "| scene | triangles | threads | tessera (ms) | llvmpipe (ms) | llvmpipe, tuned malloc (ms) | llvmpipe, gl_spheres (ms) | tessera / llvmpipe | target | budget at target / at 0.25 (ms) | SIMD target |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---|"
  : > "$tmp/stages"
  for scene in "${scenes[@]}"; do
    read -r -a ours_args <<< "$(ours_opts "$scene")"
    read -r -a theirs_args <<< "$(theirs_opts "$scene")"
    for t in $threads; do
      ours="" plain="" tuned="" minimal="" tris=""
      stacks=$(gl_stacks "$scene")
      [ -x "$gl" ] || stacks=""
      tessera_run() {
        "$tessera" bench "$scene" --threads "$t" --frames "$frames" --warmup "$warmup" \
          --width "$width" --height "$height" "${ours_args[@]}" --json > "$tmp/run.json"
        local ms
        ms=$(field frame_ms < "$tmp/run.json")
        tris=$(field triangles_in < "$tmp/run.json")
        # The best run's stats give the stage split.
        if [ -z "$ours" ] || awk -v a="$ms" -v b="$ours" 'BEGIN { exit !(a < b) }'; then
          cp "$tmp/run.json" "$tmp/best.json"
          ours=$ms
        fi
      }
      llvmpipe_run() {
        local ms
        ms=$(LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" --warmup "$warmup" \
               --width "$width" --height "$height" "${theirs_args[@]}" | median)
        plain=$(lower "$plain" "$ms")
        ms=$(GLIBC_TUNABLES=$tunables LP_NUM_THREADS=$t "$reference" "$scene" --bench "$frames" \
               --warmup "$warmup" --width "$width" --height "$height" "${theirs_args[@]}" | median)
        tuned=$(lower "$tuned" "$ms")
        if [ -n "$stacks" ]; then
          ms=$(GLIBC_TUNABLES=$tunables LP_NUM_THREADS=$t "$gl" --stacks "$stacks" --frames "$frames" \
                 --width "$width" --height "$height" -o "$tmp/gl.png" | median)
          minimal=$(lower "$minimal" "$ms")
        fi
      }
      for ((r = 0; r < rounds; r++)); do
        # Alternating which program goes first keeps a drift from favouring either.
        if ((r % 2 == 0)); then tessera_run; llvmpipe_run; else llvmpipe_run; tessera_run; fi
      done
      target=0.5
      case "$scene" in *transparent*) target=1.0 ;; esac
      label=${scene#bench/}
      awk -v s="${label%.json}" -v n="$tris" -v t="$t" -v o="$ours" -v p="$plain" -v q="$tuned" \
          -v m="$minimal" -v g="$target" -v simd="$(simd_of "$tmp/best.json")" 'BEGIN {
        best = (p < q) ? p : q
        if (m != "" && m + 0 < best) best = m + 0
        r = o / best
        pc = sprintf("%.1f", p); qc = sprintf("%.1f", q); mc = (m == "") ? "-" : sprintf("%.1f", m)
        if (best == p) pc = "**" pc "**"; else if (best == q) qc = "**" qc "**"; else mc = "**" mc "**"
        # Thousands separated, as the tables in docs/benchmarks.md.
        c = sprintf("%d", n); while (c ~ /[0-9][0-9][0-9][0-9]/) sub(/[0-9][0-9][0-9]($|,)/, ",&", c)
        printf "| %s | %s | %d | %.1f | %s | %s | %s | %.2f | <= %.1f: %s | %.1f / %.1f | %s |\n",
               s, c, t, o, pc, qc, mc, r, g, (r <= g) ? "met" : "not met", best * g, best * 0.25, simd }'
      {
        echo -n "${label%.json} $t $(field frame_ms < "$tmp/best.json") $(field geometry_ms < "$tmp/best.json")"
        echo -n " $(field bin_ms < "$tmp/best.json") $(field raster_ms < "$tmp/best.json")"
        for s in modeling trivial_reject lighting viewing clip viewport setup bin depth_check \
                 texture_level shade texture_map blend framebuffer; do
          echo -n " $(stage "$s" < "$tmp/best.json")"
        done
        echo
      } >> "$tmp/stages"
    done
  done
  echo
  echo "### tessera's stages in the best run above (ms)"
  echo
  echo "Wall: the frame and its three phases. Stages: summed over threads (so at 2 threads about twice"
  echo "the wall time they take)."
  echo
  echo "| scene | threads | frame | geometry / binning / raster (wall) | modeling | trivial reject | lighting | viewing | clipping | viewport | setup | binning | depth check | texture level | shading | texture mapping | blending | frame buffer |"
  echo "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  awk '{
    printf "| %s | %d | %.1f | %.1f / %.1f / %.1f |", $1, $2, $3, $4, $5, $6
    for (i = 7; i <= NF; i++) printf " %.1f |", $i
    printf "\n" }' "$tmp/stages"
  echo
fi

if [[ " $parts " == *" cold "* ]]; then
  RUNS=${RUNS:-$rounds} FRAMES=$frames THREADS=${threads##* } bench/cold_frame.sh "$build"
  echo
fi
if [[ " $parts " == *" memory "* ]]; then
  THREADS=${threads##* } bench/memory.sh "$build"
  echo
fi
if [[ " $parts " == *" sweep "* ]]; then
  THREADS=${threads##* } bench/sweep.sh "$build"
  echo
  if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
    /usr/bin/python3 bench/plot_sweep.py "${OUT:-docs/images/sweep.csv}" "${PLOT:-docs/images/sweep.png}"
  else
    echo "run_all: no python3-matplotlib (apt-get install python3-matplotlib): no plot" >&2
  fi
  echo
fi
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
