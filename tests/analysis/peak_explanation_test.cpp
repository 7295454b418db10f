// The peak explanation names the pairs in contact and the joint furthest into its stiff
// range, measured against the closed-form low-load range ln(1 + 0.1/k)/B (SPEC §3.2).
#include "ahtsim/analysis/peak_explanation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/io/model_file.h"

namespace ahtsim::analysis {
namespace {

TEST(PeakExplanation, NamesContactAndLimitingJoint) {
  const Model m = io::load_model("infant-4.5mo");
  PeakContext c;
  c.head_angle_rel_torso_rad = -0.9;
  c.coordinates.assign(8, -0.05);
  // C2C0 flexed 0.4 rad: its low-load flexion range is ln(1 + 0.1/0.0036)/6.37 = 0.5274 rad
  // (ratio 0.76); the lower joints' is ln(1 + 0.1/0.0032)/23.87 = 0.1455 rad, so T1C7 at
  // −0.2 rad (ratio 1.37) is the limiting one.
  c.coordinates[7] = -0.4;
  c.coordinates[1] = -0.2;
  c.contact_forces_N = {250.0, 0.0};
  const PeakExplanation e = explain_peak(m, c);
  ASSERT_EQ(e.contacts_N.size(), 1u);
  EXPECT_EQ(e.contacts_N[0].first, "flexion");
  EXPECT_EQ(e.limiting_joint, "T1C7_angle");
  EXPECT_NEAR(e.limiting_joint_low_load_rom_rad, std::log(1 + 0.1 / 0.0032) / 23.87, 1e-12);
  EXPECT_NE(describe(e).find("1.4×"), std::string::npos) << describe(e);
}

}  // namespace
}  // namespace ahtsim::analysis
