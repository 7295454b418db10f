// The arm drawn beside the infant (shaker/arm_pose.h): from the base pose the sinusoids
// produce (shaker/arm_motion.h), the shoulder, elbow, wrist and grip come back where the
// closed-form forward kinematics of SPEC §5.2 put them, written out here independently:
// joint k = Σ_{i<k} L_i (sin Θ_i, −cos Θ_i) in S, x flipped into G.
#include "ahtsim/shaker/arm_pose.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/shaker/arm_motion.h"

namespace ahtsim::shaker {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(ArmPose, RecoversTheArmOfTheReferenceShakesFromTheBasePoseAlone) {
  ShakerArm arm;  // SPEC §5.2's reference arm
  arm.segments = {{{0.30, 1.86, 0.18, 0.0132}, {0.26, 1.10, 0.11, 0.0065}, {0.08, 0.45, 0.05, 0.0009}}};
  arm.neutral_pose_rad = {20 * kDeg, 80 * kDeg, 0};
  arm.base_above_grip_m = 0.03;
  const ArmGeometry g{{0.30, 0.26, 0.08}, arm.neutral_pose_rad, 0.03};
  for (const double phase : {0.0, M_PI}) {  // the arc and the linear shake
    const ShakeSinusoids shake{2.0, {0.3, 0.5, 0.2}, phase};
    const ShakerArmMotion motion(arm, shake);
    for (double t = 0; t < 0.5; t += 0.037) {
      const double f = 2 * M_PI * 2.0 * t;
      const double th[3] = {20 * kDeg + 0.3 * std::sin(f), 80 * kDeg + 0.5 * std::sin(f + phase), 0.2 * std::sin(f + phase)};
      const double L[3] = {0.30, 0.26, 0.08};
      double x = 0, y = 0, cumulative = 0;
      const std::optional<ArmPose> p = arm_pose_from_base(g, motion.at(t).position);
      ASSERT_TRUE(p) << "t = " << t;
      EXPECT_NEAR(p->joint_m[0][0], 0.0, 1e-15);
      for (int k = 0; k < 3; ++k) {
        cumulative += th[k];
        x += L[k] * std::sin(cumulative), y -= L[k] * std::cos(cumulative);
        EXPECT_NEAR(p->joint_m[k + 1][0], -x, 1e-9) << "joint " << k + 1 << " phase " << phase << " t " << t;
        EXPECT_NEAR(p->joint_m[k + 1][1], y, 1e-9) << "joint " << k + 1 << " phase " << phase << " t " << t;
      }
    }
  }
}

TEST(ArmPose, ABaseOutOfReachHasNoArm) {
  const ArmGeometry g{{0.30, 0.26, 0.08}, {20 * kDeg, 80 * kDeg, 0}, 0.03};
  EXPECT_FALSE(arm_pose_from_base(g, PlanarPose{2.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace ahtsim::shaker
