#!/usr/bin/env bash
# Installs what tessera needs on Debian 12. Idempotent: installs only what is missing, so a
# second run costs a few dpkg queries and no network.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libglm-dev nlohmann-json3-dev libtinyobjloader-dev libtinygltf-dev libcli11-dev libfmt-dev
  libpng-dev libjpeg62-turbo-dev libtbb-dev libhwy-dev libsquish-dev libopenexr-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev
  clang libfuzzer-14-dev clang-format
  chromium
  assimp-testmodels
  pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed
  python3-venv python3-setuptools python3-wheel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
