// ahtsim's IK and ID tools against OpenSim's own published results for the arm26 tutorial
// (../shared/data/opensim-models/reference: arm26_InverseKinematics.mot and the filtered /
// unfiltered arm26_InverseDynamics*.sto; see ../shared/data/README.md), and IK of arm26 on
// synthetic markers from a known motion.
//
// Tolerances from the data: OpenSim printed its results with 8 decimals (degrees for IK,
// N·m for ID), so a faithful reproduction differs from each printed value by up to 5e-9, its
// rounding; ID reads the same printed IK coordinates OpenSim's ID read. Measured here, on both
// models: IK within 5.0e-9°, ID within 5.0e-9 N·m (1.8e-9 of each column's range, filtered;
// 2.0e-9 unfiltered): the rounding. The bounds are 20 times the rounding: IK 1e-7°, ID 5e-8
// of each column's range (1.3e-7 N·m for ranges of 2.5–2.7 N·m), far below what another
// algorithm would give (another filter or spline moves ID by percent). Synthetic IK within
// 1e-6 rad.
//
// Each test runs on two models: arm26.osim through ahtsim's .osim importer, and arm26 typed
// in from that file with the Model types (tests/support/arm26_by_hand.h), an independent
// check of the importer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <Simbody.h>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/io/trc_file.h"
#include "ahtsim/inverse/inverse_dynamics.h"
#include "ahtsim/inverse/inverse_kinematics.h"
#include "ahtsim/tools/opensim_motion.h"
#include "ahtsim/io/model_file.h"
#include "support/arm26_by_hand.h"

namespace {

const std::string kDir = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/";

#define SKIP_WITHOUT_SHARED_DATA()                  \
  if (!std::filesystem::exists(kDir + "arm26.osim")) \
  GTEST_SKIP() << kDir << " is absent (../shared/data is not checked out here)"

ahtsim::inverse::IkProblem arm26_ik_problem(const ahtsim::Model& model, double accuracy) {
  ahtsim::inverse::IkProblem p;  // arm26_Setup_InverseKinematics.xml: weights 1, 0–1 s, 1e-5
  p.accuracy = accuracy;
  p.time_range_s = std::array<double, 2>{0.0, 1.0};
  for (const auto& mk : model.markers) p.marker_weights[mk.name] = 1.0;
  return p;
}

double largest_difference(const ahtsim::TimeSeries& a, const ahtsim::TimeSeries& b, size_t column) {
  double worst = 0;
  for (size_t r = 0; r < a.rows(); ++r) worst = std::max(worst, std::abs(a.columns[column].values[r] - b.columns[column].values[r]));
  return worst;
}

void expect_matches_reference_id(const ahtsim::Model& model, double cutoff_hz, const std::string& reference) {
  const auto q = ahtsim::tools::read_coordinates_file(kDir + "reference/arm26_InverseKinematics.mot", model, true);
  ahtsim::inverse::IdProblem p;  // arm26_Setup_InverseDynamics.xml
  p.lowpass_cutoff_hz = cutoff_hz;
  p.time_range_s = std::array<double, 2>{0.0, 1.0};
  p.forces_to_exclude = {"Muscles"};
  const auto sol = ahtsim::inverse::solve_inverse_dynamics(model, q, p);
  const auto ref = ahtsim::io::read_sto(kDir + "reference/" + reference);
  const auto& f = sol.generalized_forces;
  ASSERT_EQ(f.rows(), ref.rows());
  for (size_t r = 0; r < f.rows(); ++r) ASSERT_NEAR(f.time_s[r], ref.time_s[r], 1e-8) << r;  // OpenSim's grid
  for (size_t c = 0; c < 2; ++c) {
    ASSERT_EQ(f.columns[c].name, ref.columns[c].name);
    const auto [lo, hi] = std::minmax_element(ref.columns[c].values.begin(), ref.columns[c].values.end());
    EXPECT_LT(largest_difference(f, ref, c), 5e-8 * (*hi - *lo)) << ref.columns[c].name;
  }
}

class Arm26OpenSimReference : public ::testing::TestWithParam<const char*> {
 protected:
  ahtsim::Model model() const {
    if (std::string(GetParam()) == "by_hand") return ahtsim::testing::arm26_by_hand();
    std::ostringstream warnings;  // the importer lists the skipped muscles here
    ahtsim::io::ModelLoadOptions options;
    options.warnings = &warnings;
    return ahtsim::io::load_model(kDir + "arm26.osim", options);
  }
};

}  // namespace

INSTANTIATE_TEST_SUITE_P(Models, Arm26OpenSimReference, ::testing::Values("imported", "by_hand"));

TEST_P(Arm26OpenSimReference, InverseKinematicsReproducesOpenSimToItsPrintedDecimals) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto model = this->model();
  const auto markers = ahtsim::io::read_trc(kDir + "arm26_elbow_flex.trc");
  const auto sol = ahtsim::inverse::solve_inverse_kinematics(model, markers, arm26_ik_problem(model, 1e-5));
  const auto ref = ahtsim::tools::read_coordinates_file(kDir + "reference/arm26_InverseKinematics.mot", model, true);
  ASSERT_EQ(sol.coordinates.rows(), ref.rows());
  for (size_t c = 0; c < 2; ++c) {
    ASSERT_EQ(sol.coordinates.columns[c].name, ref.columns[c].name);
    EXPECT_LT(largest_difference(sol.coordinates, ref, c) * 180 / M_PI, 1e-7) << ref.columns[c].name;  // degrees
  }
  for (const auto& e : sol.errors) EXPECT_LT(e.max_m, 0.01);  // markers fit to well under 1 cm
}

TEST_P(Arm26OpenSimReference, InverseDynamicsReproducesOpenSimFilteredAt6Hz) {
  SKIP_WITHOUT_SHARED_DATA();
  expect_matches_reference_id(model(), 6.0, "arm26_InverseDynamics_filtered.sto");
}

TEST_P(Arm26OpenSimReference, InverseDynamicsReproducesOpenSimUnfiltered) {
  SKIP_WITHOUT_SHARED_DATA();
  expect_matches_reference_id(model(), -1.0, "arm26_InverseDynamics_unfiltered.sto");
}

TEST_P(Arm26OpenSimReference, InverseKinematicsRecoversAKnownMotionFromSyntheticMarkers) {
  SKIP_WITHOUT_SHARED_DATA();
  const auto model = this->model();
  auto known = [](double t) { return std::array<double, 2>{0.4 + 0.5 * std::sin(2 * M_PI * t), 1.2 - 1.0 * std::cos(2 * M_PI * 1.3 * t)}; };
  ahtsim::FixedBaseMotion base;
  ahtsim::SimbodySystem sys(model, base);
  SimTK::State s = sys.make_state(model, 0);
  ahtsim::MarkerTrajectories data;
  for (const auto& mk : model.markers) data.marker_names.push_back(mk.name);
  const int shoulder = model.find_joint("r_shoulder"), elbow = model.find_joint("r_elbow");
  for (int f = 0; f <= 60; ++f) {
    const double t = f / 60.0;
    sys.joint_mobods[shoulder].setOneQ(s, 0, known(t)[0]);
    sys.joint_mobods[elbow].setOneQ(s, 0, known(t)[1]);
    sys.system.realize(s, SimTK::Stage::Position);
    data.time_s.push_back(t);
    std::vector<std::array<double, 3>> frame;
    for (const auto& mk : model.markers) {
      const auto x = sys.mobods[mk.body_index].findStationLocationInGround(
          s, SimTK::Vec3(mk.position_m[0], mk.position_m[1], mk.position_m[2]));
      frame.push_back({x[0], x[1], x[2]});
    }
    data.positions_m.push_back(frame);
  }
  auto p = arm26_ik_problem(model, 1e-10);
  p.time_range_s.reset();
  const auto sol = ahtsim::inverse::solve_inverse_kinematics(model, data, p);
  ASSERT_EQ(sol.coordinates.rows(), 61u);
  for (size_t r = 0; r < sol.coordinates.rows(); ++r) {
    const auto q = known(sol.coordinates.time_s[r]);
    EXPECT_NEAR(sol.coordinates.columns[0].values[r], q[0], 1e-6) << r;
    EXPECT_NEAR(sol.coordinates.columns[1].values[r], q[1], 1e-6) << r;
  }
}
