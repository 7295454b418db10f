// The IMU analysis of a simulated lamb shake recovers what the simulation was given: the
// shaking frequency of the prescribed arm motion (SPEC §5.2) as the fundamental, and the
// sensor's saturation (SPEC §6, Imu::accelerometer_range_mps2 = 160 m/s² in lamb1) as the
// ceiling of every acceleration channel.
#include <gtest/gtest.h>

#include <cmath>

#include "ahtsim/io/imu_csv.h"
#include "ahtsim/analysis/imu_analysis.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::tools {
namespace {

TimeSeries sagittal_imu(const TimeSeries& run) {
  TimeSeries s;
  s.time_s = run.time_s;
  for (const char* name : {"head_imu_accel_x", "head_imu_accel_y", "head_imu_gyro_z"})
    s.columns.push_back(run.columns.at(static_cast<size_t>(run.find(name))));
  return select_time_window(s, 1.0, std::nullopt, "lamb1 shake");
}

TEST(ImuAnalysisOfASimulatedShake, FundamentalIsTheShakingFrequencyAndSaturationCaps) {
  for (double f : {1.42, 2.08}) {
    SimulateOptions s;
    s.model = "lamb1";
    s.frequency_hz = f;
    s.amplitudes_rad = {{0.1309, 0.1963, 0.1091}};  // half the reference arc shake's
    s.duration_s = 9.0;
    s.output_step_s = 0.004;  // 250 Hz, the thesis's IMU rate
    const SimulateRun run = run_simulate(s);
    ASSERT_TRUE(run.result.ok) << run.result.failure;
    const analysis::ImuAnalysis a = analysis::run_imu_analysis(sagittal_imu(run.result.series), {}, "lamb1 shake");
    EXPECT_EQ(a.reference_channel, "head_imu_gyro_z");
    // 8 s at 250 Hz: 0.125 Hz bins; the refined peak is within a tenth of a bin.
    EXPECT_NEAR(a.fundamental.frequency_hz, f, 0.0125) << f;
    const double range = run.model.imus.at(0).accelerometer_range_mps2;
    ASSERT_EQ(range, 160.0);
    for (size_t i = 0; i < 2; ++i) {
      EXPECT_LE(a.channels[i].cycles.maxima.mean, range);
      EXPECT_GE(a.channels[i].cycles.minima.mean, -range);
    }
    for (double v : a.acceleration_magnitude) EXPECT_LE(v, std::sqrt(2.0) * range * (1 + 1e-12));
  }
}

}  // namespace
}  // namespace ahtsim::tools
