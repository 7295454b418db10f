#!/usr/bin/env python3
"""The off-axis design (e) against the planar design (e) at the same seed (docs/three-d.md,
"Design (e) with random off-axis components"): one Markdown table per pair of study stores,
from `ahtsim study summary` of each — counts and probabilities with their 95 % Clopper–Pearson
intervals, for every ok trial and for the trials within the shaker's strength.

    python3 scripts/off-axis-study-table.py --ahtsim build/ahtsim \\
        --planar out/e-planar-newborn.sqlite --off-axis out/e3d-newborn.sqlite

With --accuracy-check A.sqlite B.sqlite instead: the same trials of one study run at two
accuracies (e.g. --trials 24, then --set solver.accuracy=1e-6), trial by trial: the median and
largest relative change of each peak, and how many trials change their verdict for each
threshold (the thresholds of `study summary` of A).

Reads the stores only (through `study summary` and sqlite3); writes nothing.
"""
import argparse
import re
import sqlite3
import subprocess

NUMBER = r"(-?[0-9.]+)"
PROBABILITY = re.compile(NUMBER + r"\s+\[" + NUMBER + r", " + NUMBER + r"\]\s+\((\d+) of (\d+)\)")


def section(text, start, end=None):
    """The summary's lines from the one starting with `start` up to the next one starting with `end`."""
    lines = text.splitlines()
    first = next(i for i, l in enumerate(lines) if l.startswith(start))
    last = next((i for i in range(first + 1, len(lines)) if end and lines[i].startswith(end)), len(lines))
    return lines[first:last]


def line_with(lines, key):
    for l in lines:
        if key in l:
            return l
    raise SystemExit(f"study summary has no line with '{key}'")


def probability(lines, key):
    m = PROBABILITY.search(line_with(lines, key).split(key, 1)[1])
    if not m:
        raise SystemExit(f"study summary: no probability on the line with '{key}'")
    p, lo, hi, k, _ = m.groups()
    return f"{float(p):.4f} [{float(lo):.4f}, {float(hi):.4f}] ({k})"


def spread(lines, key, digits):
    m = re.search(r"median " + NUMBER + r", 95th " + NUMBER + r", max " + NUMBER, line_with(lines, key))
    return " / ".join(f"{float(v):.{digits}f}" for v in m.groups())


def column(text):
    every = section(text, "every ok trial", "within the shaker's strength")
    within = section(text, "within the shaker's strength")
    n_every = re.search(r"every ok trial \((\d+)\)", every[0]).group(1)
    n_within = re.search(r": (\d+) trials", within[0]).group(1)
    rows = [n_every,
            spread(every, "peak |omega| head", 2), spread(every, "peak |alpha| head", 0)]
    for lines in (every, within):
        rows += [probability(lines, k) for k in ("P(omega > SDH)", "P(alpha > SDH)", "P(omega > concussion)",
                                                  "P(alpha > concussion)", "inside concussion region",
                                                  "inside SDH region")]
        rows += [probability(lines, "BrIC:"), probability(lines, "HIC15 head COM:")]
        if lines is every:
            rows.append(n_within)
    head = re.search(r"ahtsim (\S+), engine (\S+), accuracy (\S+), seed (\S+)", text)
    return rows, head.groups()


def accuracy_check(args, a, b):
    text = subprocess.run([args.ahtsim, "study", "summary", a], check=True, capture_output=True, text=True).stdout
    m = re.search(r"concussion alpha " + NUMBER + ", omega " + NUMBER + "; SDH alpha " + NUMBER + ", omega " + NUMBER, text)
    ca, cw, sa, sw = (float(v) for v in m.groups())
    cols = ["peak_angular_velocity_rad_per_s", "peak_angular_acceleration_rad_per_s2", "bric", "hic15"]

    def trials(store):
        db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
        return {r[0]: r[1:] for r in db.execute(f"select trial, {', '.join(cols)} from trials where status = 'ok'")}

    ta, tb = trials(a), trials(b)
    common = sorted(set(ta) & set(tb))
    print(f"{len(common)} trials in both stores")
    for i, c in enumerate(cols):
        d = sorted(abs(ta[t][i] - tb[t][i]) / abs(tb[t][i]) for t in common if tb[t][i])
        print(f"  {c}: median change {100 * d[len(d) // 2]:.2g} %, largest {100 * d[-1]:.2g} %")
    events = {"omega > SDH": lambda r: r[0] > sw, "alpha > SDH": lambda r: r[1] > sa,
              "omega > concussion": lambda r: r[0] > cw, "alpha > concussion": lambda r: r[1] > ca,
              "inside concussion region": lambda r: r[0] > cw and r[1] > ca,
              "inside SDH region": lambda r: r[0] > sw and r[1] > sa,
              "BrIC > 1": lambda r: r[2] > 1, "HIC15 > 700": lambda r: r[3] > 700}
    for name, f in events.items():
        ka, kb = sum(f(ta[t]) for t in common), sum(f(tb[t]) for t in common)
        flips = sum(f(ta[t]) != f(tb[t]) for t in common)
        print(f"  {name}: {ka} in A, {kb} in B; {flips} trial(s) change verdict")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ahtsim", default="build/ahtsim")
    ap.add_argument("--planar", help="store of the planar design (e)")
    ap.add_argument("--off-axis", help="store of the 3-D off-axis design (e), same seed")
    ap.add_argument("--accuracy-check", nargs=2, metavar=("A", "B"), help="one study's stores at two accuracies")
    args = ap.parse_args()
    if args.accuracy_check:
        return accuracy_check(args, *args.accuracy_check)
    if not (args.planar and args.off_axis):
        raise SystemExit("give --planar and --off-axis, or --accuracy-check A B")
    cols = []
    for store in (args.planar, args.off_axis):
        out = subprocess.run([args.ahtsim, "study", "summary", store], check=True, capture_output=True, text=True).stdout
        cols.append(column(out))
    (a, ha), (b, hb) = cols
    if ha[3] != hb[3]:
        raise SystemExit(f"the stores' seeds differ ({ha[3]} and {hb[3]}): their trials do not compare")
    names = ["every ok trial", "peak \\|ω\\| median / 95th / max (rad/s)", "peak \\|α\\| median / 95th / max (rad/s²)"]
    events = ["P(ω > SDH)", "P(α > SDH)", "P(ω > concussion)", "P(α > concussion)", "inside concussion region",
              "inside SDH region", "BrIC > 1", "HIC15 > 700"]
    names += events + ["within strength ×1"] + ["… " + e for e in events]
    print(f"| | planar design (e) ({ha[1]}, accuracy {ha[2]}) | 3-D, off-axis ({hb[1]}, accuracy {hb[2]}) |")
    print("|---|---|---|")
    for n, x, y in zip(names, a, b):
        print(f"| {n} | {x} | {y} |")


if __name__ == "__main__":
    main()
