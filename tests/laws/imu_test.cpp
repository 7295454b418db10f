// The simulated IMU law (SPEC §6): specific force a − g in the sensor frame (+g upward at
// rest), gyroscope ω in the sensor frame, and per-axis accelerometer saturation at ±range
// (the thesis's sensor saturated at 160 m/s², Table 5.2's zero σ for Lamb2).
#include "ahtsim/laws/imu.h"

#include <gtest/gtest.h>

#include <cmath>

using ahtsim::laws::imu_reading;

namespace {
const Eigen::Vector3d kGravity(0, -9.80665, 0);
}

TEST(ImuLaw, AtRestReadsGravityUpward) {
  const auto r = imu_reading(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), kGravity, Eigen::Vector3d::Zero(), 0);
  EXPECT_DOUBLE_EQ(r.specific_force_mps2.y(), 9.80665);
  EXPECT_DOUBLE_EQ(r.specific_force_mps2.x(), 0);
  EXPECT_DOUBLE_EQ(r.angular_velocity_rad_per_s.norm(), 0);
}

// A sensor rolled 90° about z (its x axis along ground y): gravity shows on its x axis, and
// ground ω about z stays about the sensor's z.
TEST(ImuLaw, ExpressesReadingsInTheSensorFrame) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto r = imu_reading(R, Eigen::Vector3d(3, 0, 0), kGravity, Eigen::Vector3d(0, 0, 2), 0);
  EXPECT_NEAR(r.specific_force_mps2.x(), 9.80665, 1e-12);
  EXPECT_NEAR(r.specific_force_mps2.y(), -3, 1e-12);
  EXPECT_NEAR(r.angular_velocity_rad_per_s.z(), 2, 1e-12);
}

TEST(ImuLaw, AccelerometerSaturatesPerAxisAtItsRange) {
  const Eigen::Vector3d a(250, -300, 40);  // a contact spike
  const auto clipped = imu_reading(Eigen::Matrix3d::Identity(), a, kGravity, Eigen::Vector3d(0, 0, 50), 160);
  EXPECT_DOUBLE_EQ(clipped.specific_force_mps2.x(), 160);
  EXPECT_DOUBLE_EQ(clipped.specific_force_mps2.y(), -160);  // −300 + 9.81 is below −160
  EXPECT_DOUBLE_EQ(clipped.specific_force_mps2.z(), 40);    // within range: unchanged
  EXPECT_DOUBLE_EQ(clipped.angular_velocity_rad_per_s.z(), 50);  // the gyroscope never clips here
  const auto open = imu_reading(Eigen::Matrix3d::Identity(), a, kGravity, Eigen::Vector3d::Zero(), 0);
  EXPECT_DOUBLE_EQ(open.specific_force_mps2.x(), 250);
  EXPECT_DOUBLE_EQ(open.specific_force_mps2.y(), -300 + 9.80665);
}
