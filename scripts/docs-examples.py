#!/usr/bin/env python3
"""Runs every shell example of README.md and docs/*.md, in order, as a new user would.

Each ```bash block (README.md first, then docs/*.md in name order) is one bash script run
with `set -e` in a fresh temporary working directory laid out like a fresh clone: `examples/`,
`models/`, `shakers/` and `scripts/` are the repository's (read through symbolic links),
`../shared` is the repository's `../shared`, and `ahtsim` on PATH is the built binary. A block
is skipped only when the line before it is a `<!-- docs-test: skip (reason) -->` comment
(the quick start, which is the build itself; benchmarks; sanitizers). A command beginning with
`mpirun` needs Open MPI (scripts/setup.sh installs it); as root it gets
`--allow-run-as-root`, as the README says.

It fails when a command exits non-zero, or when anything under the repository (build trees
and .git aside) or under ../shared/data changed: examples write only under the working
directory (content hashes before and after).

    python3 scripts/docs-examples.py --ahtsim build/ahtsim [--repo .] [--list] [--keep]
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = re.compile(r"<!--\s*docs-test:\s*skip\b")


def blocks(repo):
    """(file, line, text) of every runnable ```bash block, in documentation order."""
    files = ["README.md"] + sorted(
        os.path.join("docs", f) for f in os.listdir(os.path.join(repo, "docs")) if f.endswith(".md"))
    out = []
    for rel in files:
        lines = open(os.path.join(repo, rel), encoding="utf-8").read().split("\n")
        i = 0
        while i < len(lines):
            m = re.match(r"^```(\w*)\s*$", lines[i])
            if not m:
                i += 1
                continue
            start = i
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            skipped = start > 0 and SKIP.search(lines[start - 1])
            if m.group(1) in ("bash", "sh") and not skipped:
                out.append((rel, start + 1, "\n".join(lines[start + 1:j])))
            i = j + 1
    return out


def tree_hashes(root):
    """{relative path: sha256} of every file under root (symbolic links by their target),
    build trees and .git at the top aside."""
    out = {}
    for base, dirs, files in os.walk(root):
        if base == root:
            dirs[:] = [d for d in dirs if d != ".git" and not d.startswith("build")]
        for f in files:
            p = os.path.join(base, f)
            rel = os.path.relpath(p, root)
            if os.path.islink(p):
                out[rel] = "link:" + os.readlink(p)
                continue
            h = hashlib.sha256()
            with open(p, "rb") as fh:
                for chunk in iter(lambda: fh.read(1 << 20), b""):
                    h.update(chunk)
            out[rel] = h.hexdigest()
    return out


def changes(before, after):
    return sorted([f"changed {k}" for k in before if k in after and before[k] != after[k]] +
                  [f"removed {k}" for k in before if k not in after] +
                  [f"created {k}" for k in after if k not in before])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ahtsim", required=True, help="the built ahtsim binary")
    ap.add_argument("--repo", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--list", action="store_true", help="print the blocks that would run and stop")
    ap.add_argument("--keep", action="store_true", help="keep the working directory")
    a = ap.parse_args()
    repo = os.path.abspath(a.repo)
    shared = os.path.abspath(os.path.join(repo, "..", "shared"))
    todo = blocks(repo)
    if a.list:
        for rel, line, text in todo:
            print(f"--- {rel}:{line}\n{text}")
        return 0

    top = tempfile.mkdtemp(prefix="ahtsim-docs-")
    work = os.path.join(top, "clone")
    os.makedirs(os.path.join(top, "bin"))
    os.makedirs(work)
    os.symlink(shared, os.path.join(top, "shared"))
    for d in ("examples", "models", "shakers", "scripts"):
        os.symlink(os.path.join(repo, d), os.path.join(work, d))
    os.symlink(os.path.abspath(a.ahtsim), os.path.join(top, "bin", "ahtsim"))
    env = dict(os.environ, PATH=os.path.join(top, "bin") + os.pathsep + os.environ.get("PATH", ""))
    have_mpirun = shutil.which("mpirun") is not None

    repo_before = tree_hashes(repo)
    data_before = tree_hashes(os.path.join(shared, "data"))
    failures = []
    start = time.monotonic()
    for rel, line, text in todo:
        script = text
        if re.search(r"^\s*mpirun\b", script, re.M):
            if not have_mpirun:
                failures.append(f"{rel}:{line}: needs mpirun (Open MPI, installed by scripts/setup.sh), which is missing")
                continue
            if os.geteuid() == 0:
                script = re.sub(r"^(\s*mpirun)\b", r"\1 --allow-run-as-root", script, flags=re.M)
        t0 = time.monotonic()
        print(f"=== {rel}:{line}", flush=True)
        # Each command is echoed before it runs; the first failing one ends the block.
        r = subprocess.run(["bash", "-e", "-x", "-c", script], cwd=work, env=dict(env, PS4="$ "),
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        tail = "\n".join(r.stdout.splitlines()[-25:])
        print(f"    {time.monotonic() - t0:.1f} s, exit {r.returncode}", flush=True)
        if r.returncode != 0:
            failures.append(f"{rel}:{line}: exit {r.returncode}; last output:\n{tail}")
    wrote_outside = changes(repo_before, tree_hashes(repo)) + \
        [f"../shared/data: {c}" for c in changes(data_before, tree_hashes(os.path.join(shared, "data")))]
    if wrote_outside:
        failures.append("written outside the working directory:\n  " + "\n  ".join(wrote_outside))
    print(f"{len(todo)} blocks in {time.monotonic() - start:.0f} s, working directory {work}")
    if not a.keep:
        shutil.rmtree(top, ignore_errors=True)
    for f in failures:
        print("FAILED " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
