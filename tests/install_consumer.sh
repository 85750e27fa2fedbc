#!/usr/bin/env bash
# Installs tessera from the build tree into a scratch prefix, builds examples/consumer against it
# with find_package(tessera), runs the program and checks that it wrote a PNG.
set -euo pipefail
build_dir=$1
source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build_dir" --prefix "$scratch/prefix" > /dev/null
cmake -S "$source_dir/examples/consumer" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" > /dev/null
cmake --build "$scratch/build" > /dev/null
"$scratch/build/hello_tessera" "$scratch/hello.png"
head -c 8 "$scratch/hello.png" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'
echo "install_consumer: find_package(tessera) build and run OK"
