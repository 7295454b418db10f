// Wall time of one phantom identification (issue 5): phantom-200g, k and c, the 4-s window
// at 100 Hz (400 samples × 3 channels), 5 starts over the thesis's range, on 1 and 2 threads.
// Target: ≤ 10 s on 2 cores. The synthetic data of the shipped example are written once into
// a temporary folder; the objective is prepared once (loading and the first simulation are
// not timed).
//   ./build/bench/ahtsim_bench --benchmark_filter=PhantomFit
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "ahtsim/identify/identify_tool.h"
#include "ahtsim/identify/synthetic.h"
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
    ahtsim::identify::write_synthetic_data(id);
    auto o = ahtsim::identify::prepare_objective(id);
    fs::remove_all(dir);
    return o;
  }();
  return objective;
}

void PhantomFit(benchmark::State& state) {
  const auto& o = phantom_objective();
  ahtsim::identify::FitSettings s = o.identification().fit;
  s.threads = static_cast<int>(state.range(0));
  long simulations = 0;
  for (auto _ : state) {
    const auto r = ahtsim::identify::identify_with(o, s);
    for (const auto& st : r.fit.starts) simulations += st.evaluations;
    benchmark::DoNotOptimize(r.fit.best);
  }
  state.counters["simulations"] = benchmark::Counter(static_cast<double>(simulations), benchmark::Counter::kAvgIterations);
  state.counters["starts"] = static_cast<double>(o.identification().starts());
}
BENCHMARK(PhantomFit)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
