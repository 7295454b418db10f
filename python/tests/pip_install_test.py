"""`pip install --no-build-isolation .` into a fresh venv works offline (CTest label `python`).

The venv sees Debian's packages (--system-site-packages: setuptools, NumPy); pip may use no
package index (--no-index). AHTSIM_BUILD_DIR points setup.py at the CMake build folder of
this test run, so the extension is the one already built. The installed package must import
from outside the checkout and run a shake.
Usage: pip_install_test.py SOURCE_DIR BUILD_DIR
"""
import os
import shutil
import subprocess
import sys
import tempfile

source, build = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp(prefix="ahtsim-pip-test-")
try:
    venv = os.path.join(tmp, "venv")
    subprocess.check_call(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv])
    py = os.path.join(venv, "bin", "python")
    env = dict(os.environ, AHTSIM_BUILD_DIR=build, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               PIP_NO_CACHE_DIR="1")
    env.pop("PYTHONPATH", None)
    subprocess.check_call([py, "-m", "pip", "install", "--no-build-isolation", "--no-index", source], env=env, cwd=tmp)
    check = ("import ahtsim, os, sys; "
             "assert os.path.realpath(ahtsim.__file__).startswith(os.path.realpath(sys.prefix)), ahtsim.__file__; "
             "r = ahtsim.simulate(duration=0.5); "
             "assert r.summary['peak_angular_velocity_rad_per_s'] > 0; "
             "print('installed', ahtsim.__version__, 'at', ahtsim.__file__)")
    subprocess.check_call([py, "-c", check], env=env, cwd=tmp)
finally:
    shutil.rmtree(tmp, ignore_errors=True)
