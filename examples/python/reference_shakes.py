"""The thesis's reference shakes (arc φ = 0 and linear φ = π, 2 Hz, 4.5 months; thesis Fig. 6.5)
from Python: peaks beside the injury thresholds, and plots of the head's angular velocity ω,
angular acceleration α and angle relative to the torso.

    PYTHONPATH=build/python python3 examples/python/reference_shakes.py --out out/py-ref
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt

import ahtsim

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--model", default="infant-4.5mo")
parser.add_argument("--out", default="ahtsim-out/python/reference-shakes", help="folder for the figure and outputs")
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)

limits = ahtsim.thresholds(age="4.5mo")["thresholds"][0]
runs = {shake: ahtsim.simulate(model=args.model, shake=shake, out=os.path.join(args.out, shake)) for shake in ("arc", "linear")}

print(f"{'shake':<8} {'peak ω rad/s':>13} {'peak α rad/s²':>14} {'contact N':>10}")
for shake, run in runs.items():
    s = run.summary
    print(f"{shake:<8} {s['peak_angular_velocity_rad_per_s']:13.2f} {s['peak_angular_acceleration_rad_per_s2']:14.0f} "
          f"{s['max_contact_force_N']:10.1f}")
print(f"thresholds (4.5 months): concussion ω {limits['concussion']['omega_rad_per_s']:.1f} rad/s, "
      f"α {limits['concussion']['alpha_rad_per_s2']:.0f} rad/s²; SDH ω {limits['sdh']['omega_rad_per_s']:.1f} rad/s, "
      f"α {limits['sdh']['alpha_rad_per_s2']:.0f} rad/s²")

fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
for shake, run in runs.items():
    ts = run.timeseries
    axes[0].plot(ts.time_s, ts["head_angular_velocity_z"], label=shake)
    axes[1].plot(ts.time_s, ts["head_angular_acceleration_z"], label=shake)
    axes[2].plot(ts.time_s, ts["head_angle_rel_torso"], label=shake)
unit = runs["arc"].timeseries.units
axes[0].set_ylabel(f"ω_z [{unit['head_angular_velocity_z']}]")
axes[1].set_ylabel(f"α_z [{unit['head_angular_acceleration_z']}]")
axes[2].set_ylabel(f"head angle rel. torso [{unit['head_angle_rel_torso']}]")
axes[2].set_xlabel("time [s]")
axes[0].legend()
fig.suptitle(f"{args.model}: reference shakes (ahtsim {ahtsim.__version__})")
fig.tight_layout()
figure = os.path.join(args.out, "reference-shakes.png")
fig.savefig(figure, dpi=100)
print("wrote", figure)
