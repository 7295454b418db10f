#!/usr/bin/env bash
# Instruction counts of the 5-s arc shakes the 3-D speed target compares (docs/performance.md,
# "The 3-D shake against the planar one"): the planar 4.5-month model on the planar chain engine
# against, on the spatial chain engine, the 3-D test neck (asymmetric, so that the sagittal shake
# moves it in 3-D), the shipped infant-4.5mo-3d under the same sagittal shake, and
# infant-4.5mo-3d under the shipped off-axis shaker, as bench_spatial.cpp runs them. Each is one
# engine run under callgrind (only the engine's run() counted), split into the recorder (the
# injury criteria's sliding windows, common to all engines) and the rest, with the ratio
# 3-D / planar of the whole runs and of the runs without the recorder.
#
#   bench/profile-arc-shakes.sh [BENCH_BINARY [OUT_DIR]]     (default build/bench/ahtsim_bench, /tmp/ahtsim-profile)
#
# Needs Debian's valgrind (callgrind_annotate). About a minute; instruction counts do not
# drift with the machine's load, CPU times do (use the benchmark's medians for those).
set -euo pipefail
bench=${1:-build/bench/ahtsim_bench}
out=${2:-/tmp/ahtsim-profile}
mkdir -p "$out"
[ -x "$bench" ] || { echo "profile-arc-shakes.sh: benchmark binary '$bench' not found (build first)" >&2; exit 1; }
command -v valgrind > /dev/null || { echo "profile-arc-shakes.sh: valgrind not installed (apt-get install -y valgrind)" >&2; exit 1; }

inclusive() {  # inclusive instructions of the first function matching $2 in callgrind file $1
  callgrind_annotate --inclusive=yes "$1" 2> /dev/null | grep -E "$2" | head -1 | awk '{gsub(",", "", $1); print $1}'
}

declare -A total recorder
runs="PlanarArcShakeOnChain ThreeDArcShakeOnSpatial ThreeDModelArcShakeOnSpatial ThreeDModelOffAxisShakeOnSpatial"
for run in $runs; do
  file="$out/$run.callgrind"
  nice -n 10 valgrind --tool=callgrind --toggle-collect='ahtsim::*Engine::run(*' --callgrind-out-file="$file" \
    "$bench" --benchmark_filter="BM_$run/" > "$out/$run.log" 2>&1
  total[$run]=$(inclusive "$file" 'Engine::run\(')
  recorder[$run]=$(inclusive "$file" 'Recorder::observe\(')
  counters=$(grep -o 'jacobians=[0-9.k]*\|realizations=[0-9.k]*\|steps=[0-9.k]*' "$out/$run.log" | tr '\n' ' ')
  awk -v r="$run" -v t="${total[$run]}" -v c="${recorder[$run]}" -v k="$counters" \
    'BEGIN { printf "%-36s %8.1f M instructions, recorder %6.1f M; %s\n", r, t / 1e6, c / 1e6, k }'
done
p=PlanarArcShakeOnChain
for s in ThreeDArcShakeOnSpatial ThreeDModelArcShakeOnSpatial ThreeDModelOffAxisShakeOnSpatial; do
  awk -v n="$s" -v ts="${total[$s]}" -v rs="${recorder[$s]}" -v tp="${total[$p]}" -v rp="${recorder[$p]}" \
    'BEGIN { printf "ratio %s / planar: %.2f whole runs, %.2f without the recorder\n", n, ts / tp, (ts - rs) / (tp - rp) }'
done
echo "callgrind files: $out (callgrind_annotate --inclusive=yes FILE | head -60)"
