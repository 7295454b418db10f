#include "ahtsim/numerics/euler_xyz.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace ahtsim::numerics {

Eigen::Matrix3d rotation_from_xyz_body_fixed(const Eigen::Vector3d& a) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(a[0], Vector3d::UnitX()) * AngleAxisd(a[1], Vector3d::UnitY()) *
          AngleAxisd(a[2], Vector3d::UnitZ()))
      .toRotationMatrix();
}

// With c = cos, s = sin: R(0,2) = s2, R(1,2) = −s1 c2, R(2,2) = c1 c2, R(0,1) = −c2 s3,
// R(0,0) = c2 c3; at c2 = 0, R(1,0) = s1 (s3 = 0) and R(1,1) = c1.
Eigen::Vector3d xyz_body_fixed_from_rotation(const Eigen::Matrix3d& R) {
  const double s2 = std::clamp(R(0, 2), -1.0, 1.0);
  const double a2 = std::asin(s2);
  const double c2 = std::hypot(R(0, 0), R(0, 1));
  if (c2 < 1e-12) return {std::atan2(R(1, 0), R(1, 1)), a2, 0.0};
  return {std::atan2(-R(1, 2), R(2, 2)), a2, std::atan2(-R(0, 1), R(0, 0))};
}

}  // namespace ahtsim::numerics
