#!/usr/bin/env bash
# `pip install .` with no package index (docs/python.md, "Installing"): a virtual environment that
# sees Debian's setuptools, wheel and NumPy installs the package, whose module setup.py takes from
# this build tree; then Python started outside the source imports it from the environment and
# renders. Usage: pip_install_test.sh PYTHON BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
python=$1 build=$2 source=$3 work=$4
rm -rf "$work"
mkdir -p "$work/src/docs"
"$python" -m venv --system-site-packages "$work/venv"
# What pip reads, copied, so that setuptools' build folder and egg-info land in the copy.
cp -r "$source/pyproject.toml" "$source/setup.py" "$source/CMakeLists.txt" "$source/python" \
  "$work/src/"
cp "$source/docs/python.md" "$work/src/docs/"
TESSERA_BUILD_DIR=$build "$work/venv/bin/pip" install --quiet --no-index --no-build-isolation \
  "$work/src"
cd "$work"
"$work/venv/bin/python" - "$work/venv" <<'PY'
import sys
import numpy as np
import tessera

assert tessera.__file__.startswith(sys.argv[1]), tessera.__file__
images, stats = tessera.render(tessera.gallery_scene("spheres", 64, 48), ["rgb", "depth"])
assert images["rgb"].shape == (48, 64, 4) and images["rgb"].dtype == np.uint8
assert np.isfinite(images["depth"]).any() and np.isinf(images["depth"]).any()
print("installed and rendering:", tessera.__file__)
PY
