#include "ahtsim/numerics/euler_xyz.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using ahtsim::numerics::body_xyz_from_rotation;
using ahtsim::numerics::rotation_from_body_xyz;

// Independent truth: the elementary rotations written out by hand (SPEC §1: R = Rx Ry Rz).
Eigen::Matrix3d rx(double q) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(q), -std::sin(q), 0, std::sin(q), std::cos(q);
  return r;
}
Eigen::Matrix3d ry(double q) {
  Eigen::Matrix3d r;
  r << std::cos(q), 0, std::sin(q), 0, 1, 0, -std::sin(q), 0, std::cos(q);
  return r;
}
Eigen::Matrix3d rz(double q) {
  Eigen::Matrix3d r;
  r << std::cos(q), -std::sin(q), 0, std::sin(q), std::cos(q), 0, 0, 0, 1;
  return r;
}

TEST(EulerXyz, IsTheBodyFixedProductOfElementaryRotations) {
  const Eigen::Vector3d q(0.3, -0.7, 1.9);
  EXPECT_LT((rotation_from_body_xyz(q) - rx(q[0]) * ry(q[1]) * rz(q[2])).norm(), 1e-15);
  // A sagittal rotation about z tilts +x toward +y (SPEC §1: extension positive).
  EXPECT_NEAR((rotation_from_body_xyz({0, 0, 0.1}) * Eigen::Vector3d::UnitX()).y(),
              std::sin(0.1), 1e-15);
}

TEST(EulerXyz, AnglesRoundTripOverTheirRange) {
  for (double a : {-3.0, -1.2, 0.0, 0.4, 2.9})
    for (double b : {-1.5, -0.6, 0.0, 0.8, 1.5})
      for (double c : {-3.1, -0.2, 0.0, 1.1, 3.0}) {
        const Eigen::Vector3d q(a, b, c);
        EXPECT_LT((body_xyz_from_rotation(rotation_from_body_xyz(q)) - q).norm(), 1e-12)
            << a << " " << b << " " << c;
      }
}

TEST(EulerXyz, GimbalLockGivesTheSameRotation) {
  const Eigen::Matrix3d R = rotation_from_body_xyz({0.4, M_PI / 2, -0.3});
  const Eigen::Vector3d q = body_xyz_from_rotation(R);
  EXPECT_DOUBLE_EQ(q[2], 0.0);
  EXPECT_LT((rotation_from_body_xyz(q) - R).norm(), 1e-12);
}

}  // namespace
