#!/usr/bin/env python3
"""Makes the calibrated reference models from a calibration result (docs/calibration.md):

  python3 scripts/calibrated-models.py examples/calibrate/infant-4.5mo-fig6.5.result.json [--check]

For each of infant-newborn, infant-4.5mo and infant-12mo (models/*.toml, SPEC §11.1–11.2) it
writes models/<name>-calibrated.toml: the same file with every fitted field of the result
(`surfaces.S.radius_m`, `surfaces.S.frame.position_m[i]`) replaced by its fitted value, whose
source names the calibration file, the fitted value and its 95 % interval. The age scaling
of SPEC §11.2 is what the newborn and 12-month files already carry (their contact geometry is
the 4.5-month one), so the calibrated 4.5-month geometry goes into all three. Only model
fields can be carried: a result that freed shaker.base_above_grip_m is refused (that value
belongs to a shaker file). --check: exit 1 when a shipped calibrated model differs from what
would be written (the CTest Models.CalibratedModelsCurrent)."""
import argparse, json, os, re, sys

AGES = ("infant-newborn", "infant-4.5mo", "infant-12mo")


def fmt(v):
    return repr(round(v, 6))


def surface_blocks(text):
    """(start, end, name) of every [[surfaces]] block."""
    out = []
    for m in re.finditer(r"^\[\[surfaces\]\]\n", text, re.M):
        end = text.find("\n[", m.end())
        end = len(text) if end < 0 else end
        name = re.search(r'^name = "([^"]+)"', text[m.end():end], re.M).group(1)
        out.append((m.end(), end, name))
    return out


def calibrated(text, base, result, result_path, repo):
    src_file = result["calibration_file"]
    fitted = {}
    for p in result["parameters"]:
        m = re.fullmatch(r"surfaces\.([A-Za-z0-9_]+)\.(radius_m|frame\.position_m\[(\d)\])", p["name"])
        if not m:
            sys.exit(f"calibrated-models: {result_path}: parameter {p['name']}: only surfaces.*.radius_m and "
                     "surfaces.*.frame.position_m[i] can go into a model file")
        lo, hi = p["ci95"]
        interval = "unbounded" if lo is None or hi is None else f"[{lo:.4g}, {hi:.4g}]"
        fitted.setdefault(m.group(1), []).append((m.group(2), m.group(3), p["fitted"], interval))
    note = (f"# Calibrated: the contact geometry below is fitted by `ahtsim calibrate {src_file}` to the thesis's\n"
            f"# published peaks (docs/calibration.md), written by scripts/calibrated-models.py from\n"
            f"# {os.path.relpath(os.path.abspath(result_path), repo)}; every other number is {base}'s.\n")
    text = re.sub(r'^name = "' + re.escape(base) + '"$', f'name = "{base}-calibrated"', text, count=1, flags=re.M)
    text = re.sub(r'^(description = ".*)"$', r'\1; contact geometry calibrated to thesis Fig. 6.5"', text, count=1, flags=re.M)
    text = re.sub(r"^(format = )", note + r"\1", text, count=1, flags=re.M)
    for start, end, name in reversed(surface_blocks(text)):
        if name not in fitted:
            continue
        block = text[start:end]
        says = []
        for what, index, value, interval in fitted[name]:
            if what == "radius_m":
                block, n = re.subn(r"^radius_m = [^\n]+$", f"radius_m = {fmt(value)}", block, count=1, flags=re.M)
                says.append(f"R = {fmt(value)} m (95 % {interval})")
            else:
                m = re.search(r"position_m = \[([^\]]+)\]", block)
                xyz = [float(v) for v in m.group(1).split(",")]
                xyz[int(index)] = value
                block = block[:m.start(1)] + ", ".join(fmt(v) for v in xyz) + block[m.end(1):]
                says.append(f"position_m[{index}] = {fmt(value)} m (95 % {interval})")
            if n == 0 if what == "radius_m" else False:
                sys.exit(f"calibrated-models: {base}: surface {name} has no radius_m")
        block = re.sub(r'^source = "[^"]*"$',
                       f'source = "calibration {src_file} (ahtsim calibrate): {"; ".join(says)}; the rest as SPEC §11.1"',
                       block, count=1, flags=re.M)
        text = text[:start] + block + text[end:]
    return text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("result")
    ap.add_argument("--repo", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    with open(a.result) as f:
        result = json.load(f)
    stale = False
    for base in AGES:
        with open(os.path.join(a.repo, "models", base + ".toml")) as f:
            text = calibrated(f.read(), base, result, a.result, os.path.abspath(a.repo))
        out = os.path.join(a.repo, "models", base + "-calibrated.toml")
        if a.check:
            current = open(out).read() if os.path.exists(out) else ""
            if current != text:
                print(f"calibrated-models: {out} is not what {a.result} gives: run python3 scripts/calibrated-models.py {a.result}",
                      file=sys.stderr)
                stale = True
        else:
            with open(out + ".tmp", "w") as f:
                f.write(text)
            os.replace(out + ".tmp", out)
            print(f"wrote {out}")
    sys.exit(1 if stale else 0)


if __name__ == "__main__":
    main()
