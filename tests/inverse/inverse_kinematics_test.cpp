// Inverse kinematics on synthetic markers: markers generated from a known motion of a model
// (forward kinematics with Simbody, independently of the Assembler) are tracked back to that
// motion; missing markers are tolerated; bad tasks give clear errors.
#include "ahtsim/inverse/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Simbody.h>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/error.h"
#include "engine/test_models.h"
#include "io/temp_file.h"

using ahtsim::MarkerTrajectories;
using ahtsim::inverse::IkProblem;
using ahtsim::inverse::solve_inverse_kinematics;
using ahtsim_test::error_of;

namespace {

ahtsim::Model chain_with_markers() {
  ahtsim::Model m = ahtsim::testing::hanging_chain(2, 1.0, 0.3, 0.001);
  m.markers = {{"m1a", "link1", {0.02, -0.1, 0.01}}, {"m1b", "link1", {-0.03, -0.25, 0.0}},
               {"m2a", "link2", {0.01, -0.15, 0.02}}, {"m2b", "link2", {0.0, -0.3, -0.01}}};
  ahtsim::validate(m, "test");
  return m;
}

std::array<double, 2> known(double t) { return {0.8 * std::sin(2 * M_PI * t), 1.2 * std::sin(2 * M_PI * 0.7 * t) + 0.3}; }

MarkerTrajectories synthetic_markers(const ahtsim::Model& model, int frames, double rate) {
  ahtsim::FixedBaseMotion base;
  ahtsim::SimbodySystem sys(model, base);
  SimTK::State s = sys.make_state(model, 0);
  MarkerTrajectories out;
  out.data_rate_hz = out.camera_rate_hz = rate;
  for (const auto& mk : model.markers) out.marker_names.push_back(mk.name);
  for (int f = 0; f < frames; ++f) {
    const double t = f / rate;
    const auto q = known(t);
    sys.joint_mobods[0].setOneQ(s, 0, q[0]);
    sys.joint_mobods[1].setOneQ(s, 0, q[1]);
    sys.system.realize(s, SimTK::Stage::Position);
    out.time_s.push_back(t);
    out.frame_numbers.push_back(f + 1);
    std::vector<std::array<double, 3>> pos;
    for (const auto& mk : model.markers) {
      const SimTK::Vec3 p = sys.mobods[mk.body_index].findStationLocationInGround(
          s, SimTK::Vec3(mk.position_m[0], mk.position_m[1], mk.position_m[2]));
      pos.push_back({p[0], p[1], p[2]});
    }
    out.positions_m.push_back(pos);
  }
  return out;
}

}  // namespace

TEST(InverseKinematics, RecoversAKnownMotionFromSyntheticMarkers) {
  const auto model = chain_with_markers();
  auto data = synthetic_markers(model, 61, 60.0);
  data.positions_m[10][1] = {NAN, NAN, NAN};  // a missing marker in one frame
  IkProblem p;
  p.accuracy = 1e-10;
  for (const auto& mk : model.markers) p.marker_weights[mk.name] = 1.0;
  const auto sol = solve_inverse_kinematics(model, data, p);
  ASSERT_EQ(sol.coordinates.rows(), 61u);
  ASSERT_EQ(sol.coordinates.columns.size(), 2u);
  EXPECT_EQ(sol.coordinates.columns[0].name, "q1");
  double worst = 0;
  for (size_t r = 0; r < sol.coordinates.rows(); ++r) {
    const auto q = known(sol.coordinates.time_s[r]);
    worst = std::max({worst, std::abs(sol.coordinates.columns[0].values[r] - q[0]),
                      std::abs(sol.coordinates.columns[1].values[r] - q[1])});
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(sol.errors[10].markers, 3u);
  for (const auto& e : sol.errors) EXPECT_LT(e.max_m, 1e-6);
}

TEST(InverseKinematics, TimeRangeSelectsFramesAndBadTasksAreErrors) {
  const auto model = chain_with_markers();
  const auto data = synthetic_markers(model, 21, 20.0);
  IkProblem p;
  p.marker_weights = {{"m2a", 1.0}, {"m2b", 2.0}, {"m1a", 1.0}};
  p.time_range_s = std::array<double, 2>{0.25, 0.5};
  const auto sol = solve_inverse_kinematics(model, data, p);
  ASSERT_EQ(sol.coordinates.rows(), 6u);
  EXPECT_DOUBLE_EQ(sol.coordinates.time_s.front(), 0.25);
  p.marker_weights = {{"nope", 1.0}};
  EXPECT_NE(error_of([&] { solve_inverse_kinematics(model, data, p); }).find("marker task 'nope' names no marker"),
            std::string::npos);
}

TEST(InverseKinematics, CoordinateTasksAndClampedRanges) {
  auto model = chain_with_markers();
  const auto data = synthetic_markers(model, 11, 10.0);
  // Only link 1's markers: q2 is fixed by its coordinate task alone (ω (q2* − q2)²).
  IkProblem p;
  p.accuracy = 1e-10;
  p.marker_weights = {{"m1a", 1.0}, {"m1b", 1.0}};
  p.coordinate_goals = {{"q2", 1.0, [](double t) { return 0.25 + t; }}};
  const auto sol = solve_inverse_kinematics(model, data, p);
  for (size_t r = 0; r < sol.coordinates.rows(); ++r) {
    EXPECT_NEAR(sol.coordinates.columns[0].values[r], known(sol.coordinates.time_s[r])[0], 1e-6);
    EXPECT_NEAR(sol.coordinates.columns[1].values[r], 0.25 + sol.coordinates.time_s[r], 1e-6);
  }
  // A clamped coordinate stays within its range (OpenSim: only clamped ranges bind).
  model.joints[0].coordinates[0].clamped = true;
  model.joints[0].coordinates[0].range_min = -0.2;
  model.joints[0].coordinates[0].range_max = 0.2;
  p.coordinate_goals.clear();
  p.marker_weights = {{"m1a", 1.0}, {"m1b", 1.0}, {"m2a", 1.0}, {"m2b", 1.0}};
  const auto clamped = solve_inverse_kinematics(model, data, p);
  bool bound_reached = false;
  for (double q : clamped.coordinates.columns[0].values) {
    EXPECT_GE(q, -0.2 - 1e-9);
    EXPECT_LE(q, 0.2 + 1e-9);
    bound_reached = bound_reached || std::abs(std::abs(q) - 0.2) < 1e-6;
  }
  EXPECT_TRUE(bound_reached);  // the known motion swings to ±0.8 rad
}
