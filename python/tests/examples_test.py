"""The Python examples run: the three scripts of examples/python/ and the notebook executed by
`jupyter nbconvert --execute` (CTest label `python`). Every figure and output goes below this
test's own temporary folder; the test fails if a script or a cell fails, or a figure is missing.
Usage: examples_test.py SOURCE_DIR (PYTHONPATH must find the package)
"""
import os
import shutil
import subprocess
import sys
import tempfile

source = os.path.abspath(sys.argv[1])
examples = os.path.join(source, "examples", "python")
tmp = tempfile.mkdtemp(prefix="ahtsim-python-examples-")
env = dict(os.environ, MPLBACKEND="Agg", AHTSIM_SOURCE_DIR=source)
try:
    runs = [
        (["reference_shakes.py", "--out", os.path.join(tmp, "ref")], os.path.join(tmp, "ref", "reference-shakes.png")),
        (["small_study.py", "--trials", "60", "--threads", "2", "--out", os.path.join(tmp, "study")],
         os.path.join(tmp, "study", "cdfs.png")),
        (["phantom_fit.py", "--threads", "2", "--out", os.path.join(tmp, "fit")], os.path.join(tmp, "fit", "channels.png")),
    ]
    for args, figure in runs:
        print("==", " ".join(args), flush=True)
        subprocess.run([sys.executable, os.path.join(examples, args[0]), *args[1:]], cwd=tmp, env=env, check=True)
        if not os.path.isfile(figure):
            sys.exit(f"{args[0]}: wrote no {figure}")
    notebook_out = os.path.join(tmp, "notebook")
    os.makedirs(notebook_out)
    # The notebook keeps its figures inline (the kernel's own backend), so no MPLBACKEND there.
    nb_env = dict(env, AHTSIM_EXAMPLE_OUT=notebook_out, AHTSIM_EXAMPLE_TRIALS="60")
    nb_env.pop("MPLBACKEND")
    print("== jupyter nbconvert --execute tour.ipynb", flush=True)
    subprocess.run([sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute", "--output-dir", notebook_out,
                    "--ExecutePreprocessor.timeout=600", os.path.join(examples, "tour.ipynb")],
                   cwd=tmp, env=nb_env, check=True)
    for f in ("tour.ipynb", "reference-shakes.png", "cdfs.png"):
        if not os.path.isfile(os.path.join(notebook_out, f)):
            sys.exit(f"tour.ipynb: wrote no {f}")
    with open(os.path.join(notebook_out, "tour.ipynb"), encoding="utf-8") as f:
        executed = f.read()
    if executed.count('"image/png"') < 2:
        sys.exit("tour.ipynb: the executed notebook holds fewer than two inline figures")
    print("examples and notebook ran; outputs in", tmp)
finally:
    if os.environ.get("AHTSIM_KEEP_EXAMPLE_OUTPUTS") != "1":
        shutil.rmtree(tmp, ignore_errors=True)
