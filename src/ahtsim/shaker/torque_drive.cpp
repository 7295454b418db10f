#include "ahtsim/shaker/torque_drive.h"

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "ahtsim/error.h"

namespace ahtsim::shaker {

ArmDrive make_arm_drive(const ShakerArm& arm, const ArmTorqueProfile& profile, double strength_factor) {
  if (!(strength_factor > 0.0) || !std::isfinite(strength_factor))
    throw Error("shaker strength " + std::to_string(strength_factor) + ": must be a positive factor");
  if (!arm.ranges)
    throw Error("shaker '" + arm.name + "': the torque-driven shaker needs the arm's ranges of motion ([range_of_motion])");
  ArmDrive d;
  d.arms = 2;  // both arms in phase and symmetric, as one (SPEC §14.1)
  for (int i = 0; i < 3; ++i) {
    const ArmSegment& s = arm.segments[i];
    d.segments[i] = {s.length_m, d.arms * s.mass_kg, s.com_from_proximal_m, d.arms * s.inertia_zz_kgm2};
    d.limit_positive_Nm[i] = arm.torque_limits[i].positive_Nm * strength_factor;
    d.limit_negative_Nm[i] = arm.torque_limits[i].negative_Nm * strength_factor;
  }
  d.neutral_pose_rad = arm.neutral_pose_rad;
  d.base_above_grip_m = arm.base_above_grip_m;
  d.ranges = *arm.ranges;
  d.profile = profile;
  return d;
}

ArmTorqueProfile inverse_dynamics_profile(const ShakerArm& arm, const ShakeSinusoids& shake, const RigidLoad& base_load,
                                          const std::vector<BaseLoadSample>& samples) {
  if (samples.size() < 2) throw Error("inverse_dynamics_profile: needs at least two samples of the prescribed run");
  ArmTorqueProfile p;
  p.ramp_s = 0.0;
  p.add_static_torque = false;
  p.initial_rates_rad_per_s = arm_angles(arm, shake, 0.0).rate_rad_per_s;
  p.source = "inverse dynamics of the prescribed shake (SPEC §5.3, neck-load variant, impacts included)";
  for (const BaseLoadSample& x : samples) {
    // Ground G → shaker frame S: x flips, z flips (arm_motion.h); half the load per arm,
    // as summarise_kinetics_with_base_load takes it.
    const Eigen::Vector2d force_S(-0.5 * x.force_x_N, 0.5 * x.force_y_N);
    const Eigen::Vector2d at_S(-x.base_x_m, x.base_y_m);
    const JointTorques tq = arm_joint_torques_with_loads(arm, shake, base_load, x.time_s, force_S, -0.5 * x.moment_z_Nm, at_S);
    for (int j = 0; j < 3; ++j) {
      p.joints[j].knot_time_s.push_back(x.time_s);
      p.joints[j].knot_torque_Nm.push_back(tq.torque_Nm[j]);
    }
  }
  return p;
}

}  // namespace ahtsim::shaker
