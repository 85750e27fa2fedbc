#!/usr/bin/env bash
# The golden model's bit-exactness across compilers and optimisation levels (docs/fixed-point.md):
# builds the CLI with GCC -O3 and with Clang -O0, renders every gallery scene that fixed arithmetic
# supports (and two anti-aliased) and writes the vectors of a transparent, textured, anti-aliased
# chunk with each, and compares the PNGs and the vector files byte for byte. Not part of
# scripts/test.sh (two extra builds); run by hand: scripts/fixed-crosscheck.sh [OUT_DIR].
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/crosscheck}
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
run() {  # name
    local bin="$out/$1/tessera" dir="$out/$1.out"
    rm -rf "$dir" && mkdir -p "$dir"
    for s in "${scenes[@]}"; do
        "$bin" render "gallery:$s" --width 160 --height 120 --arithmetic fixed -o "$dir/$s.png" \
            >/dev/null
        "$bin" render "gallery:$s" --width 160 --height 120 --arithmetic fixed \
            --antialias abuffer16 --threads 3 --chunk-size 16 -o "$dir/${s}_aa.png" >/dev/null
    done
    "$bin" vectors gallery:fig5_3_transparent_quad --width 96 --height 64 --antialias abuffer8 \
        --chunk 1,1 -o "$dir/vectors" >/dev/null
}

build gcc-O3 g++ -O3
build clang-O0 clang++ -O0
run gcc-O3
run clang-O0
"$out/gcc-O3/tessera" vectors --check "$out/clang-O0.out/vectors"
"$out/clang-O0/tessera" vectors --check "$out/gcc-O3.out/vectors"
if diff -r "$out/gcc-O3.out" "$out/clang-O0.out" >/dev/null; then
    echo "fixed-crosscheck: GCC -O3 and Clang -O0 agree: $(find "$out/gcc-O3.out" -type f | wc -l) files identical"
else
    diff -rq "$out/gcc-O3.out" "$out/clang-O0.out" || true
    echo "fixed-crosscheck: GCC -O3 and Clang -O0 differ" >&2
    exit 1
fi
