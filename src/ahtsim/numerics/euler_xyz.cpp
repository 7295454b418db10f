#include "ahtsim/numerics/euler_xyz.h"

#include <cmath>

namespace ahtsim::numerics {

Eigen::Matrix3d rotation_from_body_xyz(const Eigen::Vector3d& q) {
  return (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// With c_i = cos q_i, s_i = sin q_i, R = Rx Ry Rz has
//   R(0,2) = s2,  R(0,0) = c2 c3,  R(0,1) = -c2 s3,  R(1,2) = -s1 c2,  R(2,2) = c1 c2,
// and at the lock (c2 = 0, q3 := 0): R(1,0) = s1, R(1,1) = c1.
Eigen::Vector3d body_xyz_from_rotation(const Eigen::Matrix3d& R) {
  const double s2 = std::max(-1.0, std::min(1.0, R(0, 2)));
  const double c2 = std::hypot(R(0, 0), R(0, 1));
  if (c2 > 1e-12) {
    return {std::atan2(-R(1, 2), R(2, 2)), std::atan2(s2, c2), std::atan2(-R(0, 1), R(0, 0))};
  }
  return {std::atan2(R(1, 0), R(1, 1)), std::atan2(s2, c2), 0.0};
}

}  // namespace ahtsim::numerics
