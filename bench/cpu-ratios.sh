#!/usr/bin/env bash
# CPU time of the 5-s arc shakes the 3-D speed target compares (docs/performance.md, "The
# shipped 3-D model beside the test neck"), in rounds: each round runs the four benchmarks of
# bench_spatial.cpp one after another (3 repetitions, medians), so that a slow spell of the
# machine falls on all four; it prints each round's CPU times and ratios to the planar run, then
# the median of the rounds' ratios.
#
#   bench/cpu-ratios.sh [ROUNDS [BENCH_BINARY]]     (default 5, build/bench/ahtsim_bench)
#
# Wall-clock measurement: run it on an otherwise idle machine; instruction counts, which do not
# depend on the load, come from bench/profile-arc-shakes.sh.
set -euo pipefail
rounds=${1:-5}
bench=${2:-build/bench/ahtsim_bench}
[ -x "$bench" ] || { echo "cpu-ratios.sh: benchmark binary '$bench' not found (build first)" >&2; exit 1; }
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "cpu-ratios.sh: ROUNDS must be a positive integer, not '$rounds'" >&2; exit 1; }
runs=(PlanarArcShakeOnChain ThreeDModelArcShakeOnSpatial ThreeDModelOffAxisShakeOnSpatial ThreeDArcShakeOnSpatial)
filter="BM_($(IFS='|'; echo "${runs[*]}"))/"
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for r in $(seq 1 "$rounds"); do
  "$bench" --benchmark_filter="$filter" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_format=csv 2> /dev/null | awk -F, -v r="$r" '$1 ~ /_median"?$/ { gsub(/"/, "", $1); sub(/\/.*/, "", $1); print r, $1, $4 }' >> "$out"
done
python3 - "$out" "${runs[@]}" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
runs = sys.argv[2:]
cpu = {}
for r, name, t in rows:
    cpu.setdefault(int(r), {})[name.removeprefix("BM_")] = float(t)
planar = runs[0]
print(f"round  {planar} (ms)  " + "  ".join(f"{n} (ms, ratio)" for n in runs[1:]))
ratios = {n: [] for n in runs[1:]}
for r in sorted(cpu):
    c = cpu[r]
    cells = [f"{c[planar]:.1f}"]
    for n in runs[1:]:
        ratios[n].append(c[n] / c[planar])
        cells.append(f"{c[n]:.1f} ({c[n] / c[planar]:.2f})")
    print(f"{r:5d}  " + "  ".join(cells))
for n in runs[1:]:
    print(f"median ratio {n} / {planar}: {statistics.median(ratios[n]):.2f} "
          f"(rounds {min(ratios[n]):.2f}-{max(ratios[n]):.2f})")
PY
