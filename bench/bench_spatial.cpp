// Benchmarks of the spatial chain engine beside the planar chain engine and Simbody, in one
// run: a 5-s arc shake of the 4.5-month infant (settling included, accuracy 1e-6, single
// thread) of the planar model on all three engines; of a 3-D neck (Z-X-Y rotations at
// every joint, asymmetric inertias and COMs off the sagittal plane, so that the sagittal
// shake moves the head in 3-D; tests/engine/spatial_test_model.h) on the spatial engine and
// Simbody; and of the shipped 3-D model infant-4.5mo-3d (SPEC §14.3) on the spatial engine,
// under the same sagittal arc shake and under the shipped off-axis shaker's arc shake (a
// lateral component and a twist: examples/shakers/off-axis-adult-male-50th.toml).
// Use medians of repetitions:
//   ./build/bench/ahtsim_bench --benchmark_filter='ArcShakeOn|SpatialForward' --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <string>

#include <benchmark/benchmark.h>

#include "ahtsim/engine/chain/spatial_dynamics.h"
#include "ahtsim/engine/engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/shaker/arm_motion.h"
#include "engine/spatial_test_model.h"
#include "shake_bench.h"

namespace {

using namespace ahtsim;

Model model_of(bool three_d) {
  const Model planar = io::load_model("infant-4.5mo");
  if (!three_d) return planar;
  testing::SpatialNeckOptions o;
  o.asymmetric = true;
  return testing::spatial_neck(planar, o);
}

void run_arc_shake(benchmark::State& state, const char* engine_name, const Model& model,
                   const std::string& shaker = "adult-male-50th") {
  const shaker::ShakerArm arm = io::load_shaker(shaker);
  const shaker::ShakerArmMotion motion(arm, arm.arc_shake);
  const Protocol protocol = Protocol::for_model(model);
  const SolverOptions solver;  // accuracy 1e-6, CVODE BDF / CPodes
  bench::run_repeatedly(state, engine_name, model, motion, protocol, solver);
}

void run_arc_shake(benchmark::State& state, const char* engine_name, bool three_d) {
  run_arc_shake(state, engine_name, model_of(three_d));
}

const std::string kOffAxisShaker = std::string(AHTSIM_SOURCE_DIR) + "/examples/shakers/off-axis-adult-male-50th.toml";

void BM_PlanarArcShakeOnChain(benchmark::State& s) { run_arc_shake(s, "chain", false); }
void BM_PlanarArcShakeOnSpatial(benchmark::State& s) { run_arc_shake(s, "spatial", false); }
void BM_PlanarArcShakeOnSimbody(benchmark::State& s) { run_arc_shake(s, "simbody", false); }
void BM_ThreeDArcShakeOnSpatial(benchmark::State& s) { run_arc_shake(s, "spatial", true); }
void BM_ThreeDArcShakeOnSimbody(benchmark::State& s) { run_arc_shake(s, "simbody", true); }
void BM_ThreeDModelArcShakeOnSpatial(benchmark::State& s) { run_arc_shake(s, "spatial", io::load_model("infant-4.5mo-3d")); }
void BM_ThreeDModelOffAxisShakeOnSpatial(benchmark::State& s) {
  run_arc_shake(s, "spatial", io::load_model("infant-4.5mo-3d"), kOffAxisShaker);
}
BENCHMARK(BM_PlanarArcShakeOnChain)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_PlanarArcShakeOnSpatial)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_PlanarArcShakeOnSimbody)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ThreeDArcShakeOnSpatial)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ThreeDArcShakeOnSimbody)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ThreeDModelArcShakeOnSpatial)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ThreeDModelOffAxisShakeOnSpatial)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// One forward-dynamics evaluation (the RHS) of the 3-D neck, head on the chest.
void BM_SpatialForwardDynamicsThreeD(benchmark::State& state) {
  const Model model = model_of(true);
  const chain::SpatialModel c = chain::compile_spatial(model);
  chain::SpatialWorkspace w(c.dof);
  const chain::SpatialBaseState base = chain::spatial_base_state({{0.1, 0.2, 0.1}, {0.5, 0.3, 2.0}, {10, 5, 30}, {}, {}, {}});
  std::vector<double> q(c.dof, 0.01), qd(c.dof, 0.5);
  for (int k = 0; k < c.dof; ++k)
    if (c.axis[k].principal == 2) q[k] = -0.118;  // −6.76° of flexion per joint: head on the chest
  for (auto _ : state) {
    chain::compute_spatial_forward_dynamics(c, base, q.data(), qd.data(), w);
    benchmark::DoNotOptimize(w.qdd.data());
  }
  state.counters["contact_N"] = w.contact_force_N[0];
}
BENCHMARK(BM_SpatialForwardDynamicsThreeD);

}  // namespace
