#pragma once
// Where the shaker's arm is, in the model's ground frame G, when the infant's base (T2) is at
// a given pose (SPEC §5.2): the inverse of the grip-to-base attachment of shaker/arm_motion.h.
// The torso is welded to the hand, so the base pose fixes the hand's angle and the grip point;
// the wrist is one hand length back along the hand, and the elbow is the two-link solution
// (upper arm from the shoulder at G's origin, forearm to the wrist) on the side of the
// neutral pose's elbow flexion. Used to draw the arm beside the infant (report/animation_page.h),
// for shakes driven by the sinusoids and by torques alike, from the recorded base pose alone.
#include <array>
#include <optional>

#include "ahtsim/motion/base_motion.h"

namespace ahtsim::shaker {

/// The arm's geometry that places it (a ShakerArm's or an ArmDrive's).
struct ArmGeometry {
  std::array<double, 3> length_m{0, 0, 0};          ///< upper arm, forearm, hand (to grip)
  std::array<double, 3> neutral_pose_rad{0, 0, 0};  ///< θ_sh⁰, θ_el⁰, θ_wr⁰
  double base_above_grip_m = 0.0;
};

/// Shoulder, elbow, wrist and grip in G (x, y in m; the arm is planar in G's x-y plane).
struct ArmPose {
  std::array<std::array<double, 2>, 4> joint_m{};  ///< shoulder, elbow, wrist, grip
};

/// The arm's pose for a base pose in G, or none when the wrist is out of the arm's reach
/// (the base pose was not produced by this arm).
std::optional<ArmPose> arm_pose_from_base(const ArmGeometry& arm, const PlanarPose& base);

}  // namespace ahtsim::shaker
