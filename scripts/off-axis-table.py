#!/usr/bin/env python3
"""Reference shakes of the 3-D models with and without an off-axis component (docs/three-d.md,
"Reference shakes"): per age, the shaker's arc shake in the sagittal plane (the shipped
adult-male-50th) and the same shake with the lateral translation and twist of
examples/shakers/off-axis-adult-male-50th.toml, each run with `ahtsim simulate` on the 3-D
model; one Markdown row per run from its summary.json: peak |omega|, |alpha|, their components
about the head's anatomical axes, and BrIC.

    python3 scripts/off-axis-table.py --ahtsim build/ahtsim --out /tmp/off-axis

The default accuracy is 1e-8: the 5-s off-axis shake, with its repeated off-centre impacts, is
not converged at 1e-6 (peak alpha 9 % from its 1e-8 value on either engine, docs/three-d.md).
The default engine is the spatial chain engine (`--engine spatial`), which agrees with Simbody
on these shakes within 0.07 % at 1e-8.

Writes only below --out; a run whose summary.json exists and was made at the same accuracy on
the same engine is read back, so the command can be repeated to print the table.
"""
import argparse
import json
import os
import subprocess
import sys

AGES = {"newborn": "infant-newborn-3d", "4.5mo": "infant-4.5mo-3d", "12mo": "infant-12mo-3d"}
AXES = ("coronal", "sagittal", "axial")


def run(args, age, name, shaker):
    out = os.path.join(args.out, f"{age}-{name}")
    summary = os.path.join(out, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)
        if s.get("accuracy") == args.accuracy and s.get("engine") == args.engine:
            return s
    cmd = [args.ahtsim, "simulate", "--model", AGES[age], "--shaker", shaker, "--shake", args.shake,
           "--duration", str(args.duration), "--accuracy", str(args.accuracy), "--engine", args.engine, "--out", out]
    print("+", " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(summary) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ahtsim", default="build/ahtsim")
    ap.add_argument("--repo", default=".")
    ap.add_argument("--out", required=True)
    ap.add_argument("--ages", default="newborn,4.5mo,12mo")
    ap.add_argument("--shake", default="arc", choices=["arc", "linear"])
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--accuracy", type=float, default=1e-8)
    ap.add_argument("--engine", default="spatial", choices=["spatial", "chain", "simbody"],
                    help="ahtsim simulate --engine (default spatial: the spatial chain engine)")
    args = ap.parse_args()
    off_axis = os.path.join(args.repo, "examples/shakers/off-axis-adult-male-50th.toml")
    shakes = [("sagittal", "adult-male-50th"), ("off-axis", off_axis)]
    head = ["age", "shake", "peak ω (rad/s)"] + [f"ω {a}" for a in AXES] + ["peak α (rad/s²)"] + \
           [f"α {a}" for a in AXES] + ["BrIC"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for age in args.ages.split(","):
        if age not in AGES:
            raise SystemExit(f"--ages: unknown age '{age}' (one of {', '.join(AGES)})")
        for name, shaker in shakes:
            s = run(args, age, name, shaker)
            hf = s.get("head_frame_peaks")
            if hf is None:
                raise SystemExit(f"{age} {name}: summary.json has no head_frame_peaks (a planar model?)")
            row = [age, name, f"{s['peak_angular_velocity_rad_per_s']:.2f}"]
            row += [f"{hf[f'peak_angular_velocity_{a}_rad_per_s']:.2f}" for a in AXES]
            row += [f"{s['peak_angular_acceleration_rad_per_s2']:.0f}"]
            row += [f"{hf[f'peak_angular_acceleration_{a}_rad_per_s2']:.0f}" for a in AXES]
            row += [f"{s['bric']:.3f}"]
            print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
