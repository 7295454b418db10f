// The injury criteria of SPEC §14.2 as the recorder computes them (engine/injury_criteria.h)
// against closed forms: HIC of a constant |a| = (|a|/g)^2.5·w, RIC of a constant |α| =
// |α|^2.5·w, BrIC of a pure sagittal rotation = peak |ω| / 56.45 and of a three-axis one by
// its definition, Δω of a ramp = slope × interval; only the analysis window counts.
#include "ahtsim/engine/injury_criteria.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/engine/recorder.h"
#include "ahtsim/io/model_file.h"

namespace ahtsim {
namespace {

constexpr double kG = 9.80665;  // SPEC §14.2

class InjuryCriteriaTest : public ::testing::Test {
 protected:
  Model model_ = io::load_model("infant-4.5mo");
  Observation o_{model_};
  void at(double t, std::array<double, 3> omega, std::array<double, 3> alpha, std::array<double, 3> a) {
    o_.time_s = t, o_.head_angular_velocity = omega, o_.head_angular_acceleration = alpha, o_.head_linear_acceleration = a;
  }
};

TEST_F(InjuryCriteriaTest, ConstantPulsesGiveTheClosedFormsOfHicAndRic) {
  // |a| = 3 g (split over x and y) and |α| = 2000 rad/s² for 50 ms at irregular steps.
  InjuryCriteria c;
  double t = 0.0;
  for (int i = 0; t < 0.05; ++i, t += (i % 3 + 1) * 2.5e-4) {
    at(t, {0, 0, 0}, {0, 0, -2000}, {0.6 * 3 * kG, -0.8 * 3 * kG, 0});
    c.add(o_);
  }
  at(0.05, {0, 0, 0}, {0, 0, -2000}, {0.6 * 3 * kG, -0.8 * 3 * kG, 0});
  c.add(o_);
  EXPECT_NEAR(c.hic15().value / (std::pow(3.0, 2.5) * 0.015), 1.0, 1e-12);
  EXPECT_NEAR(c.hic36().value / (std::pow(3.0, 2.5) * 0.036), 1.0, 1e-12);
  EXPECT_NEAR(c.ric36().value / (std::pow(2000.0, 2.5) * 0.036), 1.0, 1e-12);
  EXPECT_NEAR(c.hic15().end_s - c.hic15().start_s, 0.015, 1e-12);
}

TEST_F(InjuryCriteriaTest, BricOfASagittalRotationIsItsPeakOver56_45) {
  InjuryCriteria c;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1e-3 * i;
    at(t, {0, 0, 30 * std::sin(2 * M_PI * 2 * t)}, {0, 0, 0}, {0, 0, 0});
    c.add(o_);
  }
  const double peak = 30 * std::sin(2 * M_PI * 2 * 0.125);  // t = 0.125 s is a sample
  EXPECT_NEAR(c.bric(), peak / 56.45, 1e-12);
  EXPECT_DOUBLE_EQ(c.bric_peaks_rad_per_s()[1], peak);  // BrIC's y is ground z (SPEC §14.2)
  EXPECT_EQ(c.bric_peaks_rad_per_s()[0], 0.0);
  EXPECT_EQ(c.bric_peaks_rad_per_s()[2], 0.0);
}

TEST_F(InjuryCriteriaTest, BricOfAThreeAxisRotationCombinesThePerAxisPeaks) {
  // Ground x anterior, y superior, z lateral (SPEC §1); BrIC x anterior, y lateral, z
  // superior–inferior: ground (10, 20, 30) rad/s is BrIC (10, 30, 20). Peaks at different
  // instants combine.
  InjuryCriteria c;
  at(0.0, {10, 0, 0}, {0, 0, 0}, {0, 0, 0}), c.add(o_);
  at(0.1, {0, -20, 5}, {0, 0, 0}, {0, 0, 0}), c.add(o_);
  at(0.2, {1, 0, 30}, {0, 0, 0}, {0, 0, 0}), c.add(o_);
  EXPECT_NEAR(c.bric(), std::sqrt(std::pow(10 / 66.25, 2) + std::pow(30 / 56.45, 2) + std::pow(20 / 42.87, 2)), 1e-12);
  EXPECT_EQ(c.bric_time_s(), 0.2);
}

TEST_F(InjuryCriteriaTest, DeltaOmegaOfARampIsSlopeTimesInterval) {
  // |ω| rising at 500 rad/s² for 0.1 s (sampled every 1.3 ms), then constant.
  InjuryCriteria c;
  for (int i = 0; i <= 200; ++i) {
    const double t = 1.3e-3 * i;
    at(t, {0, 0, -500 * std::min(t, 0.1)}, {0, 0, 0}, {0, 0, 0});
    c.add(o_);
  }
  EXPECT_NEAR(c.delta_angular_velocity().value, 500 * injury_criteria_reference().delta_angular_velocity_interval_s, 1e-9);
  EXPECT_DOUBLE_EQ(injury_criteria_reference().delta_angular_velocity_interval_s, 0.036);
}

TEST_F(InjuryCriteriaTest, TheRecorderCountsTheAnalysisWindowOnly) {
  Protocol p = Protocol::for_model(model_, 1.0);
  p.window_start_s = 0.5;
  Recorder rec(model_, p);
  // 10 g before the window, 2 g inside it.
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1e-3 * i;
    at(t, {0, 0, t < 0.5 ? 50.0 : 10.0}, {0, 0, 0}, {0, (t < 0.5 ? 10 : 2) * kG, 0});
    rec.observe(o_, false);
  }
  RunResult r;
  rec.finish(r);
  EXPECT_NEAR(r.peaks[PeakId::kHic15].value / (std::pow(2.0, 2.5) * 0.015), 1.0, 1e-12);
  EXPECT_NEAR(r.peaks[PeakId::kHic36].value / (std::pow(2.0, 2.5) * 0.036), 1.0, 1e-12);
  EXPECT_NEAR(r.peaks[PeakId::kBric].value, 10 / 56.45, 1e-12);
  EXPECT_EQ(r.peaks[PeakId::kDeltaAngularVelocity].value, 0.0);
  EXPECT_GE(r.peaks[PeakId::kHic15].time_s, 0.515 - 1e-12);  // the end of its window
}

}  // namespace
}  // namespace ahtsim
