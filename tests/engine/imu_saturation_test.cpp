// Accelerometer saturation as a model field (Imu::accelerometer_range_mps2, SPEC §6), on both
// engines: saturation is a property of the sensor only, so a run with a range must record
// exactly the unlimited run's accelerometer clipped to ±range, and the same gyroscope.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::tools {
namespace {

const TimeSeries::Column& column(const TimeSeries& s, const std::string& name) {
  const int i = s.find(name);
  EXPECT_GE(i, 0) << name;
  return s.columns.at(static_cast<size_t>(std::max(i, 0)));
}

SimulateRun shake(const std::string& engine, double range_mps2) {
  SimulateOptions s;
  s.engine = engine;
  s.duration_s = 0.6;
  s.output_step_s = 0.002;
  if (range_mps2 > 0) s.sets.push_back({"imus.head_imu.accelerometer_range_mps2", range_mps2});
  SimulateRun run = run_simulate(s);
  EXPECT_TRUE(run.result.ok) << run.result.failure;
  return run;
}

void expect_clipped(const std::string& engine) {
  const SimulateRun open = shake(engine, 0);
  const auto& ax = column(open.result.series, "head_imu_accel_x").values;
  const double peak = std::fabs(*std::max_element(ax.begin(), ax.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); }));
  ASSERT_GT(peak, 20.0) << "the shake must accelerate the head";
  const double range = 0.5 * peak;
  const SimulateRun clipped = shake(engine, range);
  EXPECT_DOUBLE_EQ(clipped.model.imus.at(0).accelerometer_range_mps2, range);
  size_t at_limit = 0;
  for (const char* axis : {"x", "y", "z"}) {
    const auto& a = column(open.result.series, std::string("head_imu_accel_") + axis).values;
    const auto& b = column(clipped.result.series, std::string("head_imu_accel_") + axis).values;
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(b[k], std::clamp(a[k], -range, range), 1e-9 * peak) << engine << " " << axis << " row " << k;
      at_limit += std::fabs(b[k]) == range;
    }
  }
  EXPECT_GT(at_limit, 0u);
  const auto& g1 = column(open.result.series, "head_imu_gyro_z").values;
  const auto& g2 = column(clipped.result.series, "head_imu_gyro_z").values;
  for (size_t k = 0; k < g1.size(); ++k) EXPECT_NEAR(g1[k], g2[k], 1e-9 * (1 + std::fabs(g1[k])));
}

TEST(ImuSaturation, ChainEngineClipsTheRecordedAccelerometer) { expect_clipped("chain"); }
TEST(ImuSaturation, SimbodyEngineClipsTheRecordedAccelerometer) { expect_clipped("simbody"); }

}  // namespace
}  // namespace ahtsim::tools
