// Tests of the exponential flexion/extension law (SPEC §3.2) against independent truth:
// the low-load ranges of motion of thesis Table 6.4, the closed-form branches, and the
// continuity conditions the blend must meet.
#include "ahtsim/laws/exponential_joint.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ahtsim::laws {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

ExponentialLaw make_law(double ke, double Be, double kf, double Bf) {
  ExponentialLaw law;
  law.k_extension_Nm = ke;
  law.B_extension_per_rad = Be;
  law.k_flexion_Nm = kf;
  law.B_flexion_per_rad = Bf;
  law.blend_half_width_rad = 1.0 * kDeg;
  return law;
}

// The angle where the law's own torque reaches ±0.1 N·m, by bisection on the law (not on
// the closed-form ROM), so the blend and branches are what is tested.
double angle_at_torque(const ExponentialLaw& law, double torque_Nm) {
  double lo = 0, hi = torque_Nm > 0 ? 2.0 : -2.0;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    double T = exponential_elastic_torque(law, mid).torque_Nm;
    if (std::abs(T) < std::abs(torque_Nm)) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Thesis Table 6.4 (5-month infant, Luck 2012): C6–C7 B_e = 12.73, k_e = 0.0277 → ROM_e 6.9°;
// B_f = 23.87, k_f = 0.0032 → ROM_f 8.3°; C0–C2 B_e = 14.22, k_e = 0.0004 → 22.2°;
// B_f = 6.3171, k_f = 0.0036 → 30.6°.
TEST(ExponentialJoint, LowLoadRangesOfMotionMatchThesisTable64) {
  const ExponentialLaw c67 = make_law(0.0277, 12.73, 0.0032, 23.87);
  const ExponentialLaw c02 = make_law(0.0004, 14.22, 0.0036, 6.3171);
  // The table prints one decimal: the law must land within its rounding (0.05°).
  EXPECT_NEAR(angle_at_torque(c67, 0.1) / kDeg, 6.9, 0.05);
  EXPECT_NEAR(-angle_at_torque(c67, -0.1) / kDeg, 8.3, 0.05);
  EXPECT_NEAR(angle_at_torque(c02, 0.1) / kDeg, 22.2, 0.08);
  // ln(1 + 0.1/0.0036)/6.3171 = 30.47°: the printed 30.6° needs k_f ≈ 0.00352, so the table's
  // k_f = 0.0036 is itself rounded; allow that rounding (0.2°) and no more.
  EXPECT_NEAR(-angle_at_torque(c02, -0.1) / kDeg, 30.6, 0.2);
}

TEST(ExponentialJoint, RangeOfMotionHelpersEqualClosedForm) {
  const ExponentialLaw law = make_law(0.0277, 12.73, 0.0032, 23.87);
  EXPECT_NEAR(extension_range_of_motion(law, 0.1), std::log(1 + 0.1 / 0.0277) / 12.73, 1e-15);
  EXPECT_NEAR(flexion_range_of_motion(law, 0.1), std::log(1 + 0.1 / 0.0032) / 23.87, 1e-15);
  EXPECT_NEAR(angle_at_torque(law, 0.1), extension_range_of_motion(law, 0.1), 1e-12);
}

TEST(ExponentialJoint, BranchesEqualClosedFormOutsideBlend) {
  const ExponentialLaw law = make_law(0.0277, 12.73, 0.0032, 23.87);
  for (double phi : {0.02, 0.1, 0.5}) {
    EXPECT_NEAR(exponential_elastic_torque(law, phi).torque_Nm, 0.0277 * (std::exp(12.73 * phi) - 1), 1e-14);
    EXPECT_NEAR(exponential_elastic_torque(law, -phi).torque_Nm, -0.0032 * (std::exp(23.87 * phi) - 1), 1e-12);
  }
}

TEST(ExponentialJoint, BlendIsC1AtPlusMinusDeltaAndPassesZero) {
  const ExponentialLaw law = make_law(0.00041, 14.32, 0.0036, 6.37);
  const double d = law.blend_half_width_rad, eps = 1e-9;
  for (double x : {-d, d}) {
    auto below = exponential_elastic_torque(law, x - eps);
    auto above = exponential_elastic_torque(law, x + eps);
    // Across 2ε the value moves by 2ε·T′; a jump would show as more.
    EXPECT_NEAR(below.torque_Nm, above.torque_Nm, 3 * eps * std::abs(above.slope_Nm_per_rad));
    EXPECT_NEAR(below.slope_Nm_per_rad, above.slope_Nm_per_rad, 1e-6 * std::abs(above.slope_Nm_per_rad));
  }
  auto zero = exponential_elastic_torque(law, 0.0);
  EXPECT_DOUBLE_EQ(zero.torque_Nm, 0.0);
  EXPECT_NEAR(zero.slope_Nm_per_rad, 0.5 * (0.0036 * 6.37 + 0.00041 * 14.32), 1e-15);
}

TEST(ExponentialJoint, SlopeEqualsFiniteDifferenceEverywhere) {
  const ExponentialLaw law = make_law(0.0277, 12.73, 0.0032, 23.87);
  for (double phi = -0.6; phi <= 0.6; phi += 0.0031) {
    const double h = 1e-7;
    const double fd = (exponential_elastic_torque(law, phi + h).torque_Nm -
                       exponential_elastic_torque(law, phi - h).torque_Nm) / (2 * h);
    const double an = exponential_elastic_torque(law, phi).slope_Nm_per_rad;
    EXPECT_NEAR(fd, an, 1e-5 * std::abs(an) + 1e-9) << "phi = " << phi;
  }
}

TEST(ExponentialJoint, TorqueRestoresAndDampsWithOffset) {
  ExponentialLaw law = make_law(0.0277, 12.73, 0.0032, 23.87);
  law.zero_angle_rad = 0.1;
  law.damping_Nms_per_rad = 0.2;
  EXPECT_DOUBLE_EQ(exponential_joint_torque(law, 0.1, 0.0), 0.0);
  EXPECT_LT(exponential_joint_torque(law, 0.3, 0.0), 0.0);   // extended: pushed back
  EXPECT_GT(exponential_joint_torque(law, -0.2, 0.0), 0.0);  // flexed: pushed back
  EXPECT_DOUBLE_EQ(exponential_joint_torque(law, 0.1, 2.0), -0.4);
  auto p = exponential_joint_torque_partials(law, 0.3);
  EXPECT_DOUBLE_EQ(p.d_rate, -0.2);
  EXPECT_DOUBLE_EQ(p.d_angle, -exponential_elastic_torque(law, 0.2).slope_Nm_per_rad);
}

TEST(ExponentialJoint, ContinuesLinearlyPastOverflowGuard) {
  const ExponentialLaw law = make_law(0.0277, 12.73, 0.0032, 23.87);
  const double u0 = 40.0 / 12.73;  // |B φ| = 40
  auto at = exponential_elastic_torque(law, u0);
  auto far = exponential_elastic_torque(law, u0 + 1.0);
  EXPECT_TRUE(std::isfinite(exponential_elastic_torque(law, 1e3).torque_Nm));
  EXPECT_DOUBLE_EQ(far.slope_Nm_per_rad, at.slope_Nm_per_rad);
  EXPECT_NEAR(far.torque_Nm, at.torque_Nm + at.slope_Nm_per_rad, 1e-6 * far.torque_Nm);
}

TEST(ExponentialJoint, PrecomputedBlendEndsGiveTheSameTorquesBitForBit) {
  // The engines' form (blend ends computed once) against the law's own evaluation, across
  // both blend segments, their ends, the branches and the linear continuation, with an
  // offset and damping; and the ends themselves against their closed forms.
  ExponentialLaw law = make_law(0.0277, 12.73, 0.0032, 23.87);
  law.zero_angle_rad = 0.05;
  law.damping_Nms_per_rad = 0.2;
  const ExponentialBlendEnds ends = exponential_blend_ends(law);
  const double d = law.blend_half_width_rad;
  EXPECT_NEAR(ends.extension_end.torque_Nm, 0.0277 * (std::exp(12.73 * d) - 1), 1e-16);
  EXPECT_NEAR(ends.flexion_end.slope_Nm_per_rad, 0.0032 * 23.87 * std::exp(23.87 * d), 1e-15);
  int in_blend = 0;
  for (double phi : {-4.0, -0.3, -d, -0.5 * d, -1e-12, 0.0, 1e-12, 0.25 * d, d, 0.3, 4.0}) {
    const TorqueAndSlope a = exponential_elastic_torque(law, phi), b = exponential_elastic_torque(law, ends, phi);
    EXPECT_EQ(a.torque_Nm, b.torque_Nm) << "phi = " << phi;
    EXPECT_EQ(a.slope_Nm_per_rad, b.slope_Nm_per_rad) << "phi = " << phi;
    const double angle = phi + law.zero_angle_rad;
    EXPECT_EQ(exponential_joint_torque(law, angle, 1.5), exponential_joint_torque(law, ends, angle, 1.5));
    in_blend += std::abs(phi) < d;
  }
  EXPECT_EQ(in_blend, 5);  // ±δ themselves are on the branches
}

}  // namespace
}  // namespace ahtsim::laws
