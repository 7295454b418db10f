#!/usr/bin/env python3
"""The per-age rare-event table and the Sobol' table of docs/rare-events.md.

Runs rows: writes one study file per row (from examples/rare-event/r-subset-omega-sdh-4.5mo.toml:
design (d) variables, the age's model and thresholds, a method and an event), runs `ahtsim study
run` on each into its own store under --out (a rerun reuses every stored evaluation):

    python3 scripts/rare-event-table.py --ahtsim build/ahtsim --out out/rare-table --threads 2 \
        --rows 4.5mo:omega:1:subset:1000

Records results: --record copies what the summary.json files under --out say (every row, and a
Sobol' study's summary.json given with --sobol) and the crude counts of --crude AGE=CSV (`ahtsim
study export` of that age's design (e) store) into docs/rare-events-data.json, replacing the
entries of the same name:

    python3 scripts/rare-event-table.py --ahtsim build/ahtsim --out out/rare-table --record \
        --crude 4.5mo=trials.csv --sobol ahtsim-out/studies/s-sobol-4.5mo.summary.json

Writes the page: --write puts the tables made from docs/rare-events-data.json between the
page's markers; --check exits 1 when the page is not what --write would make (CTest
Docs.RareEventTableCurrent); --print prints the tables.

Crude rows: the sampled design (e) studies (examples/studies/e-filtered-*.toml, N = 3000) give,
per trial, the peaks and the shaker's peak torques, so the joint events "over the threshold and
within strength x s" are counted for s = 1 and 2 from one store, with the torque limits of the
shaker file (thesis Table 6.7) x s; the f-strength-20 studies hold the same trials (same seed,
only strength_factor differs).

A row is AGE:EVENT:FILTER:METHOD:TRIALS with AGE newborn|4.5mo|12mo, EVENT omega|alpha|region
(peak |omega| or |alpha| over the age's SDH threshold, or inside the SDH region; SPEC §7),
FILTER 0 (unfiltered) or the strength factor of the kinetic filter as a conjunct (SPEC §5.3),
METHOD one of study/rare_event.h's, TRIALS the study file's budget (per level for subset and
NAIS; unused by FORM/SORM).
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tomllib

EVENTS = {
    "omega": 'output = "peak_angular_velocity_rad_per_s"\nthreshold = "sdh"',
    "alpha": 'output = "peak_angular_acceleration_rad_per_s2"\nthreshold = "sdh"',
    "region": 'region = "sdh"',
}
AGES = {"newborn": "infant-newborn", "4.5mo": "infant-4.5mo", "12mo": "infant-12mo"}


def binomial_cdf(k, n, p):
    """P(X <= k) for X ~ Binomial(n, p), summed in logs."""
    if p <= 0:
        return 1.0
    if p >= 1:
        return 1.0 if k >= n else 0.0
    total = 0.0
    for i in range(k + 1):
        total += math.exp(math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1) + i * math.log(p) + (n - i) * math.log1p(-p))
    return min(1.0, total)


def clopper_pearson(k, n, confidence=0.95):
    """The exact interval (Clopper & Pearson 1934) by bisection on the binomial tails."""
    a = (1 - confidence) / 2

    def solve(f):
        lo, hi = 0.0, 1.0
        for _ in range(100):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if f(mid) else (lo, mid)
        return (lo + hi) / 2

    lower = 0.0 if k == 0 else solve(lambda p: 1 - binomial_cdf(k - 1, n, p) < a)
    upper = 1.0 if k == n else solve(lambda p: binomial_cdf(k, n, p) > a)
    return lower, upper


def shaker_limits(repo):
    """The torque limits of the shaker file the rare-event studies use (thesis Table 6.7)."""
    with open(os.path.join(repo, "shakers/adult-male-50th.toml"), "rb") as f:
        return tomllib.load(f)["torque_limits"]


def crude_counts(ahtsim, repo, age, csv_path):
    """Crude counts of every event x filter from one design (e) store's export."""
    th = json.loads(subprocess.run([ahtsim, "thresholds", "--age", age, "--json"], check=True, capture_output=True, text=True).stdout)
    sdh = th["thresholds"][0]["sdh"]
    with open(os.path.join(repo, "shakers/adult-male-50th.toml"), "rb") as f:
        limits = tomllib.load(f)["torque_limits"]
    with open(csv_path, newline="", encoding="utf-8") as f:
        trials = list(csv.DictReader(f))

    def ratio(t):
        return max(max(float(t[f"peak_positive_torque_{j}_Nm"]) / limits[j]["positive_Nm"],
                       float(t[f"peak_negative_torque_{j}_Nm"]) / limits[j]["negative_Nm"]) for j in ("shoulder", "elbow", "wrist"))

    def over(t, event):
        if t["status"] != "ok":
            return False
        w, a = float(t["peak_angular_velocity_rad_per_s"]), float(t["peak_angular_acceleration_rad_per_s2"])
        return {"omega": w > sdh["omega_rad_per_s"], "alpha": a > sdh["alpha_rad_per_s2"],
                "region": w > sdh["omega_rad_per_s"] and a > sdh["alpha_rad_per_s2"]}[event]

    counts = {event: {str(s): sum(1 for t in trials if over(t, event) and (s == 0 or ratio(t) <= s)) for s in (0, 1, 2)}
              for event in EVENTS}
    within = {str(s): sum(1 for t in trials if t["status"] == "ok" and ratio(t) <= s) for s in (1, 2)}
    # The design's own N = 3000 (SPEC §8) is the entry crude-AGE; a store grown further is another
    # entry, crude-AGE-nN, so both stay in the table.
    n = len(trials)
    return {"name": f"crude-{age}" + ("" if n == 3000 else f"-n{n}"), "age": age, "trials": n,
            "failed": sum(1 for t in trials if t["status"] != "ok"), "counts": counts, "within_strength": within,
            "command": f"ahtsim study run examples/studies/e-filtered-{age}.toml --trials {n} --threads 2"}


def parse_row(text):
    parts = text.split(":")
    if len(parts) not in (5, 6):
        sys.exit(f"rare-event-table: row {text!r}: expected AGE:EVENT:FILTER:METHOD:TRIALS[:SEED]")
    age, event, strength, method, trials = parts[:5]
    seed = None
    if len(parts) == 6:
        try:
            seed = int(parts[5])
        except ValueError:
            sys.exit(f"rare-event-table: row {text!r}: SEED must be a whole number")
        if seed < 0:
            sys.exit(f"rare-event-table: row {text!r}: SEED must be >= 0")
    if age not in AGES:
        sys.exit(f"rare-event-table: row {text!r}: age {age!r} is not one of {', '.join(AGES)}")
    if event not in EVENTS:
        sys.exit(f"rare-event-table: row {text!r}: event {event!r} is not one of {', '.join(EVENTS)}")
    try:
        strength_value = float(strength)
        trials_value = int(trials)
    except ValueError:
        sys.exit(f"rare-event-table: row {text!r}: FILTER must be a number and TRIALS a whole number")
    if strength_value < 0 or trials_value < 1:
        sys.exit(f"rare-event-table: row {text!r}: FILTER must be >= 0 and TRIALS >= 1")
    return age, event, strength_value, method, trials_value, seed


def row_name(age, event, strength, method, trials=None, seed=None, start=False):
    """A row's name (its files' and its entry's in the data file). A repeat of a cell with its
    own seed (a sixth field SEED) is named by its budget and seed as well; a design-point search
    started from a crude trial (--start-from) says so."""
    filt = "unfiltered" if strength == 0 else f"x{strength:g}"
    return f"{method}-{event}-{filt}-{age}" + (f"-n{trials}-seed{seed}" if seed is not None else "") + ("-crude-start" if start else "")


def standard_norm(distributions, x):
    """|u| of a physical point in the standard space of its independent marginals (Normal;
    LogNormal by its own mean and sd, SPEC §8; Uniform), as OpenTURNS's transform maps it."""
    from statistics import NormalDist
    total = 0.0
    for (kind, mean, sd, lower, upper), v in zip(distributions, x):
        if kind == "normal" and sd > 0:
            u = (v - mean) / sd
        elif kind == "lognormal" and sd > 0:
            s2 = math.log1p((sd / mean) ** 2)
            u = (math.log(v) - (math.log(mean) - s2 / 2)) / math.sqrt(s2)
        elif kind == "uniform" and upper > lower:
            u = NormalDist().inv_cdf(min(max((v - lower) / (upper - lower), 1e-15), 1 - 1e-15))
        else:
            u = 0.0
        total += u * u
    return math.sqrt(total)


def sdh_thresholds(ahtsim, age):
    """The age's SDH pair (SPEC §7) as `ahtsim thresholds` gives it: omega_rad_per_s, alpha_rad_per_s2."""
    th = json.loads(subprocess.run([ahtsim, "thresholds", "--age", age, "--json"], check=True, capture_output=True, text=True).stdout)
    return th["thresholds"][0]["sdh"]


def torque_ratio(limits, torques):
    """r = max_j max(τ⁺_j / L⁺_j, τ⁻_j / L⁻_j) of one trial's peak shaker torques (`torques` maps
    the store's column names to N·m) against the shaker file's limits (SPEC §5.3): within
    strength × s iff r ≤ s."""
    return max(max(torques[f"peak_positive_torque_{j}_Nm"] / limits[j]["positive_Nm"],
                   torques[f"peak_negative_torque_{j}_Nm"] / limits[j]["negative_Nm"]) for j in ("shoulder", "elbow", "wrist"))


TORQUE_COLUMNS = [f"peak_{sign}_torque_{j}_Nm" for j in ("shoulder", "elbow", "wrist") for sign in ("positive", "negative")]


def start_point(sdh, store, event, strength=0.0, limits=None):
    """The design-point search's start from a crude store (the age's design (e) study): of its
    trials inside the row's event (SPEC §7 thresholds; with strength s > 0 also within strength
    × s, SPEC §5.3), the one nearest the mean in the standard space, i.e. the most probable event
    point crude found, the best guess of the design point it has. When no trial is inside (the
    filtered events crude never saw), the trial with the largest limit-state value g (the
    margins of study/rare_event_study.h), the one closest to the event. Returns its inputs as a
    TOML inline table, the trial, |u|, g and whether it is inside the event."""
    import sqlite3
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    variables = db.execute("SELECT name, distribution, mean, sd, lower, upper FROM variables ORDER BY position").fetchall()
    inputs = {}
    for trial, position, value in db.execute("SELECT trial, position, value FROM trial_inputs"):
        inputs.setdefault(trial, [0.0] * len(variables))[position] = value
    columns = ["trial", "peak_angular_velocity_rad_per_s", "peak_angular_acceleration_rad_per_s2"] + (TORQUE_COLUMNS if strength else [])
    best, closest = None, None
    for row in db.execute(f"SELECT {', '.join(columns)} FROM trials WHERE status = 'ok'"):
        trial, w, a = row[:3]
        mw, ma = w / sdh["omega_rad_per_s"] - 1, a / sdh["alpha_rad_per_s2"] - 1
        m = {"omega": mw, "alpha": ma, "region": min(mw, ma)}[event]
        if strength:
            m = min(m, 1 - torque_ratio(limits, dict(zip(columns[3:], row[3:]))) / strength)
        if m > 0:
            u = standard_norm([v[1:] for v in variables], inputs[trial])
            if best is None or u < best[1]:
                best = (trial, u, m)
        elif closest is None or m > closest[2]:
            closest = (trial, None, m)
    db.close()
    inside = best is not None
    if not inside:
        if closest is None:
            sys.exit(f"rare-event-table: {store}: no successful trial to start the search for the event {event} from")
        best = (closest[0], standard_norm([v[1:] for v in variables], inputs[closest[0]]), closest[2])
    x = inputs[best[0]]
    table = "{ " + ", ".join(f'"{v[0]}" = {x[i]!r}' for i, v in enumerate(variables)) + " }"
    return table, best[0], best[1], best[2], inside


def study_text(template, age, event, strength, method, trials, max_levels=None, seed=None, start=None, max_search=None):
    name = row_name(age, event, strength, method, trials, seed, start is not None)
    text = re.sub(r"^# ahtsim study: .*$", f"# ahtsim study: row {name} of scripts/rare-event-table.py", template, count=1, flags=re.M)
    text = re.sub(r'(?m)^name = "[^"]*"', f'name = "rare-event table: {name}"', text, count=1)
    text = re.sub(r'(?m)^model = "[^"]*"', f'model = "{AGES[age]}"', text, count=1)
    text = re.sub(r'(?m)^age = "[^"]*"', f'age = "{age}"', text, count=1)
    text = re.sub(r'(?m)^method = "[^"]*"', f'method = "{method}"', text, count=1)
    text = re.sub(r'(?m)^trials = .*$', f"trials = {trials}", text, count=1)
    event_block = "[event]\n" + EVENTS[event] + ("\nfilter = true\n" if strength else "\nfilter = false\n")
    if strength:
        event_block += f"[kinetic_filter]\nstrength_factor = {strength!r}\n"
    text = re.sub(r"(?ms)^\[event\]\n.*?(?=^\[\[random\]\])", event_block + "\n", text)
    if seed is not None:
        text = re.sub(r"(?m)^seed = .*$", f"seed = {seed}", text, count=1)
    options = []
    if max_levels and method == "subset":
        options.append(f"max_levels = {max_levels}   # stop after this many levels: a bound if none reached g = 0")
    if max_search and method in ("form", "sorm", "importance"):
        options.append(f"max_design_point_evaluations = {max_search}   # the design-point search's own calls of g")
    if start is not None:
        table, trial, u, margin, inside, source = start
        options.append(f"# the crude trial {trial} of {source} (margin {margin:.4g}, |u| {u:.4g}): "
                       + ("of its trials in the event, the nearest the mean" if inside else
                          "none of its trials is in the event; the one of largest g, the nearest the event"))
        options.append(f"design_point_start = {table}")
    if options:
        text += "\n[method_options]\n" + "\n".join(options) + "\n"
    return name, text


def seed_store(source, store, name, text):
    """A new row's store as a copy of `source` (a row of the same design, model, accuracy and
    event) under this row's study name and text, without its result: ahtsim then reuses every
    evaluation at a point it asks for again (keyed by the point's bits), so FORM, SORM and
    importance sampling, whose design-point search is deterministic, share one search."""
    import shutil
    import sqlite3
    shutil.copyfile(source, store + ".tmp")
    db = sqlite3.connect(store + ".tmp")
    with db:
        db.execute("UPDATE meta SET value = ? WHERE key = 'study_name'", (name,))
        db.execute("UPDATE meta SET value = ? WHERE key = 'study_file'", (text,))
        db.execute("DELETE FROM meta WHERE key IN ('rare_event_result', 'sobol_result')")
    db.close()
    os.replace(store + ".tmp", store)


EVENT_WORDS = {"omega": "ω > SDH", "alpha": "α > SDH", "region": "inside SDH"}
AGE_ORDER = {"4.5mo": 0, "newborn": 1, "12mo": 2}
METHOD_ORDER = {m: i for i, m in enumerate(["crude", "subset", "nais", "importance", "form", "sorm", "lhs", "sobol-sequence"])}


def start_note(r):
    """The FORM row's words on where its design-point search started."""
    start = r.get("design_point_start")
    if not start:
        return ""
    if start.get("in_event", True):
        return ", search from crude trial %d" % start["trial"]
    return ", search from crude trial %d: none in the event, the largest g, %.3g" % (start["trial"], start["margin"])


def record_row(j):
    """The table's fields of one rare-event summary.json."""
    prov = j["provenance"]
    event_text = j["event"]
    strength = float(event_text.rsplit("x", 1)[1]) if " within strength" in event_text else 0.0
    head = event_text.split(" and within")[0]
    event = "region" if head.startswith("inside") or "region" in head else \
        "omega" if "angular_velocity" in head else "alpha" if "angular_acceleration" in head else head
    text = prov["study"].get("text", "")
    trials = re.search(r"(?m)^trials = (\d+)", text)
    levels = re.search(r"(?m)^max_levels = (\d+)", text)
    search = re.search(r"(?m)^max_design_point_evaluations = (\d+)", text)
    seed = re.search(r"(?m)^seed = (\d+)", text)
    started = re.search(r"(?m)^# the crude trial (\d+) of (\S+) \(margin ([-0-9.e+]+), \|u\| ([0-9.e+-]+)\)", text)
    outside_start = bool(started) and "none of its trials is in the event" in text
    # The row's name is its study's (scripts/rare-event-table.py names each study after its row).
    name = prov["study"]["name"].removeprefix("rare-event table: ")
    repeat = name.endswith(f"-seed{seed.group(1)}") if seed else False
    row = {"name": name, "age": prov["age"], "event": event,
           "strength_factor": strength, "method": j["method"], "event_text": event_text,
           "probability": j["probability"], "interval_95": j["interval_95"],
           "coefficient_of_variation": j["coefficient_of_variation"], "simulations": j["simulations"],
           "failed_evaluations": j["failed_evaluations"], "reliability_index": j["reliability_index"],
           "form_probability": j.get("form_probability"),
           "design_point_evaluations": (j.get("design_point_search") or {}).get("evaluations"),
           "seed": prov["seed"], "accuracy": prov["accuracy"], "engine": prov["engine"], "duration_s": prov["duration_s"],
           "ahtsim_version": prov["ahtsim_version"], "study": prov["study"]["name"]}
    if j.get("levels"):
        row["levels"] = j["levels"]
    if j.get("upper_bound") is not None:
        row["upper_bound"] = j["upper_bound"]
    if repeat:
        row["repeat"] = {"trials": int(trials.group(1)), "seed": int(seed.group(1))}
    if started:
        row["design_point_start"] = {"trial": int(started.group(1)), "store": started.group(2), "margin": float(started.group(3)),
                                     "standard_norm": float(started.group(4))}
        if outside_start:
            row["design_point_start"]["in_event"] = False
    if j.get("design_point_search"):
        row["design_point_search"] = j["design_point_search"]
        row["design_point"] = j.get("design_point")
    # The command that makes this row (the study text says the budget, the level limit, the seed and the start).
    spec = f"{prov['age']}:{event}:{strength:g}:{j['method']}:{trials.group(1) if trials else '?'}" + (f":{seed.group(1)}" if repeat else "")
    row["command"] = ("python3 scripts/rare-event-table.py --ahtsim ahtsim --out out/rare-table --threads 2"
                      + (f" --max-levels {levels.group(1)}" if levels else "")
                      + (f" --max-search {search.group(1)}" if search else "")
                      + (f" --start-from {prov['age']}=ahtsim-out/studies/{started.group(2)}" if started else "")
                      + (f" --reuse out/rare-table/{name.replace('sorm-', 'importance-', 1)}.sqlite"
                         if j["method"] == "sorm" and j.get("reused_evaluations") else "")
                      + f" --rows {spec}")
    return row


def record_sobol(j):
    prov = j["provenance"]
    outputs = {name: [{k: r[k] for k in ("variable", "first_order", "first_order_interval_95", "total_order",
                                          "total_order_interval_95", "abs_pearson_rho") if k in r} for r in rows]
               for name, rows in j["outputs"].items()}
    return {"name": f"sobol-{prov['age']}-{j['estimator']}-N{j['base_size']}", "age": prov["age"], "estimator": j["estimator"], "base_size": j["base_size"],
            "simulations": j["simulations"], "failed_evaluations": j.get("failed_evaluations"),
            "seed": prov["seed"], "accuracy": prov["accuracy"], "engine": prov["engine"],
            "ahtsim_version": prov["ahtsim_version"], "study": prov["study"]["name"], "outputs": outputs}


def g3(x):
    return f"{x:.3g}"


def crude_cells(data):
    """(age, event, strength) -> the crude rows of that cell: (k, n, failed, label), the N = 3000
    counts of a design (e) store and any larger crude run of the rare-event table."""
    cells = {}
    for c in data.get("crude", []):
        for event in EVENTS:
            for s in ("0", "1", "2"):
                cells.setdefault((c["age"], event, int(s)), []).append((c["counts"][event][s], c["trials"], c["failed"], "crude"))
    for r in data.get("rows", []):
        if r["method"] == "crude":
            n = r["simulations"]
            cells.setdefault((r["age"], r["event"], int(r["strength_factor"])), []).append(
                (round(r["probability"] * n), n, r["failed_evaluations"], f"crude, N = {n}"))
    return cells


def verdict(r, crude):
    """Does row r agree with crude Monte Carlo of its cell? Agreement is overlap of the
    method's interval (subset: ±2 CoV; FORM and SORM: the point) with crude's Clopper–Pearson
    interval; where crude finds no event it bounds the probability, and the method must lie below."""
    if not crude:
        return "no crude"
    k, n = max(((k, n) for k, n, _, _ in crude), key=lambda x: x[1])  # the largest crude run
    lo, hi = clopper_pearson(k, n)
    if r.get("upper_bound") is not None:
        return f"bound only; crude ≤ {g3(hi)}"
    p = r["probability"]
    if p == 0 and r["method"] not in ("form", "sorm"):
        # None of its samples fell in the event (importance sampling around a point off the
        # surface): 0 [0, 0] is no estimate and bounds nothing, so it cannot agree or disagree.
        return "no estimate: none of its samples in the event"
    if r["interval_95"] is not None:
        a, b = r["interval_95"]
    elif r["coefficient_of_variation"] is not None:
        a, b = p * (1 - 2 * r["coefficient_of_variation"]), p * (1 + 2 * r["coefficient_of_variation"])
    else:
        a = b = p
    if k == 0:
        return f"yes (crude 0 of {n}: ≤ {g3(hi)})" if a <= hi else f"no: above crude's ≤ {g3(hi)}"
    if b < lo:
        return f"no: below crude's [{g3(lo)}, {g3(hi)}]"
    if a > hi:
        return f"no: above crude's [{g3(lo)}, {g3(hi)}]" + (" (no error measure)" if a == b else "")
    return "yes"


def search_note(r):
    """|g| at the design point where the row has it: 0 on the surface g = 0, so a search that
    ended off it (a non-smooth g) shows."""
    d = r.get("design_point_search")
    return f", \\|g\\| {d['constraint_error']:.2g} at its end" if d else ""


def method_label(r):
    """The method cell: a repeat says its budget per level and seed, a search its start."""
    label = r["method"]
    if r.get("repeat"):
        label += f" (N {r['repeat']['trials']}, seed {r['repeat']['seed']})"
    if r.get("design_point_start"):
        label += f" ({start_note(r).removeprefix(', ')})"
    return label


def rare_table(data):
    out = ["| age | event | filter | method | estimate | interval or CoV | simulations (failed) | β | agrees with crude? |",
           "|---|---|---|---|---|---|---|---|---|"]
    lines = []
    cells = crude_cells(data)
    for c in data.get("crude", []):
        n = c["trials"]
        for event in EVENTS:
            for s in ("0", "1", "2"):
                k = c["counts"][event][s]
                lo, hi = clopper_pearson(k, n)
                filt = "unfiltered" if s == "0" else f"× {s}"
                agree = ""
                smaller = [(k0, n0) for k0, n0, _, _ in cells.get((c["age"], event, int(s)), []) if n0 < n]
                if smaller:  # a grown store against the design's N = 3000 of the same trials' start
                    k0, n0 = max(smaller, key=lambda x: x[1])
                    lo0, hi0 = clopper_pearson(k0, n0)
                    agree = f"yes (with N = {n0})" if lo <= hi0 and lo0 <= hi else f"no (with N = {n0})"
                lines.append(((AGE_ORDER.get(c["age"], 9), list(EVENTS).index(event), int(s), 0, n),
                              f"| {c['age']} | {EVENT_WORDS[event]} | {filt} | crude | {g3(k / n)} ({k} of {n}) | "
                              f"[{g3(lo)}, {g3(hi)}] | {n} ({c['failed']}) | |" + (f" {agree} |" if agree else " |")))
    for r in data.get("rows", []):
        cell = (r["age"], r["event"], int(r["strength_factor"]))
        filt = "unfiltered" if not r["strength_factor"] else f"× {r['strength_factor']:g}"
        event = EVENT_WORDS.get(r["event"], r["event"])
        order = (AGE_ORDER.get(r["age"], 9), list(EVENTS).index(r["event"]) if r["event"] in EVENTS else 9, int(r["strength_factor"]))
        if r["method"] == "crude":  # a larger crude run: counted, with its Clopper–Pearson interval
            n = r["simulations"]
            k = round(r["probability"] * n)
            lo, hi = clopper_pearson(k, n)
            others = [c for c in cells.get(cell, []) if c[1] != n]
            agree = ""
            if others:
                k0, n0 = others[0][0], others[0][1]
                lo0, hi0 = clopper_pearson(k0, n0)
                agree = "yes (with N = %d)" % n0 if lo <= hi0 and lo0 <= hi else "no (with N = %d)" % n0
            lines.append((order + (0, n), f"| {r['age']} | {event} | {filt} | crude | {g3(r['probability'])} ({k} of {n}) | "
                                          f"[{g3(lo)}, {g3(hi)}] | {n} ({r['failed_evaluations']}) | | {agree} |"))
            continue
        if r.get("upper_bound") is not None:
            levels = r.get("levels") or []
            estimate = f"≤ {g3(r['upper_bound'])} (bound)"
            err = (f"CoV {g3(r['coefficient_of_variation'])} of P(g > {levels[-1]['threshold']:.3g}), level {len(levels)}"
                   if levels else f"CoV {g3(r['coefficient_of_variation'])}")
        else:
            estimate = g3(r["probability"])
            if r["interval_95"] is not None:
                err = f"[{g3(r['interval_95'][0])}, {g3(r['interval_95'][1])}]"
            elif r["coefficient_of_variation"] is not None:
                err = f"CoV {g3(r['coefficient_of_variation'])}"
            else:
                err = "none"
        beta = "" if r["reliability_index"] is None else f"{r['reliability_index']:.3f}"
        lines.append((order + (1 + METHOD_ORDER.get(r["method"], 99), 0),
                      f"| {r['age']} | {event} | {filt} | {method_label(r)} | {estimate} | {err} | "
                      f"{r['simulations']} ({r['failed_evaluations']}) | {beta} | {verdict(r, cells.get(cell))} |"))
        if r["method"] == "importance" and r.get("form_probability") is not None:  # FORM at the same design point
            form = dict(r, probability=r["form_probability"], interval_95=None, coefficient_of_variation=None)
            lines.append((order + (1 + METHOD_ORDER["form"], 0),
                          f"| {r['age']} | {event} | {filt} | form (importance's design point{start_note(r)}) | {g3(r['form_probability'])} | none | "
                          f"{r['design_point_evaluations']} (search{search_note(r)}) | {beta} | {verdict(form, cells.get(cell))} |"))
    out += [text for _, text in sorted(lines, key=lambda x: x[0])]
    commands = sorted({r["command"] for r in data.get("crude", []) + data.get("rows", []) if r.get("command")})
    if commands:
        out += ["", "Each row of a method other than the N = 3000 crude one is made by (the script writes the row's "
                "study file and runs `ahtsim study run` on it; every store resumes):", "",
                "<!-- docs-test: skip (each row is thousands of 5-s trials) -->", "```bash"] + commands + ["```"]
    notes = [f"{c['age']}: {c['within_strength']['1']} (× 1) and {c['within_strength']['2']} (× 2) of {c['trials']}"
             for c in sorted(data.get("crude", []), key=lambda c: AGE_ORDER.get(c["age"], 9))]
    if notes:
        out += ["", "Trials within strength in the crude studies: " + "; ".join(notes) + "."]
    return "\n".join(out)


def sobol_table(data):
    out = []
    for sob in data.get("sobol", []):
        out += [f"{sob['age']}, {sob['estimator']} estimator, N = {sob['base_size']}: {sob['simulations']} simulations "
                f"({sob['failed_evaluations']} failed, counted as 0); accuracy {sob['accuracy']:g}, engine {sob['engine']}, "
                f"seed {sob['seed']}. Bootstrap 95 % intervals; |ρ| over the design's 2N independent points. Variables "
                "whose total index is below 0.05 for every output are left out; rows by total index.", ""]
        names = list(sob["outputs"])
        keep = [r["variable"] for r in sob["outputs"][names[0]]
                if any(next(x for x in sob["outputs"][n] if x["variable"] == r["variable"])["total_order"] >= 0.05 for n in names)]
        for n in names:
            rows = sorted(sob["outputs"][n], key=lambda r: -r["total_order"])
            out += [f"**{n}**", "", "| variable | first order [95 %] | total [95 %] | \\|ρ\\| |", "|---|---|---|---|"]
            for r in rows:
                if r["variable"] not in keep:
                    continue
                f, t = r["first_order_interval_95"], r["total_order_interval_95"]
                rho = r.get("abs_pearson_rho")
                out.append(f"| {r['variable']} | {r['first_order']:.2f} [{f[0]:.2f}, {f[1]:.2f}] | "
                           f"{r['total_order']:.2f} [{t[0]:.2f}, {t[1]:.2f}] | {'' if rho is None else f'{rho:.3f}'} |")
            out.append("")
    return "\n".join(out).rstrip("\n")


def inspect_levels(ahtsim, store):
    """Per level of a subset store (its evaluations in order, `simulations / levels` each): the
    failed trials, the damping's mean and the share below 0.1 (2 sd under the Normal(0.2, 0.05)
    of thesis Table 6.6: where the chains walk when α rises as damping falls), and the largest
    peaks; printed, for docs/rare-events.md."""
    import sqlite3
    import tempfile
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    row = db.execute("SELECT value FROM meta WHERE key = 'rare_event_result'").fetchone()
    db.close()
    if row is None:
        sys.exit(f"rare-event-table: {store}: no rare-event result in the store")
    result = json.loads(row[0])
    levels = result.get("levels") or []
    if not levels:
        sys.exit(f"rare-event-table: {store}: not a subset result (no levels)")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "trials.csv")
        subprocess.run([ahtsim, "study", "export", store, "--out", out], check=True, capture_output=True)
        with open(out, newline="", encoding="utf-8") as f:
            trials = list(csv.DictReader(f))
    n = len(trials) // len(levels)
    print(f"{store}: {result['event']}: {len(trials)} evaluations, {len(levels)} levels of {n}")
    print("level  threshold  P(g>threshold)  failed  damping mean  damping<0.1  max omega  max alpha")
    for k, level in enumerate(levels):
        part = trials[k * n:(k + 1) * n]
        ok = [t for t in part if t["status"] == "ok"]
        damping = [float(t["damping"]) for t in part]
        w = max((float(t["peak_angular_velocity_rad_per_s"]) for t in ok), default=float("nan"))
        a = max((float(t["peak_angular_acceleration_rad_per_s2"]) for t in ok), default=float("nan"))
        print(f"{k + 1:5d}  {level['threshold']:9.4f}  {level['probability']:14.3g}  {len(part) - len(ok):6d}  "
              f"{sum(damping) / len(damping):12.3f}  {sum(d < 0.1 for d in damping):11d}  {w:9.2f}  {a:9.0f}")


def self_test():
    """Checks standard_norm against the marginals' closed forms and start_point on a small
    store (CTest Scripts.RareEventTableSelfTest); exits 1 on a failure."""
    import sqlite3
    import tempfile
    from statistics import NormalDist
    failures = []

    def near(what, got, want, tol=1e-9):
        if not abs(got - want) <= tol * max(1.0, abs(want)):
            failures.append(f"{what}: {got!r}, expected {want!r}")

    near("normal", standard_norm([("normal", 2.0, 0.5, 0, 0)], [3.0]), 2.0)
    s2 = math.log1p(0.5 ** 2)  # lognormal of mean 2, sd 1: ln X ~ N(ln 2 − s2/2, s2)
    near("lognormal", standard_norm([("lognormal", 2.0, 1.0, 0, 0)], [math.exp(math.log(2.0) - s2 / 2 + 1.5 * math.sqrt(s2))]), 1.5)
    near("uniform", standard_norm([("uniform", 0, 0, 1.0, 3.0)], [1.0 + 2.0 * NormalDist().cdf(-0.7)]), 0.7)
    near("joint", standard_norm([("normal", 0.0, 1.0, 0, 0), ("normal", 0.0, 2.0, 0, 0)], [3.0, 8.0]), 5.0)
    with tempfile.TemporaryDirectory() as tmp:
        store = os.path.join(tmp, "s.sqlite")
        db = sqlite3.connect(store)
        db.executescript("CREATE TABLE variables(position INTEGER, name TEXT, distribution TEXT, mean REAL, sd REAL, lower REAL, upper REAL);"
                         "CREATE TABLE trials(trial INTEGER, status TEXT, peak_angular_velocity_rad_per_s REAL, peak_angular_acceleration_rad_per_s2 REAL);"
                         "CREATE TABLE trial_inputs(trial INTEGER, position INTEGER, value REAL);")
        db.execute("INSERT INTO variables VALUES (0, 'x', 'normal', 0, 1, 0, 0)")
        # Trial 0 is outside the event, 1 the most extreme event point, 2 the event point nearest
        # the mean, 3 nearer still but failed.
        for trial, status, w, u in ((0, "ok", 40.0, 0.1), (1, "ok", 90.0, 4.0), (2, "ok", 51.0, 2.5), (3, "failed", 60.0, 2.0)):
            db.execute("INSERT INTO trials VALUES (?, ?, ?, 1.0)", (trial, status, w))
            db.execute("INSERT INTO trial_inputs VALUES (?, 0, ?)", (trial, u))
        db.commit()
        db.close()
        table, trial, u, margin, inside = start_point({"omega_rad_per_s": 50.0, "alpha_rad_per_s2": 1e4}, store, "omega")
        if trial != 2 or table != '{ "x" = 2.5 }' or not inside:
            failures.append(f"start_point: trial {trial}, {table}, inside {inside}; expected trial 2, {{ \"x\" = 2.5 }}, inside")
        near("start_point |u|", u, 2.5)
        near("start_point margin", margin, 51.0 / 50.0 - 1)
        # Filtered: each trial's one nonzero torque is the shoulder's positive one, limit 10 N·m.
        # g = min(ω / 50 − 1, 1 − τ / (10 s)).  At s = 1 no trial is inside (trial 1: min(0.8,
        # −0.5); 2: min(0.02, −0.2); 4: min(−0.1, 0.9)); the largest g is trial 4's −0.1, at
        # s = 2 trials 1 (g 0.25) and 2 (g 0.02) are inside and 2 is the nearer the mean.
        limits = {j: {"positive_Nm": 10.0, "negative_Nm": 10.0} for j in ("shoulder", "elbow", "wrist")}
        filtered = os.path.join(tmp, "f.sqlite")
        db = sqlite3.connect(filtered)
        db.executescript("CREATE TABLE variables(position INTEGER, name TEXT, distribution TEXT, mean REAL, sd REAL, lower REAL, upper REAL);"
                         "CREATE TABLE trials(trial INTEGER, status TEXT, peak_angular_velocity_rad_per_s REAL, peak_angular_acceleration_rad_per_s2 REAL, "
                         + ", ".join(f"{c} REAL" for c in TORQUE_COLUMNS) + ");"
                         "CREATE TABLE trial_inputs(trial INTEGER, position INTEGER, value REAL);")
        db.execute("INSERT INTO variables VALUES (0, 'x', 'normal', 0, 1, 0, 0)")
        for trial, status, w, tau, u in ((1, "ok", 90.0, 15.0, 4.0), (2, "ok", 51.0, 12.0, 2.5), (3, "failed", 60.0, 0.0, 0.5), (4, "ok", 45.0, 1.0, 0.3)):
            db.execute("INSERT INTO trials VALUES (?, ?, ?, 1.0, ?, 0, 0, 0, 0, 0)", (trial, status, w, tau))
            db.execute("INSERT INTO trial_inputs VALUES (?, 0, ?)", (trial, u))
        db.commit()
        db.close()
        sdh = {"omega_rad_per_s": 50.0, "alpha_rad_per_s2": 1e4}
        table, trial, u, margin, inside = start_point(sdh, filtered, "omega", 1.0, limits)
        if trial != 4 or table != '{ "x" = 0.3 }' or inside:
            failures.append(f"start_point x 1: trial {trial}, {table}, inside {inside}; expected trial 4, {{ \"x\" = 0.3 }}, outside")
        near("start_point x 1 |u|", u, 0.3)
        near("start_point x 1 g", margin, -0.1)
        table, trial, u, margin, inside = start_point(sdh, filtered, "omega", 2.0, limits)
        if trial != 2 or not inside:
            failures.append(f"start_point x 2: trial {trial}, inside {inside}; expected trial 2, inside")
        near("start_point x 2 g", margin, 0.02)
    if failures:
        sys.exit("rare-event-table: self-test failed:\n  " + "\n  ".join(failures))
    print("rare-event-table: self-test passed")


BLOCKS = {"rare-event-table": rare_table, "sobol-table": sobol_table}


def page_text(md, data):
    for name, render in BLOCKS.items():
        begin, end = f"<!-- {name}: generated by scripts/rare-event-table.py from docs/rare-events-data.json -->", f"<!-- {name}: end -->"
        if begin not in md or end not in md:
            sys.exit(f"rare-event-table: docs/rare-events.md: marker {begin!r} or {end!r} missing")
        a, b = md.index(begin) + len(begin), md.index(end)
        md = md[:a] + "\n" + render(data) + "\n" + md[b:]
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ahtsim", default="build/ahtsim")
    ap.add_argument("--repo", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--out", help="folder of the study files, stores and summary.json files")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rows", nargs="*", default=[], help="AGE:EVENT:FILTER:METHOD:TRIALS rows to run")
    ap.add_argument("--max-levels", type=int, default=None,
                    help="subset rows: stop after this many levels (method_options.max_levels); with p0 = 0.1, 6 reach 1e-6")
    ap.add_argument("--max-search", type=int, default=None,
                    help="form, sorm and importance rows: method_options.max_design_point_evaluations (the search's calls of g)")
    ap.add_argument("--reuse", default=None,
                    help="a store of the same age, event and filter whose evaluations each new row's store starts with")
    ap.add_argument("--crude", nargs="*", default=[], help="AGE=CSV: crude rows from `study export` of that age's design (e) store")
    ap.add_argument("--start-from", nargs="*", default=[], metavar="AGE=STORE",
                    help="form, sorm and importance rows of AGE: start the design-point search at the trial of STORE (the age's "
                         "design (e) store) inside the row's event nearest the mean in the standard space")
    ap.add_argument("--sobol", nargs="*", default=[], help="summary.json files of Sobol' studies to record")
    ap.add_argument("--sobol-estimator", nargs=2, metavar=("STORE", "ESTIMATOR"),
                    help="the Sobol' study of STORE again with another estimator, on the same points (none simulated "
                         "again): into --out, named after the study and the estimator")
    ap.add_argument("--inspect", nargs="*", default=[], metavar="STORE",
                    help="print per level of each subset STORE its failed trials, the damping's drift and the largest peaks")
    ap.add_argument("--record", action="store_true", help="record --out's summary.json files, --crude and --sobol in the data file")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--print", action="store_true", help="print the tables of the data file")
    g.add_argument("--write", action="store_true", help="write the tables into docs/rare-events.md")
    g.add_argument("--check", action="store_true", help="exit 1 when docs/rare-events.md is not what --write makes")
    g.add_argument("--self-test", action="store_true", help="check the start-point selection on closed forms and exit")
    a = ap.parse_args()
    if a.self_test:
        self_test()
        return
    if (a.rows or a.sobol_estimator) and not a.out:
        sys.exit("rare-event-table: --rows and --sobol-estimator need --out")
    data_file = os.path.join(a.repo, "docs", "rare-events-data.json")
    md_file = os.path.join(a.repo, "docs", "rare-events.md")
    if a.rows:
        template_path = os.path.join(a.repo, "examples/rare-event/r-subset-omega-sdh-4.5mo.toml")
        with open(template_path, encoding="utf-8") as f:
            template = f.read()
        os.makedirs(a.out, exist_ok=True)
    starts = dict(item.partition("=")[::2] for item in a.start_from)
    for row in a.rows:
        age, event, strength, method, trials, seed = parse_row(row)
        start = None
        if age in starts and method in ("form", "sorm", "importance"):
            start = start_point(sdh_thresholds(a.ahtsim, age), starts[age], event, strength, shaker_limits(a.repo) if strength else None) \
                + (os.path.basename(starts[age]),)
        name, text = study_text(template, age, event, strength, method, trials, a.max_levels, seed, start, a.max_search)
        path = os.path.join(a.out, name + ".toml")
        with open(path + ".tmp", "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
        store = os.path.join(a.out, name + ".sqlite")
        if a.reuse and not os.path.exists(store):
            seed_store(a.reuse, store, f"rare-event table: {name}", text)
        cmd = [a.ahtsim, "study", "run", path, "--store", store, "--threads", str(a.threads)]
        print("$", " ".join(cmd), flush=True)
        r = subprocess.run(cmd)
        if r.returncode != 0:
            sys.exit(f"rare-event-table: {name}: ahtsim exited with {r.returncode}")
    for store in a.inspect:
        inspect_levels(a.ahtsim, store)
    if a.sobol_estimator:
        source, estimator = a.sobol_estimator
        import sqlite3
        db = sqlite3.connect(f"file:{source}?mode=ro", uri=True)
        text = db.execute("SELECT value FROM meta WHERE key = 'study_file'").fetchone()[0]
        name = db.execute("SELECT value FROM meta WHERE key = 'study_name'").fetchone()[0]
        db.close()
        text, n = re.subn(r'(?m)^estimator = "[^"]*"', f'estimator = "{estimator}"', text, count=1)
        if n != 1:
            sys.exit(f"rare-event-table: {source}: its study file has no [sobol] estimator line")
        os.makedirs(a.out, exist_ok=True)
        base = os.path.join(a.out, os.path.splitext(os.path.basename(source))[0] + f"-{estimator}")
        with open(base + ".toml.tmp", "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(base + ".toml.tmp", base + ".toml")
        if not os.path.exists(base + ".sqlite"):
            seed_store(source, base + ".sqlite", name, text)
        cmd = [a.ahtsim, "study", "run", base + ".toml", "--store", base + ".sqlite", "--threads", str(a.threads)]
        print("$", " ".join(cmd), flush=True)
        if subprocess.run(cmd).returncode != 0:
            sys.exit(f"rare-event-table: {base}.toml: ahtsim failed")
    with open(data_file, encoding="utf-8") as f:
        data = json.load(f)
    if data.get("format") != "ahtsim-rare-event-table/1":
        sys.exit(f"rare-event-table: {data_file}: format = {data.get('format')!r}: expected 'ahtsim-rare-event-table/1'")
    if a.record:
        def put(kind, entry):
            data[kind] = [e for e in data.get(kind, []) if e["name"] != entry["name"]] + [entry]
            data[kind].sort(key=lambda e: e["name"])
        for file in sorted(os.listdir(a.out)) if a.out else []:
            if file.endswith(".summary.json"):
                with open(os.path.join(a.out, file), encoding="utf-8") as f:
                    j = json.load(f)
                if "outputs" not in j:
                    put("rows", record_row(j))
        for path in a.sobol:
            with open(path, encoding="utf-8") as f:
                put("sobol", record_sobol(json.load(f)))
        for item in a.crude:
            age, _, path = item.partition("=")
            put("crude", crude_counts(a.ahtsim, a.repo, age, path))
        with open(data_file + ".tmp", "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1, ensure_ascii=False)
            f.write("\n")
        os.replace(data_file + ".tmp", data_file)
        print(f"recorded into {data_file}")
    if a.print:
        print(rare_table(data) + "\n\n" + sobol_table(data))
    if a.write or a.check:
        with open(md_file, encoding="utf-8") as f:
            current = f.read()
        text = page_text(current, data)
        if a.check:
            if current != text:
                import difflib
                sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), text.splitlines(True), md_file, "generated"))
                sys.exit(f"rare-event-table: {md_file} is not current: run python3 scripts/rare-event-table.py --write")
            print(f"rare-event-table: {md_file} is current")
        else:
            with open(md_file + ".tmp", "w", encoding="utf-8") as f:
                f.write(text)
            os.replace(md_file + ".tmp", md_file)
            print(f"wrote {md_file}")


if __name__ == "__main__":
    main()
