#!/usr/bin/env bash
# Prints an MD5 per rendered image for every gallery scene, example, reference and bench scene
# under a spread of option sets, so that a change meant to keep behaviour can be checked bit for
# bit: run it before and after, then diff the two outputs.
#   scripts/image-checksums.sh [build/release/tessera] > before.txt
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release/tessera}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

option_sets=(
  ""
  "--antialias abuffer8"
  "--antialias abuffer16"
  "--shading flat"
  "--shading phong"
  "--shading fast_phong"
  "--shading fast_phong --antialias abuffer8"
  "--clip scissor"
  "--cull back --depth-func lequal"
  "--depth-func greater --cull front"
  "--chunk-size 16 --threads 1"
  "--chunk-size 128"
  "--filter nearest"
  "--filter bilinear"
  "--filter anisotropic"
  "--filter anisotropic --antialias abuffer8"
  "--lod primitive"
  "--interpolation affine"
  "--profile gl"
  "--profile gl --shading phong --antialias abuffer16"
)

scenes=()
for s in fig5_1_stone_quad fig5_3_transparent_quad fig5_2_cone fig5_4_ring_cube \
         fig5_4_transparent_shuffled checker_plane spheres lighting_models highlight_gouraud_phong; do
  scenes+=("gallery:$s")
done
for f in scenes/examples/*.json tests/reference/scenes/*.json; do scenes+=("$f"); done

n=0
for scene in "${scenes[@]}"; do
  for opts in "${option_sets[@]}"; do
    n=$((n + 1))
    # shellcheck disable=SC2086
    if "$bin" render "$scene" $opts --width 320 --height 240 -o "$out/i.png" >/dev/null 2>&1; then
      echo "$(md5sum < "$out/i.png" | cut -c1-32)  $scene $opts"
    else
      echo "error  $scene $opts"
    fi
  done
done
# The bench scenes at their own size, default options and anti-aliased.
for f in bench/spheres_10k.json bench/spheres_100k.json bench/spheres_10k_aa.json bench/textured.json \
         bench/transparent.json; do
  for opts in "" "--shading phong" "--antialias abuffer8 --filter anisotropic"; do
    # shellcheck disable=SC2086
    "$bin" render "$f" $opts -o "$out/i.png" >/dev/null 2>&1 && \
      echo "$(md5sum < "$out/i.png" | cut -c1-32)  $f $opts" || echo "error  $f $opts"
  done
done
