#pragma once
// A rigid transform X = (R, p): x_outer = R · x_inner + p. An anatomical frame is a rigid
// transform from the bone's frame to the coordinate system its landmarks were given in
// (the CT scanner's, or the mesh's); R's columns are the frame's x, y, z axes.
#include <Eigen/Core>

namespace ahtsim::anatomy {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return rotation * x + translation_m; }
  RigidTransform inverse() const {
    return {rotation.transpose(), -(rotation.transpose() * translation_m)};
  }
  /// this ∘ inner: first inner, then this.
  RigidTransform compose(const RigidTransform& inner) const {
    return {rotation * inner.rotation, rotation * inner.translation_m + translation_m};
  }
  /// 4×4 homogeneous matrix.
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = rotation;
    m.topRightCorner<3, 1>() = translation_m;
    return m;
  }
};

}  // namespace ahtsim::anatomy
