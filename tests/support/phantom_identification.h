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

/// The base-shake numbers of a [synthetic] recipe (all required, io/identification_file.cpp):
/// a 2.5 Hz, 2 cm fore-aft shake with a 15 % second harmonic, as the phantom examples use.
inline std::string synthetic_shake_recipe() {
  return R"(frequency_hz = 2.5
amplitude_m = 0.02
second_harmonic = 0.15
second_harmonic_phase_rad = 0.7
y_amplitude_ratio = 0.1
pitch_amplitude_rad = 0.02
pitch_phase_rad = 0.4
ramp_s = 0.5
base_noise_m = 0.0002
)";
}

}  // namespace ahtsim_test
