#!/usr/bin/env bash
# ThreadSanitizer build of the test suite (docs/testing.md, "ThreadSanitizer"): too slow for
# scripts/test.sh on two cores, so run on its own before a release and after any change to how
# the frame is split across threads. Builds build/tsan with clang and runs the tests that render
# with more than one thread.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
CC=clang CXX=clang++ cmake -S . -B build/tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTESSERA_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
cmake --build build/tsan -j "$jobs" --target tessera_tests tessera_cli
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(pwd)/tests/tsan.supp"
build/tsan/tests/tessera_tests \
  --gtest_filter='Determinism*:Pipeline*:Antialias*:Transparency*:Coverage*:PixelShading*:Cli*:ImageChecks*'
