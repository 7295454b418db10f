"""A phantom fit from Python (SPEC §9): identify the neck parameters of the 200 g phantom from
its (synthetic) base motion and IMU recording, then plot each measured channel with the
fitted model's.

    PYTHONPATH=build/python python3 examples/python/phantom_fit.py --out out/py-fit
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import ahtsim

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--file", default=os.path.join(os.path.dirname(__file__), "..", "identify", "phantom-200g.toml"))
parser.add_argument("--threads", type=int, default=0)
parser.add_argument("--out", default="ahtsim-out/python/phantom-fit")
args = parser.parse_args()

fit = ahtsim.identify(args.file, threads=args.threads, out=args.out)
print(fit["text"])
channels = fit["channels"]  # channels.csv: time, then each channel's measured and fitted column, "name [unit]"
time_key = next(k for k in channels if k.startswith("time"))
names = [k.split(" [")[0][:-len("_measured")] for k in channels if k.split(" [")[0].endswith("_measured")]
column = {k.split(" [")[0]: k for k in channels}
fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(8, 2.2 * len(names)), squeeze=False)
for ax, n in zip(axes[:, 0], names):
    ax.plot(channels[time_key], channels[column[n + "_measured"]], label="measured", linewidth=1)
    ax.plot(channels[time_key], channels[column[n + "_fitted"]], label="fitted", linewidth=1, linestyle="--")
    ax.set_ylabel(column[n + "_measured"].replace("_measured", ""), fontsize=8)
    ax.legend(fontsize=8)
axes[-1, 0].set_xlabel(time_key)
fig.suptitle(f"{fit['result'].get('name', os.path.basename(args.file))}: measured and fitted channels")
fig.tight_layout()
figure = os.path.join(fit["out"], "channels.png")
fig.savefig(figure, dpi=100)
print("wrote", figure)
