#!/usr/bin/env bash
# Peak memory (issue 11): the peak resident set (/usr/bin/time's %M) of each bench scene's process,
# one `tessera render` frame, a `tessera bench` run and llvmpipe's `tessera_reference --bench`;
# then one scene at growing frame sizes up to 16384x16384, with what refuses a size beyond the
# viewport limit (its message and exit status), so that the growth per pixel can be read.
# Usage: bench/memory.sh [build-dir]   (default build/release)
# Environment: FRAMES (5), THREADS (2), SCENES (the bench scenes), SIZES ("WxH ..."),
#              SIZE_SCENES (the scenes of the size table: spheres_100k and its _aa variant).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
tessera=$build/tessera
reference=$build/tests/reference/tessera_reference
[ -x "$tessera" ] || { echo "memory: $tessera not found (build first)" >&2; exit 2; }
frames=${FRAMES:-5} threads=${THREADS:-2}
read -r -a scenes <<< "${SCENES:-bench/spheres_10k.json bench/spheres_100k.json bench/spheres_1m.json \
bench/spheres_10k_aa.json bench/spheres_100k_aa.json bench/spheres_1m_aa.json bench/textured.json \
bench/transparent.json}"
read -r -a size_scenes <<< "${SIZE_SCENES:-bench/spheres_100k.json bench/spheres_100k_aa.json}"
sizes=${SIZES:-"1920x1080 4096x4096 8192x8192 16384x16384"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Peak RSS in MiB of a command, or "failed (status N): its last line of stderr".
peak() {
  local status=0
  /usr/bin/time -f "%M" -o "$tmp/rss" "$@" > /dev/null 2> "$tmp/err" || status=$?
  if [ "$status" -ne 0 ]; then
    echo "failed (status $status): $(grep -v -e '^Command exited' -e '^Run with --help' "$tmp/err" |
                                     tail -1 | sed "s|$tmp/||g")"
  else
    awk '{ printf "%.0f", $1 / 1024 }' "$tmp/rss"
  fi
}
aa_opts() { case "$1" in *_aa.json) ;; *) echo "--antialias none" ;; esac; }
ref_opts() {
  echo -n "--transparency submission --vertices vbo "
  case "$1" in *_aa.json) echo "--msaa 4" ;; *) echo "--antialias none" ;; esac
}

echo "### Peak resident memory per bench scene ($(date -u +%F), commit $(git rev-parse --short HEAD), $threads threads, 1920x1080)"
echo
echo "| scene | tessera render, one frame (MiB) | tessera bench, $frames frames (MiB) | llvmpipe, $frames frames (MiB) |"
echo "|---|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  read -r -a aa <<< "$(aa_opts "$scene")"
  read -r -a ro <<< "$(ref_opts "$scene")"
  one=$(peak "$tessera" render "$scene" -o "$tmp/x.png" --threads "$threads" "${aa[@]}")
  many=$(peak "$tessera" bench "$scene" --frames "$frames" --threads "$threads" "${aa[@]}")
  theirs="n/a"
  [ -x "$reference" ] &&
    theirs=$(LP_NUM_THREADS=$threads peak "$reference" "$scene" --bench "$frames" "${ro[@]}")
  label=${scene#bench/}
  echo "| ${label%.json} | $one | $many | $theirs |"
done
echo
echo "(llvmpipe's process loads the scene through tessera's loader too, so its figure holds the"
echo "same meshes.)"

echo
echo "### Peak resident memory against the frame size (one \`tessera render\` frame)"
echo
echo "Growth: the bytes each further pixel adds, from the size before it (the frame buffer's own"
echo "colour and depth are 8 bytes a pixel)."
echo
echo "| scene | size | pixels | peak (MiB) | growth (bytes / pixel) |"
echo "|---|---|---:|---:|---:|"
for scene in "${size_scenes[@]}"; do
  read -r -a aa <<< "$(aa_opts "$scene")"
  label=${scene#bench/}
  last_mib="" last_pixels=""
  for s in $sizes; do
    w=${s%x*} h=${s#*x}
    mib=$(peak "$tessera" render "$scene" -o "$tmp/x.png" --threads "$threads" --width "$w" \
            --height "$h" "${aa[@]}")
    growth="-"
    case "$mib" in
      failed*) ;;
      *)
        [ -n "$last_mib" ] && growth=$(awk -v m="$mib" -v l="$last_mib" -v p=$((w * h)) \
          -v q="$last_pixels" 'BEGIN { printf "%.1f", (m - l) * 1048576 / (p - q) }')
        last_mib=$mib last_pixels=$((w * h)) ;;
    esac
    echo "| ${label%.json} | $s | $((w * h)) | $mib | $growth |"
  done
done
# The same sizes through the scene file's viewport, past the command line's own range check.
big=${sizes##* }
python3 bench/make_scenes.py --stacks 14 --width "${big%x*}" --height "${big#*x}" -o "$tmp/big.json"
echo
echo "A scene file asking for ${big} (viewport in the file, no --width/--height):" \
     "$(peak "$tessera" render "$tmp/big.json" -o "$tmp/x.png" --threads "$threads" --antialias none)"
