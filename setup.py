"""Builds the extension ahtsim._ahtsim with this repository's CMake (python/CMakeLists.txt).

The CMake build folder is $AHTSIM_BUILD_DIR, else ./build (the one scripts/main.sh and
scripts/test.sh build), so `pip install --no-build-isolation .` after a build reuses it and
compiles only what changed. The version is CMakeLists.txt's project version.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
os.makedirs(os.path.join(ROOT, "build", "setuptools"), exist_ok=True)  # setup.cfg's egg_base


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(ahtsim VERSION ([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no `project(ahtsim VERSION x.y.z`")
    return m.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("AHTSIM_BUILD_DIR", os.path.join(ROOT, "build")))
        jobs = os.environ.get("AHTSIM_BUILD_JOBS", "2")
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):  # an existing build keeps its settings
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DAHTSIM_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_ahtsim", f"-j{jobs}"])
        built = glob.glob(os.path.join(build_dir, "python", "ahtsim", "_ahtsim*.so"))
        if len(built) != 1:
            raise RuntimeError(f"{build_dir}/python/ahtsim: expected one _ahtsim*.so, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=project_version(),
    packages=["ahtsim"],
    package_dir={"": "python"},
    package_data={"ahtsim": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("ahtsim._ahtsim", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
