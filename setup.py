"""Builds the Python module with the project's own CMake (docs/python.md, "Installing").

The extension is the CMake target _tessera (python/CMakeLists.txt); setuptools only packs it with
the package's Python files. TESSERA_BUILD_DIR names an existing build tree of this source to take
the module from (it is built there, not reconfigured); otherwise a Release tree is configured
under setuptools' temporary folder with only what the module needs.
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(tessera VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("TESSERA_BUILD_DIR")
        if build:
            build = Path(build).resolve()
        else:
            build = Path(self.build_temp).resolve() / "cmake"
            subprocess.run(
                ["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja",
                 "-DCMAKE_BUILD_TYPE=Release", "-DTESSERA_BUILD_TESTS=OFF",
                 "-DTESSERA_BUILD_BENCH=OFF", f"-DPython_EXECUTABLE={sys.executable}"],
                check=True,
            )
        subprocess.run(
            ["cmake", "--build", str(build), "--target", "_tessera", "-j", str(os.cpu_count() or 1)],
            check=True,
        )
        built = sorted((build / "python" / "tessera").glob("_tessera*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _tessera module in {build}/python/tessera, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=version(),
    packages=["tessera"],
    package_dir={"": "python"},
    package_data={"tessera": ["py.typed", "*.pyi"]},
    ext_modules=[Extension("tessera._tessera", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
