// Inverse dynamics against closed forms: a double pendulum (two links on z-pins, built from
// the Model types) moving along a known analytic motion needs exactly the torques of its
// textbook equations of motion, τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (Spong, Hutchinson &
// Vidyasagar, "Robot Modeling and Control", §7.3, two-link planar arm).
#include "ahtsim/inverse/inverse_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "ahtsim/error.h"
#include "ahtsim/io/model_file.h"
#include "engine/test_models.h"
#include "support/double_pendulum_by_hand.h"

using ahtsim::TimeSeries;
using ahtsim::inverse::IdProblem;
using ahtsim::inverse::solve_inverse_dynamics;

namespace {

constexpr double kMass = 1.0, kLength = 0.5, kInertia = 0.002, kG = 9.80665;

using Motion = ahtsim::test::DoublePendulumMotion;
Motion motion(double t) { return ahtsim::test::double_pendulum_motion(t); }

// Link 1: COM and joint 2 at l below joint 1; link 2: COM l below joint 2 (test_models.h).
// I: inertia of each link about its COM (0 for OpenSim's point masses).
std::array<double, 2> closed_form_torques(const Motion& m, double I = kInertia) {
  return ahtsim::test::double_pendulum_torques(m, kMass, kLength, I, kG);
}

TimeSeries sampled(double rate_hz, double duration_s) {
  TimeSeries q;
  q.columns = {{"q1", "rad", {}}, {"q2", "rad", {}}};
  const int n = static_cast<int>(std::lround(rate_hz * duration_s));
  for (int i = 0; i <= n; ++i) {
    const double t = i / rate_hz;
    const Motion m = motion(t);
    q.time_s.push_back(t);
    q.columns[0].values.push_back(m.q1);
    q.columns[1].values.push_back(m.q2);
  }
  return q;
}

void expect_closed_form_torques(const ahtsim::Model& model, double inertia) {
  IdProblem p;
  p.time_range_s = std::array<double, 2>{0.1, 0.9};  // away from the spline's natural ends
  const auto sol = solve_inverse_dynamics(model, sampled(500, 1.0), p);
  const auto& f = sol.generalized_forces;
  ASSERT_EQ(f.columns.size(), 2u);
  EXPECT_EQ(f.columns[0].name, "q1_moment");
  EXPECT_EQ(f.columns[1].name, "q2_moment");
  ASSERT_GT(f.rows(), 300u);
  EXPECT_NEAR(f.time_s.front(), 0.1, 1e-12);
  double worst = 0, scale = 0;
  for (size_t r = 0; r < f.rows(); ++r) {
    const auto tau = closed_form_torques(motion(f.time_s[r]), inertia);
    for (int c = 0; c < 2; ++c) {
      worst = std::max(worst, std::abs(f.columns[c].values[r] - tau[c]));
      scale = std::max(scale, std::abs(tau[c]));
    }
  }
  EXPECT_LT(worst, 1e-6 * scale) << "largest torque " << scale << " N·m";
}

}  // namespace

TEST(InverseDynamics, DoublePendulumMatchesClosedFormTorques) {
  expect_closed_form_torques(ahtsim::testing::hanging_chain(2, kMass, kLength, kInertia), kInertia);
}

TEST(InverseDynamics, OpenSimDoublePendulumMatchesClosedFormTorques) {
  // double_pendulum.osim: two 1 kg point masses, each 0.5 m below its pin; pin 2 at mass 1.
  const std::string path = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/double_pendulum.osim";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not checked out)";
  std::ostringstream warnings;
  ahtsim::io::ModelLoadOptions options;
  options.warnings = &warnings;
  expect_closed_form_torques(ahtsim::io::load_model(path, options), 0.0);
}

TEST(InverseDynamics, StaticPoseNeedsTheGravityTorque) {
  // Held still at q1 = 0.3, q2 = -0.2: τ = g(q) only, whatever the filter does to a constant.
  const auto model = ahtsim::testing::hanging_chain(2, kMass, kLength, kInertia);
  TimeSeries q;
  q.columns = {{"q1", "rad", {}}, {"q2", "rad", {}}};
  for (int i = 0; i <= 60; ++i) q.time_s.push_back(i / 60.0), q.columns[0].values.push_back(0.3), q.columns[1].values.push_back(-0.2);
  IdProblem p;
  p.lowpass_cutoff_hz = 6.0;
  const auto sol = solve_inverse_dynamics(model, q, p);
  const auto tau = closed_form_torques({0.3, -0.2, 0, 0, 0, 0});
  ASSERT_EQ(sol.generalized_forces.rows(), 61u);
  for (size_t r = 0; r < sol.generalized_forces.rows(); ++r) {
    EXPECT_NEAR(sol.generalized_forces.columns[0].values[r], tau[0], 1e-9);
    EXPECT_NEAR(sol.generalized_forces.columns[1].values[r], tau[1], 1e-9);
  }
}

TEST(InverseDynamics, ExcludingAllForcesKeepsGravityAndUnknownNamesAreNoted) {
  auto model = ahtsim::testing::hanging_chain(2, kMass, kLength, kInertia);
  IdProblem p;
  p.forces_to_exclude = {"Muscles"};
  const auto sol = solve_inverse_dynamics(model, sampled(100, 0.2), p);
  ASSERT_EQ(sol.notes.size(), 1u);
  EXPECT_NE(sol.notes[0].find("'Muscles' matches no force"), std::string::npos);
  p.forces_to_exclude = {"All"};
  const auto all = solve_inverse_dynamics(model, sampled(100, 0.2), p);
  EXPECT_NEAR(all.generalized_forces.columns[0].values[5], sol.generalized_forces.columns[0].values[5], 1e-12);
}
