#!/usr/bin/env bash
# The golden model's bit-exactness across compilers and optimisation levels (docs/fixed-point.md):
# builds the CLI with GCC -O3 and with Clang -O0, renders the gallery scenes that fixed arithmetic
# supports (each also anti-aliased, two textured ones also with the primitive level-of-detail
# rule and the anisotropic filter) and writes the vectors of a transparent, textured,
# anti-aliased chunk and of an anisotropic one with each, and compares the PNGs and the vector files byte for byte. Not part of
# scripts/test.sh (two extra builds); run by hand: scripts/fixed-crosscheck.sh [OUT_DIR].
# With --compare CLI_A CLI_B OUT_DIR (labelled by their build folders) it compares two CLIs already built instead: scripts/test.sh
# so holds its GCC -O3 Release build against its Clang sanitizer build on every run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build/crosscheck
[ "${1:-}" = --compare ] || out=${1:-$out}
jobs=${JOBS:-2}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

build() {  # name compiler flags
    cmake -S "$root" -B "$out/$1" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER="$2" \
        -DCMAKE_CXX_FLAGS="$3" -DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_BENCH=OFF \
        -DTESSERA_PYTHON=OFF "${launcher[@]}" >/dev/null
    cmake --build "$out/$1" -j "$jobs" --target tessera_cli >/dev/null
}

scenes=(fig5_1_stone_quad fig5_3_transparent_quad fig5_2_cone fig5_4_ring_cube checker_plane
        spheres)
run() {  # cli out_dir
    local bin=$1 dir=$2
    rm -rf "$dir" && mkdir -p "$dir"
    for s in "${scenes[@]}"; do
        "$bin" render "gallery:$s" --width 160 --height 120 --arithmetic fixed -o "$dir/$s.png" \
            >/dev/null
        "$bin" render "gallery:$s" --width 160 --height 120 --arithmetic fixed \
            --antialias abuffer16 --threads 3 --chunk-size 16 -o "$dir/${s}_aa.png" >/dev/null
    done
    for s in fig5_1_stone_quad checker_plane; do  # textured: the primitive rule, anisotropy
        "$bin" render "gallery:$s" --width 160 --height 120 --arithmetic fixed --lod primitive \
            -o "$dir/${s}_lod_primitive.png" >/dev/null
        "$bin" render "gallery:$s" --width 160 --height 120 --arithmetic fixed \
            --filter anisotropic -o "$dir/${s}_anisotropic.png" >/dev/null
    done
    "$bin" render gallery:highlight_gouraud_phong --width 160 --height 120 --arithmetic fixed \
        --shading fast_phong -o "$dir/highlight_fast_phong.png" >/dev/null
    "$bin" vectors gallery:highlight_gouraud_phong --width 64 --height 48 --shading fast_phong \
        --chunk 0,0 -o "$dir/vectors_fast_phong" >/dev/null
    "$bin" vectors gallery:checker_plane --width 64 --height 48 --filter anisotropic \
        --chunk 1,1 -o "$dir/vectors_anisotropic" >/dev/null
    "$bin" vectors gallery:fig5_3_transparent_quad --width 96 --height 64 --antialias abuffer8 \
        --chunk 1,1 -o "$dir/vectors" >/dev/null
}

compare() {  # cli_a cli_b out_dir label_a label_b
    run "$1" "$3/$4.out"
    run "$2" "$3/$5.out"
    for v in vectors vectors_anisotropic; do
        "$1" vectors --check "$3/$5.out/$v"
        "$2" vectors --check "$3/$4.out/$v"
    done
    if diff -r "$3/$4.out" "$3/$5.out" >/dev/null; then
        echo "fixed-crosscheck: $4 and $5 agree: $(find "$3/$4.out" -type f | wc -l) files identical"
    else
        diff -rq "$3/$4.out" "$3/$5.out" || true
        echo "fixed-crosscheck: $4 and $5 differ" >&2
        exit 1
    fi
}

if [ "${1:-}" = --compare ]; then
    compare "$(realpath "$2")" "$(realpath "$3")" "${4:?usage: --compare CLI_A CLI_B OUT_DIR}" \
        "$(basename "$(dirname "$(realpath "$2")")")" "$(basename "$(dirname "$(realpath "$3")")")"
    exit 0
fi
build gcc-O3 g++ -O3
build clang-O0 clang++ -O0
compare "$out/gcc-O3/tessera" "$out/clang-O0/tessera" "$out" gcc-O3 clang-O0
