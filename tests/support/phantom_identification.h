#pragma once
// The [data] section of the small synthetic phantom identifications the identify tests
// write (IMU file imu.csv beside the identification file; columns ax, gy): the head
// accelerometer's x channel and, unless `with_gyro` is false, the gyroscope's z channel,
// with the stationary-sensor σ of SPEC §9.
#include <string>

namespace ahtsim_test {

inline std::string phantom_imu_data_section(bool with_gyro = true) {
  std::string s = R"([data]
file = "imu.csv"
[[data.channels]]
name = "a_x"
column = "ax"
unit = "m/s^2"
simulated = "head_imu_accel_x"
sigma = 0.1
)";
  if (with_gyro) s += R"([[data.channels]]
name = "omega_y"
column = "gy"
unit = "rad/s"
simulated = "head_imu_gyro_z"
sigma = 0.005
)";
  return s;
}

}  // namespace ahtsim_test
