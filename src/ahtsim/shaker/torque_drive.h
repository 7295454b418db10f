#pragma once
// The torque-driven shaker from a shaker file's arm (SPEC §14.1): the coupled system's
// ArmDrive (motion/arm_drive.h), and the joint torques that the existing inverse dynamics
// (SPEC §5.3, neck-load variant, impacts included) computes for a prescribed shake, as a
// knot spline — driving the coupled system with them reproduces the shake (SPEC §14.1's
// limit). Pure functions, no I/O.
#include <vector>

#include "ahtsim/motion/arm_drive.h"
#include "ahtsim/shaker/arm.h"
#include "ahtsim/shaker/arm_kinetics.h"

namespace ahtsim::shaker {

/// The two arms as one (SPEC §14.1): each segment's mass and inertia × 2, limits (thesis
/// Table 6.7) × strength per arm (the engine doubles them with the torque), the arm's
/// ranges and `profile`. Throws ahtsim::Error naming what is missing (ranges of motion)
/// or a strength that is not positive.
ArmDrive make_arm_drive(const ShakerArm& arm, const ArmTorqueProfile& profile, double strength_factor);

/// Per-arm joint torques of `shake` by inverse dynamics with the torso rigid plus the actual
/// load of the neck and head on it (SPEC §5.3's neck-load variant, impacts included), at the
/// samples of a prescribed run, as a knot spline per joint; no ramp, no static torque added
/// (the torques already hold gravity), initial rates those of the shake at t = 0.
ArmTorqueProfile inverse_dynamics_profile(const ShakerArm& arm, const ShakeSinusoids& shake,
                                          const RigidLoad& base_load_per_arm, const std::vector<BaseLoadSample>& samples);

}  // namespace ahtsim::shaker
