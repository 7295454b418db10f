#pragma once
// Rigid transforms of the anatomy toolset are Eigen isometries, as in registration.h:
// x_outer = X * x_inner, X.linear() the rotation (for an anatomical frame its columns are the
// frame's x, y, z axes in the outer system), X.translation() the origin. An anatomical frame
// maps the bone's frame to the coordinate system its landmarks were given in (the CT
// scanner's, or the mesh's).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ahtsim::anatomy {

using RigidTransform = Eigen::Isometry3d;

/// The isometry x ↦ R x + p.
inline RigidTransform rigid_transform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  RigidTransform X = RigidTransform::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

}  // namespace ahtsim::anatomy
