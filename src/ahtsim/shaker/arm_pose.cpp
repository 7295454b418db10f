#include "ahtsim/shaker/arm_pose.h"

#include <cmath>

namespace ahtsim::shaker {

std::optional<ArmPose> arm_pose_from_base(const ArmGeometry& arm, const PlanarPose& base) {
  // In the shaker frame S (x_S = −x_G, y_S = y_G; rotations about z flip, shaker/arm_motion.h)
  // the base pitch is −Δβ, the hand's turn from neutral, so the hand's absolute angle is
  // Θ₃ = β⁰ + Δβ and the base sits R(Δβ) (0, h) above the grip.
  const double beta0 = arm.neutral_pose_rad[0] + arm.neutral_pose_rad[1] + arm.neutral_pose_rad[2];
  const double db = -base.pitch_rad, theta3 = beta0 + db, h = arm.base_above_grip_m;
  const double base_x = -base.x_m, base_y = base.y_m;
  const double grip_x = base_x + h * std::sin(db), grip_y = base_y - h * std::cos(db);
  // Segment i points along u(Θ) = (sin Θ, −cos Θ) in S (shaker/arm.h).
  const double wrist_x = grip_x - arm.length_m[2] * std::sin(theta3);
  const double wrist_y = grip_y + arm.length_m[2] * std::cos(theta3);
  const double l1 = arm.length_m[0], l2 = arm.length_m[1];
  const double d2 = wrist_x * wrist_x + wrist_y * wrist_y;
  // Law of cosines for the elbow's relative angle; its sign is the neutral pose's.
  const double cos_el = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (!(std::abs(cos_el) <= 1 + 1e-9)) return std::nullopt;
  const double el = std::copysign(std::acos(std::fmin(1.0, std::fmax(-1.0, cos_el))),
                                  arm.neutral_pose_rad[1] == 0 ? 1.0 : arm.neutral_pose_rad[1]);
  // The wrist's direction from the shoulder is u(Θ_w) with Θ_w = atan2(x, −y); the upper arm
  // lies the elbow's half-angle offset from it: Θ₁ = Θ_w − atan2(l2 sin θ_el, l1 + l2 cos θ_el).
  const double theta1 = std::atan2(wrist_x, -wrist_y) - std::atan2(l2 * std::sin(el), l1 + l2 * std::cos(el));
  const double elbow_x = l1 * std::sin(theta1), elbow_y = -l1 * std::cos(theta1);
  ArmPose p;
  p.joint_m[0] = {0.0, 0.0};
  p.joint_m[1] = {-elbow_x, elbow_y};  // S → G: x flips
  p.joint_m[2] = {-wrist_x, wrist_y};
  p.joint_m[3] = {-grip_x, grip_y};
  return p;
}

}  // namespace ahtsim::shaker
