// ICP accuracy and run time on the shared skull mesh (3305 vertices, SPEC §10): the mesh is
// registered onto a copy moved by a known placement (20° about (1, 2, −1), translation
// (6, −4, 3) mm) with Gaussian noise of 0.1 mm per coordinate, from the identity start.
// Counters: iterations, final RMS pair distance (mm), rotation error (deg), translation
// error (mm) and the largest vertex misplacement (mm) against the known placement.
//   ./build/bench/ahtsim_bench --benchmark_filter=Icp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/anatomy/registration.h"
#include "ahtsim/io/mesh_file.h"

namespace {

using namespace ahtsim;

void icp_on_skull(benchmark::State& state, anatomy::IcpMetric metric) {
  const std::string path = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry/skull.vtp";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("shared mesh not found: " + path).c_str());
    return;
  }
  const anatomy::TriangleMesh skull = io::read_mesh(path);
  const Eigen::Isometry3d truth =
      Eigen::Translation3d(0.006, -0.004, 0.003) * Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d(1, 2, -1).normalized());
  anatomy::TriangleMesh fixed = anatomy::transformed(skull, truth);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-4);
  for (Eigen::Index i = 0; i < fixed.vertices_m.size(); ++i) fixed.vertices_m(i) += noise(rng);
  anatomy::IcpOptions options;
  options.metric = metric;
  anatomy::RegistrationResult r;
  for (auto _ : state) {
    r = anatomy::register_icp(skull, fixed, options);
    benchmark::DoNotOptimize(r.transform);
  }
  if (!r.converged) state.SkipWithError(r.reason.c_str());
  state.counters["iterations"] = r.iterations;
  state.counters["rms_mm"] = 1e3 * r.rms_distance_m;
  state.counters["rot_err_deg"] = Eigen::AngleAxisd(truth.linear().transpose() * r.transform.linear()).angle() * 180 / M_PI;
  state.counters["trans_err_mm"] = 1e3 * (r.transform.translation() - truth.translation()).norm();
  state.counters["max_vertex_err_mm"] = 1e3 * ((r.transform * skull.vertices_m) - (truth * skull.vertices_m)).colwise().norm().maxCoeff();
}

void BM_IcpSkullPointToPoint(benchmark::State& s) { icp_on_skull(s, anatomy::IcpMetric::kPointToPoint); }
void BM_IcpSkullPointToPlane(benchmark::State& s) { icp_on_skull(s, anatomy::IcpMetric::kPointToPlane); }
BENCHMARK(BM_IcpSkullPointToPoint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IcpSkullPointToPlane)->Unit(benchmark::kMillisecond);

}  // namespace
