#!/usr/bin/env bash
# The fuzzing campaign (fuzz/README.md): every harness for at least AHTSIM_FUZZ_RUNS
# executions (default 100000) from its seeds, then a table of executions, corpus size and
# findings per harness. Needs ./build-asan from scripts/sanitize.sh (or
# AHTSIM_FUZZ_BUILD=folder of a build configured the same way).
#
#   bash bench/fuzz-campaign.sh                  # all harnesses, 1e5 executions each
#   bash bench/fuzz-campaign.sh vtp obj          # some of them
#   AHTSIM_FUZZ_RUNS=1000000 AHTSIM_FUZZ_JOBS=2 bash bench/fuzz-campaign.sh
#   AHTSIM_FUZZ_MAX_S=600 bash bench/fuzz-campaign.sh    # also stop each harness after 600 s
#
# A finding stops that harness (libFuzzer's behaviour); its input is saved as
# build-asan/fuzz-campaign/<harness>/crash-* (or leak-, timeout-, oom-). Fixed findings go to
# fuzz/regressions/<harness>/, which every run reads. Exit status 1 when anything was found.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)
build=${AHTSIM_FUZZ_BUILD:-$root/build-asan}
runs=${AHTSIM_FUZZ_RUNS:-100000}
jobs=${AHTSIM_FUZZ_JOBS:-1}
out="$build/fuzz-campaign"
[ -x "$build/fuzz/make_seeds" ] || { echo "no fuzz build in $build: run scripts/sanitize.sh first"; exit 2; }
# shellcheck source=../fuzz/harnesses.sh
source fuzz/harnesses.sh
supp="$root/scripts/sanitize-suppressions"
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"

harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${FUZZ_HARNESSES[@]}")
mkdir -p "$out"
fuzz_prepare "$root" "$build" "$out"

one() {
  local h=$1 t0=$(date +%s)
  local cap=()
  [ -n "${AHTSIM_FUZZ_MAX_S:-}" ] && cap=(-max_total_time="$AHTSIM_FUZZ_MAX_S")
  fuzz_run "$root" "$build" "$out" "$h" -runs="$runs" "${cap[@]}" > "$out/$h/log" 2>&1
  echo "$? $(( $(date +%s) - t0 ))" > "$out/$h/status"
}
running=0
for h in "${harnesses[@]}"; do
  one "$h" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
done
wait

found=0
printf '%-20s %12s %8s %8s %8s  %s\n' harness executions seconds corpus findings result
for h in "${harnesses[@]}"; do
  read -r rc seconds < "$out/$h/status"
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$out/$h/log" | grep -o '[0-9]*$' || echo "?")
  corpus=$(find "$out/$h/corpus" -type f | wc -l)
  findings=$(find "$out/$h" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  result="ok"
  if [ "$rc" != 0 ] || [ "$findings" != 0 ]; then
    result="FINDING: $(grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|fuzz finding' "$out/$h/log" | cut -c1-120)"
    found=1
  fi
  if [ "$result" = ok ] && [ "${execs:-0}" -lt "$runs" ] 2>/dev/null; then result="ok, stopped by AHTSIM_FUZZ_MAX_S before $runs"; fi
  printf '%-20s %12s %8s %8s %8s  %s\n' "$h" "${execs:-?}" "$seconds" "$corpus" "$findings" "$result"
done
exit $found
