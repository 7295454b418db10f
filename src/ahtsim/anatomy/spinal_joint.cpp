#include "ahtsim/anatomy/spinal_joint.h"

#include <cmath>

#include "ahtsim/numerics/euler_xyz.h"

namespace ahtsim::anatomy {
namespace {

Vec3 to_vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d from_vec3(const Vec3& v) { return {v[0], v[1], v[2]}; }

FsuTransform from_transform(const RigidTransform& X) {
  FsuTransform f;
  f.child_in_parent = X;
  f.translation_m = X.translation();
  f.euler_xyz_rad = numerics::xyz_body_fixed_from_rotation(X.linear());
  f.joint_centre_in_parent_m = 0.5 * X.translation();
  return f;
}

}  // namespace

FsuTransform functional_spinal_unit(const RigidTransform& parent_frame,
                                    const RigidTransform& child_frame) {
  return from_transform(parent_frame.inverse() * child_frame);
}

FsuTransform sagittal_projection(const FsuTransform& fsu) {
  const Eigen::Matrix3d& R = fsu.child_in_parent.linear();
  RigidTransform X = RigidTransform::Identity();
  X.linear() = numerics::rotation_from_xyz_body_fixed({0, 0, std::atan2(R(1, 0), R(0, 0))});
  X.translation() = Eigen::Vector3d(fsu.translation_m.x(), fsu.translation_m.y(), 0.0);
  return from_transform(X);
}

Joint sagittal_joint(const std::string& name, const std::string& parent, const std::string& child,
                     const FsuTransform& fsu) {
  const Eigen::Matrix3d& R = fsu.child_in_parent.linear();
  const Eigen::Vector3d half = 0.5 * fsu.translation_m;
  Joint j;
  j.name = name;
  j.parent = parent;
  j.child = child;
  j.frame_in_parent.position_m = to_vec3(half);
  j.frame_in_child.position_m = to_vec3(-(R.transpose() * half));
  j.frame_in_child.orientation_rad = to_vec3(numerics::xyz_body_fixed_from_rotation(R.transpose()));
  Coordinate c;
  c.name = name + "_angle";
  c.axis = Axis::kRotationZ;
  j.coordinates.push_back(c);
  return j;
}

void stretch_axially(Joint& joint, double stretch_m) {
  const Eigen::Matrix3d Rp = numerics::rotation_from_xyz_body_fixed(from_vec3(joint.frame_in_parent.orientation_rad));
  const Eigen::Matrix3d Rc = numerics::rotation_from_xyz_body_fixed(from_vec3(joint.frame_in_child.orientation_rad));
  const Eigen::Vector3d axis_in_parent = Rp.col(1);  // the parent joint frame's y
  // In the neutral pose the joint frames coincide, so the same axis in child coordinates is
  // Rc's y column; moving each frame by half the stretch keeps the centre halfway.
  joint.frame_in_parent.position_m =
      to_vec3(from_vec3(joint.frame_in_parent.position_m) + 0.5 * stretch_m * axis_in_parent);
  joint.frame_in_child.position_m =
      to_vec3(from_vec3(joint.frame_in_child.position_m) - 0.5 * stretch_m * Rc.col(1));
}

}  // namespace ahtsim::anatomy
