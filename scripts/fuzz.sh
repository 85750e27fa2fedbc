#!/usr/bin/env bash
# Runs tessera's libFuzzer targets (tests/fuzz, docs/testing.md) from a build made with
# -DTESSERA_FUZZ=ON, each for a time or a number of executions, seeded from the tests' files.
# Usage: scripts/fuzz.sh BUILD_DIR (--seconds N | --runs N) [TARGET...]
# Targets: scene obj gltf png jpeg raster ktx2 (default: all). The corpus each run grows is kept in
# BUILD_DIR/fuzz-corpus/TARGET, crashes in BUILD_DIR/fuzz-artifacts/. Exits non-zero if any
# target finds a crash, a leak, a sanitizer report or a time-out.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:?usage: scripts/fuzz.sh BUILD_DIR (--seconds N | --runs N) [TARGET...]}
case "${2:-}" in
  --seconds) limit="-max_total_time=${3:?}" ;;
  --runs) limit="-runs=${3:?}" ;;
  *) echo "usage: scripts/fuzz.sh BUILD_DIR (--seconds N | --runs N) [TARGET...]" >&2; exit 2 ;;
esac
shift 3
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene obj gltf png jpeg raster ktx2)

seeds() {  # the read-only seed folders of a target
  local t=$1
  echo "$root/tests/fuzz/corpus/$t"
  case $t in
    scene) echo "$root/scenes/examples" "$root/tests/reference/scenes" ;;
    obj)
      echo "$root/scenes/examples/models"
      [ -d /usr/share/assimp/models/OBJ ] && echo /usr/share/assimp/models/OBJ
      ;;
    gltf) [ -d /usr/share/assimp/models/glTF2 ] && echo /usr/share/assimp/models/glTF2 ;;
  esac
}

max_len() {
  case $1 in
    scene) echo 16384 ;;
    obj) echo 8192 ;;
    gltf) echo 16384 ;;
    png | jpeg | ktx2) echo 4096 ;;
    raster) echo 512 ;;
  esac
}

mkdir -p "$build/fuzz-artifacts"
status=0
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  [ -x "$exe" ] || { echo "fuzz: $exe is missing (configure with -DTESSERA_FUZZ=ON)" >&2; exit 2; }
  corpus="$build/fuzz-corpus/$t"
  mkdir -p "$corpus"
  echo "== fuzz_$t ($limit)"
  # shellcheck disable=SC2046
  if ! "$exe" "$limit" -max_len="$(max_len "$t")" -timeout=30 -rss_limit_mb=2560 \
      -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" \
      "$corpus" $(seeds "$t") 2>"$build/fuzz-artifacts/$t.log"; then
    echo "fuzz_$t FAILED: see $build/fuzz-artifacts/$t.log" >&2
    tail -40 "$build/fuzz-artifacts/$t.log" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" \
    "$build/fuzz-artifacts/$t.log" || true
done
exit $status
