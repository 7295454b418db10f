// The chain engine's step-end screen (chain_engine.cpp): it skips the full forward dynamics
// at integrator step ends that cannot set a peak. That must change nothing: with the screen
// on and off, the same runs give identical peaks (value, time and context), contact events
// and output grids, on every reference infant under both reference shakes, peaks-only (as a
// study trial runs) and with the output grid, and on a lamb (other contact layout).
#include <gtest/gtest.h>

#include <string>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/shaker/arm_motion.h"

namespace ahtsim {
namespace {

void expect_same_context(const PeakContext& a, const PeakContext& b, const std::string& what) {
  EXPECT_EQ(a.head_angle_rel_torso_rad, b.head_angle_rel_torso_rad) << what;
  EXPECT_EQ(a.coordinates, b.coordinates) << what;
  EXPECT_EQ(a.contact_forces_N, b.contact_forces_N) << what;
}

void expect_identical_runs(const RunResult& a, const RunResult& b, const std::string& what) {
  ASSERT_TRUE(a.ok) << what << ": " << a.failure;
  ASSERT_TRUE(b.ok) << what << ": " << b.failure;
  EXPECT_EQ(a.stats.steps_taken, b.stats.steps_taken) << what;  // the integration itself is untouched
  EXPECT_EQ(a.peaks[PeakId::kAngularVelocity].value, b.peaks[PeakId::kAngularVelocity].value) << what;
  EXPECT_EQ(a.peaks[PeakId::kAngularVelocity].time_s, b.peaks[PeakId::kAngularVelocity].time_s) << what;
  EXPECT_EQ(a.peaks[PeakId::kAngularAcceleration].value, b.peaks[PeakId::kAngularAcceleration].value) << what;
  EXPECT_EQ(a.peaks[PeakId::kAngularAcceleration].time_s, b.peaks[PeakId::kAngularAcceleration].time_s) << what;
  EXPECT_EQ(a.peaks[PeakId::kLinearAcceleration].value, b.peaks[PeakId::kLinearAcceleration].value) << what;
  EXPECT_EQ(a.peaks[PeakId::kLinearAcceleration].time_s, b.peaks[PeakId::kLinearAcceleration].time_s) << what;
  EXPECT_EQ(a.peaks[PeakId::kContactForce].value, b.peaks[PeakId::kContactForce].value) << what;
  EXPECT_EQ(a.peaks[PeakId::kContactForce].time_s, b.peaks[PeakId::kContactForce].time_s) << what;
  expect_same_context(a.peaks[PeakId::kAngularVelocity].at, b.peaks[PeakId::kAngularVelocity].at, what + " at peak omega");
  expect_same_context(a.peaks[PeakId::kAngularAcceleration].at, b.peaks[PeakId::kAngularAcceleration].at, what + " at peak alpha");
  ASSERT_EQ(a.contact_events.size(), b.contact_events.size()) << what;
  for (size_t i = 0; i < a.contact_events.size(); ++i) {
    const ContactEvent &x = a.contact_events[i], &y = b.contact_events[i];
    EXPECT_EQ(x.pair, y.pair) << what << " event " << i;
    EXPECT_EQ(x.start_s, y.start_s) << what << " event " << i;
    EXPECT_EQ(x.end_s, y.end_s) << what << " event " << i;
    EXPECT_EQ(x.peak_force_N, y.peak_force_N) << what << " event " << i;
    EXPECT_EQ(x.peak_time_s, y.peak_time_s) << what << " event " << i;
  }
  ASSERT_EQ(a.series.columns.size(), b.series.columns.size()) << what;
  EXPECT_EQ(a.series.time_s, b.series.time_s) << what;
  for (size_t c = 0; c < a.series.columns.size(); ++c)
    EXPECT_EQ(a.series.columns[c].values, b.series.columns[c].values) << what << " column " << a.series.columns[c].name;
}

void compare_screen_on_and_off(const std::string& model_name, bool linear, bool peaks_only) {
  const Model model = io::load_model(model_name);
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  const shaker::ShakerArmMotion motion(arm, linear ? arm.linear_shake : arm.arc_shake);
  Protocol protocol = Protocol::for_model(model);
  if (peaks_only) protocol.output_step_s = protocol.duration_s;
  SolverOptions solver;
  solver.accuracy = 1e-4;  // the shipped studies' accuracy
  const RunResult screened = ChainEngine(true).run(model, motion, protocol, solver);
  const RunResult every = ChainEngine(false).run(model, motion, protocol, solver);
  const std::string what = model_name + (linear ? " linear" : " arc") + (peaks_only ? " peaks-only" : " grid");
  expect_identical_runs(screened, every, what);
  EXPECT_GT(screened.contact_events.size(), 0u) << what << ": the case should exercise contact";
}

TEST(ChainStepEndScreen, ReferenceInfantsPeaksOnly) {
  for (const char* m : {"infant-newborn", "infant-4.5mo", "infant-12mo"})
    for (bool linear : {false, true}) compare_screen_on_and_off(m, linear, true);
}

TEST(ChainStepEndScreen, LambUnderTheArmShake) { compare_screen_on_and_off("lamb1", false, true); }

TEST(ChainStepEndScreen, ReferenceInfantWithOutputGrid) {
  for (bool linear : {false, true}) compare_screen_on_and_off("infant-4.5mo", linear, false);
}

}  // namespace
}  // namespace ahtsim
