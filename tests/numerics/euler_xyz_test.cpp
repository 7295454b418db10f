// Body-fixed X-Y-Z Euler angles (numerics/euler_xyz, SPEC §1) against Simbody's own
// BodyRotationSequence (an independent implementation, the one the engines use).
#include <gtest/gtest.h>

#include <random>

#include <SimTKcommon.h>

#include "ahtsim/numerics/euler_xyz.h"

namespace {

TEST(EulerXyz, MatchesSimbodyBodyFixedSequenceAndRoundTrips) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d a(angle(rng), pitch(rng), angle(rng));
    const SimTK::Rotation R(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis);
    const Eigen::Matrix3d mine = ahtsim::numerics::rotation_from_xyz_body_fixed(a);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(mine(r, c), R[r][c], 1e-14);
    EXPECT_LT((ahtsim::numerics::xyz_body_fixed_from_rotation(mine) - a).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(EulerXyz, GimbalLockKeepsTheRotation) {
  const Eigen::Vector3d a(0.4, M_PI / 2, -0.3);
  const Eigen::Matrix3d R = ahtsim::numerics::rotation_from_xyz_body_fixed(a);
  const Eigen::Vector3d back = ahtsim::numerics::xyz_body_fixed_from_rotation(R);
  EXPECT_EQ(back[2], 0.0);
  EXPECT_LT((ahtsim::numerics::rotation_from_xyz_body_fixed(back) - R).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
