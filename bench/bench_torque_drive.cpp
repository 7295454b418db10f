// Benchmark of the torque-driven shaker (SPEC §14.1) on both engines: one 5-s run of the
// shipped example examples/shakers/torque-harmonic-4.5mo.toml with the 4.5-month infant,
// settling included, at the default accuracy, to set beside BM_SimbodyArcShake and the chain
// engine's prescribed shakes (bench_simulate.cpp).
//   ./build/bench/ahtsim_bench --benchmark_filter='BM_(Simbody|Chain)TorqueDriven'
#include <benchmark/benchmark.h>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/shaker/torque_drive.h"

namespace {

using namespace ahtsim;

template <class EngineType>
void BM_TorqueDriven(benchmark::State& state) {
  const Model model = io::load_model("infant-4.5mo");
  const shaker::ShakerArm arm = io::load_shaker(std::string(AHTSIM_SOURCE_DIR) + "/examples/shakers/torque-harmonic-4.5mo.toml");
  const ArmDrive drive = shaker::make_arm_drive(arm, *arm.torque_drive, 1.0);
  const Protocol protocol = Protocol::for_model(model);
  const SolverOptions solver;
  RunResult r;
  for (auto _ : state) {
    r = EngineType().run_arm_driven(model, drive, protocol, solver);
    benchmark::ClobberMemory();
  }
  if (!r.ok) state.SkipWithError(r.failure.c_str());
  state.counters["steps"] = static_cast<double>(r.stats.steps_taken);
  state.counters["realizations"] = static_cast<double>(r.stats.realizations);
  for (const PeakId id : {PeakId::kAngularVelocity, PeakId::kAngularAcceleration})
    state.counters[peak_quantity(id).name] = r.peaks[id].value;
}

}  // namespace

void BM_SimbodyTorqueDriven(benchmark::State& state) { BM_TorqueDriven<SimbodyEngine>(state); }
void BM_ChainTorqueDriven(benchmark::State& state) { BM_TorqueDriven<ChainEngine>(state); }

BENCHMARK(BM_SimbodyTorqueDriven)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ChainTorqueDriven)->Unit(benchmark::kMillisecond)->Iterations(10);
