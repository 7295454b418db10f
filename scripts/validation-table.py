#!/usr/bin/env python3
"""Makes docs/validation.md, ahtsim's figures beside every published number it can be compared
with, from docs/validation-data.toml (the published values, their sources, the commands that
produce ahtsim's figures and how to read them from the outputs).

  python3 scripts/validation-table.py --ahtsim build/ahtsim [--run-slow | --slow-outputs DIR] [--check | --write]

Runs the data file's cheap runs (and with --run-slow its slow ones: the 3000-trial studies
and fits) in a fresh temporary folder laid out as a clone (examples/, models/, shakers/), with
`ahtsim` the given binary, then formats each row. Slow rows not run show the value recorded in
the data file, marked "(recorded)". --check: exit 1 when docs/validation.md differs from what
would be written (the CTest Docs.ValidationTableCurrent); --write: write it (atomically);
neither: print it. Exit 2 on a bad data file (naming the row and field)."""
import argparse, json, math, os, re, shutil, sqlite3, subprocess, sys, tempfile, tomllib

PEAK = {"alpha": "peak_angular_acceleration_rad_per_s2", "omega": "peak_angular_velocity_rad_per_s"}
THRESHOLD_KEY = {"alpha": "alpha_rad_per_s2", "omega": "omega_rad_per_s"}


class DataError(Exception):
    pass


def json_path(doc, path, where):
    cur = doc
    for seg in re.findall(r"[^.\[]+(?:\[[^\]]*\])?", path):
        m = re.fullmatch(r"([A-Za-z0-9_]+)(?:\[(?:(\d+)|([A-Za-z0-9_]+)=([^\]]+))\])?", seg)
        if not m:
            raise DataError(f"{where}: key '{path}': cannot read segment '{seg}'")
        name, index, k, v = m.groups()
        if not isinstance(cur, dict) or name not in cur:
            raise DataError(f"{where}: key '{path}': no '{name}'")
        cur = cur[name]
        if index is not None:
            cur = cur[int(index)]
        elif k is not None:
            hits = [e for e in cur if isinstance(e, dict) and str(e.get(k)) == v]
            if len(hits) != 1:
                raise DataError(f"{where}: key '{path}': {len(hits)} elements with {k} = {v}")
            cur = hits[0]
    return cur


class Studies:
    """Reads study stores (SQLite, format ahtsim-store/3) and the thresholds JSON."""

    def __init__(self, folder):
        self.folder = folder
        self._thresholds = None

    def threshold(self, age, region, peak, where):
        if self._thresholds is None:
            with open(os.path.join(self.folder, "thresholds.json")) as f:
                self._thresholds = json.load(f)
        return json_path(self._thresholds, f"thresholds[age={age}].{region}.{THRESHOLD_KEY[peak]}", where)

    def rows(self, store, columns, within_strength, where):
        path = os.path.join(self.folder, store)
        if not os.path.exists(path):
            raise DataError(f"{where}: store {store} was not made by the runs")
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        sql = f"SELECT {', '.join(columns)} FROM trials WHERE status = 'ok'"
        if within_strength:
            sql += " AND within_strength = 1"
        out = db.execute(sql).fetchall()
        db.close()
        return out

    def inputs(self, store, variable, where):
        db = sqlite3.connect(f"file:{os.path.join(self.folder, store)}?mode=ro", uri=True)
        pos = db.execute("SELECT position FROM variables WHERE name = ?", (variable,)).fetchone()
        if pos is None:
            raise DataError(f"{where}: store {store} has no random variable '{variable}'")
        rows = db.execute(f"SELECT t.trial, i.value, t.{PEAK['alpha']}, t.{PEAK['omega']} FROM trials t JOIN trial_inputs i "
                          "ON i.trial = t.trial WHERE t.status = 'ok' AND i.position = ?", (pos[0],)).fetchall()
        db.close()
        return rows


def pearson(x, y):
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    sxx = sum((a - mx) ** 2 for a in x)
    syy = sum((b - my) ** 2 for b in y)
    return sxy / math.sqrt(sxx * syy)


def measure(m, folder, studies, where):
    kind = m.get("kind")
    ws = bool(m.get("within_strength", False))
    if kind == "json":
        with open(os.path.join(folder, m["file"])) as f:
            return json_path(json.load(f), m["key"], where)
    if kind in ("p_exceed", "max"):
        rows = studies.rows(m["store"], [PEAK[m["peak"]]], ws, where)
        if kind == "max":
            return max(r[0] for r in rows) if rows else float("nan")
        thr = studies.threshold(m["age"], m["region"], m["peak"], where)
        return sum(1 for r in rows if r[0] > thr) / len(rows)
    if kind == "p_region":
        rows = studies.rows(m["store"], [PEAK["alpha"], PEAK["omega"]], ws, where)
        ta = studies.threshold(m["age"], m["region"], "alpha", where)
        tw = studies.threshold(m["age"], m["region"], "omega", where)
        return sum(1 for a, w in rows if a > ta and w > tw) / len(rows)
    if kind == "rho":
        rows = studies.inputs(m["store"], m["variable"], where)
        col = 2 if m["peak"] == "alpha" else 3
        return abs(pearson([r[1] for r in rows], [r[col] for r in rows]))
    if kind == "min_input_exceeding":
        rows = studies.inputs(m["store"], m["variable"], where)
        thr = studies.threshold(m["age"], m["region"], m["peak"], where)
        col = 2 if m["peak"] == "alpha" else 3
        hits = [r[1] for r in rows if r[col] > thr]
        return min(hits) if hits else "-"
    raise DataError(f"{where}: measures: unknown kind '{kind}'")


def fill(template, values, where):
    def derived(match):
        name, spec = match.group(1), match.group(2) or ""
        if name.startswith("ratio"):
            i, j = int(name[5]), int(name[6])
            return format(values[i] / values[j], spec)
        if name.startswith("inside"):
            a, b, c, d = (int(ch) for ch in name[6:10])
            return "inside" if values[a] > values[c] and values[b] > values[d] else "outside"
        return match.group(0)
    try:
        text = re.sub(r"\{((?:ratio\d\d)|(?:inside\d{4}))(?::([^}]*))?\}", derived, template)
        return text.format(*values)
    except (IndexError, ValueError, TypeError) as e:
        raise DataError(f"{where}: ahtsim = '{template}': {e}")


def run_all(data, ahtsim, repo, slow, slow_outputs=None):
    folder = tempfile.mkdtemp(prefix="ahtsim-validation-")
    if slow_outputs:  # the slow runs' outputs, made before (e.g. study stores): linked in, not re-run
        for name in os.listdir(slow_outputs):
            os.symlink(os.path.abspath(os.path.join(slow_outputs, name)), os.path.join(folder, name))
    for d in ("examples", "models", "shakers"):
        shutil.copytree(os.path.join(repo, d), os.path.join(folder, d))
    done = set()
    bindir = os.path.join(folder, ".bin")
    os.mkdir(bindir)
    os.symlink(os.path.abspath(ahtsim), os.path.join(bindir, "ahtsim"))
    env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))
    for r in data["run"]:
        if r["cost"] == "slow" and slow_outputs:
            done.add(r["id"])
            continue
        if r["cost"] == "slow" and not slow:
            continue
        for c in r["commands"]:
            p = subprocess.run(c, shell=True, cwd=folder, env=env)
            if p.returncode != 0:
                sys.exit(f"validation-table: run '{r['id']}': '{c}' failed with exit code {p.returncode}")
        done.add(r["id"])
    return folder, done


def table(data, folder, done):
    studies = Studies(folder)
    costs = {r["id"]: r["cost"] for r in data["run"]}
    groups = []
    for n, row in enumerate(data["row"], 1):
        where = f"docs/validation-data.toml: row {n} ({row.get('quantity', '?')})"
        for key in ("group", "quantity", "published", "source", "run", "command", "measures", "ahtsim", "difference"):
            if key not in row:
                raise DataError(f"{where}: missing '{key}'")
        if row["run"] not in costs:
            raise DataError(f"{where}: run = '{row['run']}' is not a [[run]] id")
        if row["run"] in done:
            value = fill(row["ahtsim"], [measure(m, folder, studies, where) for m in row["measures"]], where)
        else:
            if "recorded" not in row:
                raise DataError(f"{where}: a slow row needs 'recorded' (and 'recorded_with')")
            value = row["recorded"] if row["recorded"] == "not run" else f"{row['recorded']} (recorded)"
        if not groups or groups[-1][0] != row["group"]:
            groups.append((row["group"], []))
        groups[-1][1].append((row, value))
    return groups


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def page(groups, data):
    out = ["# Validation: ahtsim beside the published numbers", "",
           "<!-- Generated by scripts/validation-table.py from docs/validation-data.toml; do not edit by hand. -->", "",
           "Every published number ahtsim can be compared with: the thesis (Lintern 2013, Chapters 3–6,",
           "Appendices C–E) and the surrogate and model studies it compares with (Duhaime et al. 1987,",
           "Cory & Jones 2003, Prange et al. 2003, Wolfson et al. 2005), **as the thesis quotes them**.",
           "Each row gives the published figure and its source (section, figure or table: the thesis",
           "text in `../shared/seed` has no page numbers), ahtsim's figure with the shipped (SPEC) models,",
           "the command that reproduces it, and the reason for any difference. The geometry the thesis",
           "did not print (contact spheres, the T2–grip offset, the kinetic filter's torso box) is",
           "[assumption] in SPEC §5.2, §5.3 and §11.1, so agreement is expected in magnitude and trend,",
           "not digit for digit (SPEC §12).", "",
           "Rows marked *(recorded)* come from 3000-trial studies or fits (minutes on two cores): their",
           "value is the one recorded in `docs/validation-data.toml` with the ahtsim that made it",
           "(`recorded_with`); the others are computed each time the page is made, and the CTest",
           "`Docs.ValidationTableCurrent` fails when this page differs from what the script makes now.",
           "To remake it, from the repository root after a build:", "",
           "<!-- docs-test: skip (regenerates this page: the slow rows take minutes) -->",
           "```bash",
           "python3 scripts/validation-table.py --ahtsim build/ahtsim --write              # cheap rows",
           "python3 scripts/validation-table.py --ahtsim build/ahtsim --run-slow          # print, studies included",
           "```", ""]
    for title, rows in groups:
        out += [f"## {title}", "", "| quantity | published | source | ahtsim (SPEC models) | command | difference |",
                "|---|---|---|---|---|---|"]
        for row, value in rows:
            out.append("| " + " | ".join(cell(x) for x in (row["quantity"], row["published"], row["source"], value,
                                                          f"`{row['command']}`", row["difference"])) + " |")
        out.append("")
    recorded = [(row, value) for _, rows in groups for row, value in rows if value.endswith("(recorded)")]
    if recorded:
        out += ["## Where the recorded rows come from", "", "| quantity | made by |", "|---|---|"]
        out += [f"| {cell(row['quantity'])} | {cell(row.get('recorded_with', '?'))} |" for row, _ in recorded]
        out.append("")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ahtsim", required=True)
    ap.add_argument("--repo", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--run-slow", action="store_true")
    ap.add_argument("--slow-outputs", metavar="DIR",
                    help="take the slow runs' outputs (study stores e-4.5mo.sqlite, ...) from DIR instead of running them")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--check", action="store_true")
    g.add_argument("--write", action="store_true")
    a = ap.parse_args()
    data_file = os.path.join(a.repo, "docs", "validation-data.toml")
    md_file = os.path.join(a.repo, "docs", "validation.md")
    try:
        with open(data_file, "rb") as f:
            data = tomllib.load(f)
        if data.get("format") != "ahtsim-validation/1":
            raise DataError(f"{data_file}: format = '{data.get('format')}': expected 'ahtsim-validation/1'")
        folder, done = run_all(data, a.ahtsim, a.repo, a.run_slow, a.slow_outputs)
        try:
            text = page(table(data, folder, done), data) + "\n"
        finally:
            shutil.rmtree(folder, ignore_errors=True)
    except (DataError, tomllib.TOMLDecodeError, KeyError) as e:
        print(f"validation-table: error: {e}", file=sys.stderr)
        sys.exit(2)
    if a.check:
        current = open(md_file).read() if os.path.exists(md_file) else ""
        if current != text:
            import difflib
            sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), text.splitlines(True), md_file, "generated"))
            print(f"validation-table: {md_file} is not current: run python3 scripts/validation-table.py --ahtsim BINARY --write",
                  file=sys.stderr)
            sys.exit(1)
        print(f"validation-table: {md_file} is current")
    elif a.write:
        tmp = md_file + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, md_file)
        print(f"wrote {md_file}")
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
