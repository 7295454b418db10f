// The load the neck and head exert on the base (torso), recorded by both engines: at rest
// it is the weight of everything above the torso, both engines agree during a shake, and
// the shaker kinetics built on it reproduce the static torques of the same weight.
#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/shaker/arm_kinetics.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim {
namespace {

const std::vector<double>& column(const RunResult& r, const std::string& name) {
  return r.series.columns.at(r.series.find(name)).values;
}

double mass_above_base(const Model& m) {
  double total = 0;
  for (size_t b = 0; b < m.bodies.size(); ++b)
    if (static_cast<int>(b) != m.base_index) total += m.bodies[b].mass_kg;
  return total;
}

TEST(LoadOnBase, AtRestItIsTheWeightAboveTheTorsoOnBothEngines) {
  const Model model = io::load_model("infant-4.5mo");
  Protocol p = Protocol::for_model(model, 2.0);  // settle 2 s, then 2 s still: the head rests on the chest
  p.output_step_s = 0.1;
  const double weight = mass_above_base(model) * 9.80665;  // 2.53 kg
  std::vector<double> moments;
  for (const char* name : {"chain", "simbody"}) {
    const RunResult r = make_engine(name)->run(model, FixedBaseMotion(), p, SolverOptions{});
    ASSERT_TRUE(r.ok) << r.failure;
    // Still creeping slightly after 4 s of rest, hence 1e-4 of the weight rather than round-off.
    EXPECT_NEAR(column(r, "load_on_base_force_y").back(), -weight, 1e-4 * weight) << name;
    EXPECT_NEAR(column(r, "load_on_base_force_x").back(), 0.0, 1e-4 * weight) << name;
    moments.push_back(column(r, "load_on_base_moment_z").back());
  }
  // Head forward on the chest: its weight pulls the base's front down (negative z-moment).
  EXPECT_LT(moments[0], 0.0);
  EXPECT_NEAR(moments[0], moments[1], 1e-4 * std::abs(moments[1]));
}

TEST(LoadOnBase, EnginesAgreeDuringTheArcShake) {
  tools::SimulateOptions s;
  s.duration_s = 1.0;
  s.engine = "chain";
  const RunResult a = tools::run_simulate(s).result;
  s.engine = "simbody";
  const RunResult b = tools::run_simulate(s).result;
  for (const char* c : {"load_on_base_force_x", "load_on_base_force_y", "load_on_base_moment_z"}) {
    const auto &x = column(a, c), &y = column(b, c);
    double peak = 0, diff = 0;
    for (size_t k = 0; k < x.size(); ++k) peak = std::max(peak, std::abs(y[k])), diff = std::max(diff, std::abs(x[k] - y[k]));
    EXPECT_LT(diff, 0.01 * peak) << c;  // impacts of ~1 kN: 1 % of the peak on the grid
  }
}

TEST(LoadOnBase, NeckLoadKineticsAtRestEqualStaticTorquesOfTheSameWeight) {
  // With the shaker still, the arm holds the torso and the settled neck and head. The
  // neck-load kinetics must give the static torques of one rigid load with the same mass,
  // its horizontal COM where the load's moment puts it (x_c = −M_z / W in the base frame).
  const Model model = io::load_model("infant-4.5mo");
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  shaker::ShakeSinusoids still{2.0, {0, 0, 0}, 0.0};
  tools::SimulateOptions s;
  s.duration_s = 0.5;
  s.amplitudes_rad = still.amplitude_rad;
  s.kinetics_with_neck_load = true;
  const tools::SimulateRun run = tools::run_simulate(s);
  ASSERT_TRUE(run.kinetics.has_value());
  const double W = mass_above_base(model) * 9.80665;
  const double xc = -column(run.result, "load_on_base_moment_z").back() / W;
  const Body& torso = model.bodies[model.base_index];
  const double m_above = mass_above_base(model);
  shaker::RigidLoad combined;
  combined.mass_kg = 0.5 * (torso.mass_kg + m_above);
  combined.com_from_base_x_m = (torso.mass_kg * torso.com_m[0] + m_above * xc) / (torso.mass_kg + m_above);
  combined.com_from_base_y_m = torso.com_m[1];  // a vertical load's height does not matter at rest
  combined.inertia_zz_kgm2 = 0.5 * torso.inertia_kgm2[2];
  const shaker::JointTorques expected = shaker::arm_joint_torques(arm, still, combined, 0.5);
  for (int j = 0; j < 3; ++j) {
    const double got = run.kinetics->peak_positive_Nm[j] > 0 ? run.kinetics->peak_positive_Nm[j] : -run.kinetics->peak_negative_Nm[j];
    EXPECT_NEAR(got, expected.torque_Nm[j], 2e-3 * std::abs(expected.torque_Nm[j]) + 1e-6) << "joint " << j;
  }
}

}  // namespace
}  // namespace ahtsim
