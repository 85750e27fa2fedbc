#!/usr/bin/env bash
# Builds tessera twice and runs the whole test suite through ctest in each: Release (GCC), and
# AddressSanitizer + UndefinedBehaviorSanitizer (clang, with libFuzzer's instrumentation, so the
# same build holds the fuzz targets). Then runs each fuzz target briefly. First of all, every C++
# file must be as clang-format writes it. All must pass.
# A missing OSMesa is a configure error (TESSERA_REQUIRE_REFERENCE), and the differential
# tests (Release build only) are counted, so they cannot drop out silently. docs/testing.md says
# what runs where.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
start=$SECONDS

# The differential suite must be there and whole: at least as many tests as when last counted.
min_reference_tests=102
check_reference() {
  local exe=$1/tests/reference/tessera_reference_tests
  [ -x "$exe" ] || { echo "test.sh: $exe was not built" >&2; exit 1; }
  local n
  n=$("$exe" --gtest_list_tests | grep -c '^  ')
  if [ "$n" -lt "$min_reference_tests" ]; then
    echo "test.sh: only $n differential tests (expected at least $min_reference_tests)" >&2
    exit 1
  fi
  echo "differential tests: $n"
}

# Tests registered only when their tool is found (Chromium for the report page) must be there.
check_registered() {
  local build=$1 name=$2 list
  list=$(cd "$build" && ctest -N)  # whole, not piped: grep -q would cut the pipe short
  if ! grep -q "$name" <<<"$list"; then
    echo "test.sh: $name is not registered in $build (is its tool installed?)" >&2
    exit 1
  fi
}

echo "== Formatting (clang-format, the repository's .clang-format)"
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

echo "== Release build"
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DTESSERA_REQUIRE_REFERENCE=ON
cmake --build build/release -j "$jobs"
check_reference build/release
check_registered build/release ReportPage.LoadsInChromiumWithItsCharts
(cd build/release && ctest --output-on-failure -j "$jobs")

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build (clang, with the fuzz targets)"
# -O1 with line tables only: stack traces keep their lines, and the build takes about half the
# time of -O2 -g (the Highway kernels' files most: 222 s -> 124 s for texture_sample.cpp).
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DTESSERA_SANITIZE=ON -DTESSERA_FUZZ=ON -DTESSERA_BUILD_BENCH=OFF -DTESSERA_REQUIRE_REFERENCE=ON
cmake --build build/fuzz -j "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
(cd build/fuzz && ctest --output-on-failure -j "$jobs")

echo "== The golden model across compilers: GCC -O3 (Release) against Clang with the sanitizers"
scripts/fixed-crosscheck.sh --compare build/release/tessera build/fuzz/tessera build/crosscheck

echo "== Fuzzing, 5 seconds a target"
./scripts/fuzz.sh build/fuzz --seconds 5

echo "test.sh: all passed in $((SECONDS - start)) s"
