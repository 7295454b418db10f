"""A small Monte Carlo study from Python (thesis design (d), 4.5 months): run it into a store,
read the trials as NumPy (and pandas), plot the empirical CDFs of peak ω and α with the
age-scaled injury thresholds, and print the exceedance probabilities.

    PYTHONPATH=build/python python3 examples/python/small_study.py --trials 200 --out out/py-study
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import ahtsim

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--study", default=os.path.join(os.path.dirname(__file__), "..", "studies", "d-combined-4.5mo.toml"))
parser.add_argument("--trials", type=int, default=200)
parser.add_argument("--threads", type=int, default=None)
parser.add_argument("--out", default="ahtsim-out/python/small-study")
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)

store = ahtsim.run_study(args.study, trials=args.trials, threads=args.threads, store=os.path.join(args.out, "study.sqlite"))
print(f"ran {store.last_run['trials_run']} trials ({store.last_run['trials_skipped']} already stored)")
trials = store.trials()
summary = store.summary()
t = summary["thresholds"]
ok = trials["status"] == "ok"
print(f"{ok.sum()} ok trials of {len(ok)}")
for label, p in summary["all"]["probabilities"].items():
    print(f"  {label:<28} {p['estimate']:.4f}  (95 % CI {p['lower']:.4f} – {p['upper']:.4f})")

fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, key, conc, sdh, label in (
        (axes[0], "peak_angular_velocity_rad_per_s", t["concussion"]["omega_rad_per_s"], t["sdh"]["omega_rad_per_s"], "peak |ω| [rad/s]"),
        (axes[1], "peak_angular_acceleration_rad_per_s2", t["concussion"]["alpha_rad_per_s2"], t["sdh"]["alpha_rad_per_s2"], "peak |α| [rad/s²]")):
    x = np.sort(trials[key][ok])
    ax.step(x, np.arange(1, len(x) + 1) / len(x), where="post")
    ax.axvline(conc, color="tab:orange", linestyle="--", label="concussion")
    ax.axvline(sdh, color="tab:red", linestyle="--", label="SDH")
    ax.set_xlabel(label)
    ax.set_ylabel("empirical CDF")
    ax.legend()
fig.suptitle(f"{summary['name']}: {ok.sum()} trials (thresholds for brain mass {t['brain_mass_kg']:g} kg)")
fig.tight_layout()
figure = os.path.join(args.out, "cdfs.png")
fig.savefig(figure, dpi=100)
print("wrote", figure)
print("caveat:", ahtsim.thresholds()["caveat"])
