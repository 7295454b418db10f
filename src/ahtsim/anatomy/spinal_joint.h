#pragma once
// The joint of a functional spinal unit (SPEC §1, §10; thesis §4.1.2): the child bone's
// anatomical frame relative to the parent's, as 3 translations + body-fixed X-Y-Z (1-2-3)
// Euler angles, and the model joint that reproduces it in the neutral pose with its centre
// halfway between the two origins.
#include <string>

#include <Eigen/Core>

#include "ahtsim/anatomy/rigid_transform.h"
#include "ahtsim/model/model.h"

namespace ahtsim::anatomy {

struct FsuTransform {
  RigidTransform child_in_parent = RigidTransform::Identity();  ///< x_parent = R x_child + t
  /// t: the child origin in the parent frame (m) — the translation applied first, in the
  /// parent frame's axes, before the rotation about the translated frame (model.h's order).
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_xyz_rad = Eigen::Vector3d::Zero();  ///< body-fixed 1-2-3 angles of R
  Eigen::Vector3d joint_centre_in_parent_m = Eigen::Vector3d::Zero();  ///< t / 2
};

/// The FSU transform from the two bones' frames in one (e.g. CT) coordinate system.
FsuTransform functional_spinal_unit(const RigidTransform& parent_frame,
                                    const RigidTransform& child_frame);

/// The FSU transform projected onto the sagittal plane: t_z = 0 and only the z Euler angle
/// (R's rotation about z: atan2(R10, R00)) kept, so the joint qualifies for the planar chain
/// engine. The dropped parts are what the caller should report.
FsuTransform sagittal_projection(const FsuTransform& fsu);

/// A one-coordinate joint (rotation about the parent joint frame's z, SPEC §1) whose joint
/// frames coincide at the joint centre (t/2 in the parent) in the neutral pose and carry the
/// parent's orientation, so that at angle 0 the child sits exactly at `fsu`:
/// frame_in_parent = (t/2, 0), frame_in_child = (−Rᵀt/2, angles of Rᵀ).
Joint sagittal_joint(const std::string& name, const std::string& parent, const std::string& child,
                     const FsuTransform& fsu);

/// Stretches a joint axially by `stretch_m` along the parent joint frame's y axis, keeping its
/// centre halfway between the origins: the child (and all it carries) moves by stretch_m.
void stretch_axially(Joint& joint, double stretch_m);

}  // namespace ahtsim::anatomy
