#!/usr/bin/env python3
"""Checks that a change kept ahtsim's numbers: compares outputs of two binaries pairwise.

  python3 scripts/compare-numbers.py OLD.json NEW.json [OLD.csv NEW.csv ...]

JSON files are compared by the sorted multiset of their numeric leaves, so renamed keys do
not matter (keys naming wall-clock times are skipped); CSV files by their data rows (headers
may differ; a row may be permuted). Exit 0 when every pair holds the same numbers. Used for
behaviour-preserving refactors (docs/performance.md lists the runs to compare)."""
import json, sys, csv
SKIP = ("wall", "elapsed", "seconds_per", "trials_per_s")
def leaves(x, p=""):
    if isinstance(x, dict):
        for k, v in x.items():
            if any(s in k for s in SKIP): continue
            yield from leaves(v, p + "." + k)
    elif isinstance(x, list):
        for i, v in enumerate(x): yield from leaves(v, p + f"[{i}]")
    elif isinstance(x, bool) or x is None: return
    elif isinstance(x, (int, float)): yield (p, float(x))
def cmp_json(a, b):
    la, lb = sorted(v for _, v in leaves(json.load(open(a)))), sorted(v for _, v in leaves(json.load(open(b))))
    if la == lb: print(f"same   {a} ({len(la)} numbers)"); return True
    sa, sb = set(la), set(lb)
    print(f"DIFFER {a}: {len(la)} vs {len(lb)} numbers; only-before {sorted(sa-sb)[:8]} only-after {sorted(sb-sa)[:8]}")
    return False
def cmp_csv(a, b):
    ra = [r for r in csv.reader(open(a)) if r and not r[0].startswith("#")][1:]
    rb = [r for r in csv.reader(open(b)) if r and not r[0].startswith("#")][1:]
    norm = lambda rows: sorted(tuple(sorted(r)) for r in rows)
    if ra == rb: print(f"same   {a} ({len(ra)} rows, in order)"); return True
    if norm(ra) == norm(rb): print(f"same   {a} ({len(ra)} rows, values per row equal up to column order)"); return True
    print(f"DIFFER {a}: {len(ra)} vs {len(rb)} rows"); return False
ok = True
for a, b in zip(sys.argv[1::2], sys.argv[2::2]):
    ok &= cmp_json(a, b) if a.endswith(".json") else cmp_csv(a, b)
sys.exit(0 if ok else 1)
