#!/usr/bin/env python3
"""Python overhead against the CLI: one shake and a small study, same inputs both ways.

One shake: `ahtsim simulate --out DIR` (process start, run, files written) against
`ahtsim.simulate(...)` in a running interpreter (run, NumPy arrays, summary dict) and
`ahtsim.simulate(..., out=DIR)` (the same files). A study: `ahtsim study run FILE --trials N
--threads T --store S` against `ahtsim.run_study(FILE, trials=N, threads=T, store=S)`, each
into a fresh store. Prints medians of --repeat runs (wall time; a shared machine drifts).

    PYTHONPATH=build/python python3 bench/python_overhead.py --ahtsim build/ahtsim --trials 300 --threads 2
"""
import argparse
import os
import shutil
import statistics
import subprocess
import tempfile
import time

t0 = time.perf_counter()
import ahtsim  # noqa: E402

import_s = time.perf_counter() - t0

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--ahtsim", default="build/ahtsim")
parser.add_argument("--study", default="examples/studies/d-combined-4.5mo.toml")
parser.add_argument("--trials", type=int, nargs="+", default=[300])
parser.add_argument("--threads", type=int, default=2)
parser.add_argument("--repeat", type=int, default=5)
parser.add_argument("--study-repeat", type=int, default=1)
args = parser.parse_args()
tmp = tempfile.mkdtemp(prefix="ahtsim-py-bench-")


def median_time(f, n):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


try:
    print(f"import ahtsim: {import_s * 1e3:.0f} ms (once per interpreter)")
    out = os.path.join(tmp, "sim")
    cli = median_time(lambda: subprocess.run([args.ahtsim, "simulate", "--shake", "arc", "--out", out], check=True,
                                             capture_output=True), args.repeat)
    py = median_time(lambda: ahtsim.simulate(shake="arc"), args.repeat)
    py_out = median_time(lambda: ahtsim.simulate(shake="arc", out=out), args.repeat)
    print(f"one 5-s arc shake (infant-4.5mo, 1e-6, 1-ms grid), median of {args.repeat}:")
    print(f"  CLI simulate --out:          {cli * 1e3:8.1f} ms")
    print(f"  ahtsim.simulate():           {py * 1e3:8.1f} ms  ({py / cli:.2f}x the CLI)")
    print(f"  ahtsim.simulate(out=...):    {py_out * 1e3:8.1f} ms  ({py_out / cli:.2f}x the CLI)")
    for n in args.trials:
        k = [0]

        def fresh():
            k[0] += 1
            return os.path.join(tmp, f"s{k[0]}.sqlite")

        cli = median_time(lambda: subprocess.run([args.ahtsim, "study", "run", args.study, "--trials", str(n), "--threads",
                                                  str(args.threads), "--store", fresh()], check=True, capture_output=True),
                          args.study_repeat)
        py = median_time(lambda: ahtsim.run_study(args.study, trials=n, threads=args.threads, store=fresh()),
                         args.study_repeat)
        print(f"study {os.path.basename(args.study)}, {n} trials, {args.threads} threads (median of {args.study_repeat}):")
        print(f"  CLI study run:               {cli:8.2f} s")
        print(f"  ahtsim.run_study():          {py:8.2f} s  ({py / cli:.3f}x the CLI)")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
