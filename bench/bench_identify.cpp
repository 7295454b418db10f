// Wall time of one phantom identification: phantom-200g, k and c, the 4-s window
// at 100 Hz (400 samples × 3 channels), 5 starts over the thesis's range, on 1 and 2 threads.
// Target: ≤ 10 s on 2 cores. Real (wall) time is reported (UseRealTime), with the process's
// CPU time beside it; threads no start is using are lent to the running starts' Jacobians
// (identify/fit.h), so 5 starts on 2 threads do not leave a core idle for the last start. The synthetic data of the shipped example are written once into
// a temporary folder; the objective is prepared once (loading and the first simulation are
// not timed).
//   ./build/bench/ahtsim_bench --benchmark_filter=PhantomFit
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"

namespace {

namespace fs = std::filesystem;

const ahtsim::identify::SimulationObjective& phantom_objective() {
  static const ahtsim::identify::SimulationObjective objective = [] {
    const fs::path dir = fs::temp_directory_path() / ("ahtsim_bench_identify_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string copy = (dir / "phantom-200g.toml").string();
    ahtsim::io::write_file_atomically(
        copy, ahtsim::io::read_text_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/phantom-200g.toml"));
    const ahtsim::identify::Identification id = ahtsim::io::read_identification_file(copy);
    ahtsim::tools::write_synthetic_data(id);
    auto o = ahtsim::tools::prepare_objective(id);
    fs::remove_all(dir);
    return o;
  }();
  return objective;
}

void PhantomFit(benchmark::State& state) {
  const auto& o = phantom_objective();
  ahtsim::identify::FitOptions s = o.identification().fit;
  s.threads = static_cast<int>(state.range(0));
  long simulations = 0, iterations = 0;
  double slowest_start_s = 0;
  for (auto _ : state) {
    const auto r = ahtsim::identify::identify_with(o, s);
    for (const auto& st : r.fit.starts) {
      simulations += st.evaluations;
      iterations += st.iterations;
      slowest_start_s = std::max(slowest_start_s, st.wall_time_s);
    }
    benchmark::DoNotOptimize(r.fit.best);
  }
  // Forward simulations of the starts (residuals and Jacobians; the final Jacobian at the
  // optimum adds p more), Ceres iterations over all starts, and the longest start's wall time.
  state.counters["simulations"] = benchmark::Counter(static_cast<double>(simulations), benchmark::Counter::kAvgIterations);
  state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["slowest_start_s"] = slowest_start_s;
  state.counters["starts"] = static_cast<double>(o.identification().starts());
  state.counters["threads"] = static_cast<double>(s.threads);
}
BENCHMARK(PhantomFit)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
