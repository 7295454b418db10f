// Benchmarks of one 5-s reference shake of the 4.5-month infant (arc and linear, 2 Hz,
// mid-range amplitudes) on both engines (Simbody and chain) at the converged accuracy,
// single thread, in the same run.
// Reported per run: wall time (Google Benchmark's statistics; use --benchmark_repetitions
// for medians), integrator steps and system realizations as counters.
//   ./build/bench/ahtsim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/shaker/arm_motion.h"
#include "shake_bench.h"

namespace {

using namespace ahtsim;

void run_shake(benchmark::State& state, const char* engine_name, bool linear, bool include_settling,
               double accuracy = 1e-6, bool peaks_only = false) {
  const Model model = io::load_model("infant-4.5mo");
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  const shaker::ShakerArmMotion motion(arm, linear ? arm.linear_shake : arm.arc_shake);
  Protocol protocol = Protocol::for_model(model);
  if (!include_settling) protocol.settle_duration_s = 0.0;
  // A study trial keeps peaks only (study/trial.cpp): no output grid inside the shake.
  if (peaks_only) protocol.output_step_s = protocol.duration_s;
  SolverOptions solver;  // implicit BDF (CPodes / CVODE)
  solver.accuracy = accuracy;  // 1e-6 is the default; peaks are converged from 1e-4 on (README)
  bench::run_repeatedly(state, engine_name, model, motion, protocol, solver);
}

void BM_SimbodyArcShake(benchmark::State& s) { run_shake(s, "simbody", false, true); }
void BM_SimbodyLinearShake(benchmark::State& s) { run_shake(s, "simbody", true, true); }
void BM_ChainArcShake(benchmark::State& s) { run_shake(s, "chain", false, true); }
void BM_ChainLinearShake(benchmark::State& s) { run_shake(s, "chain", true, true); }
// The shake alone, starting from the neutral pose without settling: what a study pays per
// trial beyond the (shareable) settling phase.
void BM_SimbodyArcShakeNoSettle(benchmark::State& s) { run_shake(s, "simbody", false, false); }
void BM_ChainArcShakeNoSettle(benchmark::State& s) { run_shake(s, "chain", false, false); }

// At accuracy 1e-4, where the reference shakes' peaks are already converged to 0.05 %.
void BM_SimbodyArcShakeAccuracy1e4(benchmark::State& s) { run_shake(s, "simbody", false, true, 1e-4); }
void BM_SimbodyLinearShakeAccuracy1e4(benchmark::State& s) { run_shake(s, "simbody", true, true, 1e-4); }
void BM_ChainArcShakeAccuracy1e4(benchmark::State& s) { run_shake(s, "chain", false, true, 1e-4); }
void BM_ChainLinearShakeAccuracy1e4(benchmark::State& s) { run_shake(s, "chain", true, true, 1e-4); }
// What a study trial costs (peaks only, accuracy 1e-4 as the shipped studies use).
void BM_SimbodyArcShakePeaksOnly1e4(benchmark::State& s) { run_shake(s, "simbody", false, true, 1e-4, true); }
void BM_SimbodyLinearShakePeaksOnly1e4(benchmark::State& s) { run_shake(s, "simbody", true, true, 1e-4, true); }
void BM_ChainArcShakePeaksOnly1e4(benchmark::State& s) { run_shake(s, "chain", false, true, 1e-4, true); }
void BM_ChainLinearShakePeaksOnly1e4(benchmark::State& s) { run_shake(s, "chain", true, true, 1e-4, true); }
BENCHMARK(BM_SimbodyArcShakePeaksOnly1e4)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SimbodyLinearShakePeaksOnly1e4)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ChainArcShakePeaksOnly1e4)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ChainLinearShakePeaksOnly1e4)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_SimbodyArcShakeAccuracy1e4)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SimbodyLinearShakeAccuracy1e4)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ChainArcShakeAccuracy1e4)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ChainLinearShakeAccuracy1e4)->Unit(benchmark::kMillisecond)->MinTime(1.0);

BENCHMARK(BM_SimbodyArcShake)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SimbodyLinearShake)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ChainArcShake)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ChainLinearShake)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_SimbodyArcShakeNoSettle)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ChainArcShakeNoSettle)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace


#include "ahtsim/engine/chain/chain_dynamics.h"

namespace {
// One forward-dynamics evaluation of the 4.5-month chain (the chain engine's RHS), in
// contact with the chest, at a fixed time (base kinematics precomputed).
void BM_ChainForwardDynamics(benchmark::State& state) {
  const Model model = io::load_model("infant-4.5mo");
  const chain::ChainModel c = chain::compile_chain(model);
  chain::ChainWorkspace w(c.dof);
  const BaseKinematics base{{0.1, 0.2, 0.1}, {0.5, 0.3, 2.0}, {10, 5, 30}, {}, {}, {}};
  double q[8], qd[8];
  for (int k = 0; k < 8; ++k) q[k] = -0.118, qd[k] = 0.5;  // −6.76° per joint: head on the chest
  for (auto _ : state) {
    chain::compute_forward_dynamics(c, base, q, qd, w);
    benchmark::DoNotOptimize(w.qdd.data());
  }
  state.counters["contact_N"] = w.contact_force_N[0];
}
// The shaker arm's base kinematics at one time (part of every RHS evaluation).
void BM_ShakerArmBaseKinematics(benchmark::State& state) {
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  const shaker::ShakerArmMotion motion(arm, arm.arc_shake);
  double t = 0.1;
  for (auto _ : state) {
    BaseKinematics k = motion.at(t);
    benchmark::DoNotOptimize(k);
    t += 1e-6;
  }
}
BENCHMARK(BM_ChainForwardDynamics);
BENCHMARK(BM_ShakerArmBaseKinematics);
}  // namespace

BENCHMARK_MAIN();
