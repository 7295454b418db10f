// IMU analysis (Tables 5.1/5.2 quantities) on synthetic signals with known answers: the
// fundamental frequency, |x|_f0, per-cycle extrema (mean ± sd) and acceleration-magnitude
// contact peaks.
#include "ahtsim/analysis/imu_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using namespace ahtsim;
using namespace ahtsim::analysis;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> grid(double rate_hz, double duration_s) {
  std::vector<double> t;
  for (size_t i = 0; static_cast<double>(i) / rate_hz <= duration_s + 1e-12; ++i) t.push_back(static_cast<double>(i) / rate_hz);
  return t;
}

}  // namespace

// x(t) = 3 + 10 sin(2π f t + 0.4) + 4 sin(4π f t + 1.1) at 250 Hz, f = 1.6 Hz, with the
// maxima of the signal known in closed form per cycle: the signal is periodic, so every
// cycle has the same max and min; a sample-grid offset makes them differ by at most the
// change within half a sample step. The exact extremes are found by dense evaluation.
TEST(ImuAnalysis, PerCycleExtremaOfAPeriodicSignal) {
  const double f = 1.6;
  auto x_of = [&](double t) { return 3 + 10 * std::sin(2 * kPi * f * t + 0.4) + 4 * std::sin(4 * kPi * f * t + 1.1); };
  double true_max = -1e9, true_min = 1e9;
  for (int i = 0; i < 100000; ++i) {
    const double v = x_of(i / (100000 * f));
    true_max = std::max(true_max, v), true_min = std::min(true_min, v);
  }
  const auto t = grid(250, 10);
  std::vector<double> x;
  for (double ti : t) x.push_back(x_of(ti));
  const CycleExtrema c = cycle_extrema(t, x, f, "x");
  // 10 s at 1.6 Hz: 16 periods, of which 15 (or 16) complete ones lie inside.
  EXPECT_GE(c.maxima.values.size(), 15u);
  EXPECT_LE(c.maxima.values.size(), 16u);
  // Max slope 2π f (10 + 8) ≈ 181/s: a sample 2 ms off the extreme is within ~1e-3·... of it
  // (the derivative is 0 there: error ≤ ½ |x''| (2 ms)² ≈ 0.5·(2π f)²(10+16)(4e-6) ≈ 0.005).
  EXPECT_NEAR(c.maxima.mean, true_max, 0.01);
  EXPECT_NEAR(c.minima.mean, true_min, 0.01);
  EXPECT_LT(c.maxima.sd, 0.01);
  EXPECT_LT(c.minima.sd, 0.01);
  // Boundaries are one period apart.
  for (size_t m = 1; m < c.boundaries_s.size(); ++m) EXPECT_NEAR(c.boundaries_s[m] - c.boundaries_s[m - 1], 1 / f, 1e-9);
  // Every maximum lies inside its own cycle, not at a cut.
  for (size_t m = 0; m < c.maxima.times_s.size(); ++m)
    EXPECT_GT(c.maxima.times_s[m] - c.boundaries_s.front() - m / f, 0.05 / f);
}

// Per-cycle maxima that alternate 120, 150, 120, 150 … (a spike every cycle whose height
// alternates): mean 135, sample sd = 15·√(n/(n−1)).
TEST(ImuAnalysis, PerCycleStatisticsOfVaryingSpikes) {
  const double f = 2.0;
  // From −0.1 s to 5.1 s: exactly 10 complete cycles (cut near 0, 0.5, …, 5 s) inside.
  std::vector<double> t;
  for (int i = -20; i <= 1020; ++i) t.push_back(i / 200.0);
  std::vector<double> x;
  for (double ti : t) {
    const double phase = f * ti - std::floor(f * ti);
    const int cycle = static_cast<int>(std::floor(f * ti));
    double v = 20 * std::sin(2 * kPi * f * ti);
    if (std::fabs(phase - 0.25) < 1e-9) v = cycle % 2 ? 150 : 120;  // the spike on a sample at the crest
    x.push_back(v);
  }
  const CycleExtrema c = cycle_extrema(t, x, f, "ax");
  ASSERT_EQ(c.maxima.values.size(), 10u);
  EXPECT_NEAR(c.maxima.mean, 135, 1e-9);
  EXPECT_NEAR(c.maxima.sd, 15 * std::sqrt(10.0 / 9.0), 1e-9);
  EXPECT_NEAR(c.minima.mean, -20, 1e-9);
}

TEST(ImuAnalysis, FitsTheFundamentalComponent) {
  const auto t = grid(100, 3);
  std::vector<double> x;
  for (double ti : t) x.push_back(2 + 5 * std::sin(2 * kPi * 1.5 * ti - 0.8));
  const auto fc = fit_fundamental(t, x, 1.5);
  EXPECT_NEAR(fc.mean, 2, 1e-9);
  EXPECT_NEAR(fc.amplitude, 5, 1e-9);
  EXPECT_NEAR(fc.phase_rad, -0.8, 1e-9);
}

// A synthetic sagittal IMU record: ax = 15 sin(ωt) with a 240 m/s² contact spike each cycle
// (a narrow Gaussian, 5 ms), az = 9.81 + 20 cos(2ωt), ωy = 10 sin(ωt + 1) rad/s, f = 1.8 Hz.
// The gyroscope is the reference: f0 = 1.8 Hz; |ωy|f0 = 10; one contact peak per cycle near
// √(240² + az²).
TEST(ImuAnalysis, FundamentalAndContactPeaksOfASyntheticShake) {
  const double f = 1.8, w = 2 * kPi * f;
  const auto t = grid(250, 10.0 - 1.0 / 250);  // 2500 samples: 18 whole periods, 0.1 Hz bins
  TimeSeries s;
  s.time_s = t;
  s.columns = {{"ax", "m/s^2", {}}, {"az", "m/s^2", {}}, {"wy", "rad/s", {}}};
  std::vector<double> spike_times;
  for (int m = 0; m < 18; ++m) spike_times.push_back(std::round((m + 0.25) / f * 250) / 250);  // on samples
  for (double ti : t) {
    double spike = 0;
    for (double ts : spike_times) spike += 240 * std::exp(-0.5 * std::pow((ti - ts) / 0.005, 2));
    s.columns[0].values.push_back(15 * std::sin(w * ti) + spike);
    s.columns[1].values.push_back(9.81 + 20 * std::cos(2 * w * ti));
    s.columns[2].values.push_back(10 * std::sin(w * ti + 1));
  }
  const ImuAnalysis a = run_imu_analysis(s, {}, "synthetic");
  EXPECT_EQ(a.reference_channel, "wy");
  EXPECT_NEAR(a.fundamental.frequency_hz, 1.8, 1e-6);
  EXPECT_NEAR(a.channels[2].amplitude_at_f0, 10, 1e-9);
  EXPECT_NEAR(a.channels[1].mean, 9.81, 1e-9);
  EXPECT_EQ(a.magnitude_channels.size(), 2u);
  ASSERT_EQ(a.contact_peaks.size(), 18u);
  for (size_t m = 0; m < 18; ++m) {
    EXPECT_NEAR(a.contact_peaks[m].time_s, spike_times[m], 1e-9);
    const double ts = spike_times[m];
    const double expected = std::hypot(15 * std::sin(w * ts) + 240, 9.81 + 20 * std::cos(2 * w * ts));
    EXPECT_NEAR(a.contact_peaks[m].value, expected, 0.02 * expected);
  }
  // The spikes sit within 2 ms of the crest of ax (255 there) and the trough of az (−10.19).
  EXPECT_NEAR(a.contact_peak_heights.mean, std::hypot(255, 9.81 - 20), 1.0);
  // ax's per-cycle maxima are the spikes, its minima the sinusoid's troughs.
  EXPECT_NEAR(a.channels[0].cycles.maxima.mean, 255, 0.5);
  EXPECT_NEAR(a.channels[0].cycles.minima.mean, -15, 0.1);
  // The JSON carries the numbers.
  const auto j = nlohmann::json::parse(format_imu_analysis_json(a));
  EXPECT_NEAR(j["fundamental"]["frequency_hz"].get<double>(), 1.8, 1e-6);
  EXPECT_EQ(j["acceleration_magnitude"]["contact_peaks"].size(), 18u);
}

TEST(ImuAnalysis, BadInputsAreErrors) {
  TimeSeries s;
  s.time_s = grid(100, 0.3);
  s.columns = {{"temp", "degC", std::vector<double>(s.rows(), 1.0)}};
  EXPECT_NE(ahtsim_test::error_of([&] { run_imu_analysis(s, {}, "rec.csv"); }).find("column 'temp'"), std::string::npos);
  s.columns = {{"wy", "rad/s", {}}};
  for (double ti : s.time_s) s.columns[0].values.push_back(std::sin(2 * kPi * 2 * ti));
  const std::string short_record = ahtsim_test::error_of([&] { run_imu_analysis(s, {}, "rec.csv"); });
  EXPECT_NE(short_record.find("no"), std::string::npos) << short_record;
  ImuAnalysisOptions o;
  o.reference_channel = "gyro_q";
  s.time_s = grid(100, 3);
  s.columns[0].values.assign(s.rows(), 0.0);
  EXPECT_NE(ahtsim_test::error_of([&] { run_imu_analysis(s, o, "rec.csv"); }).find("'gyro_q'"), std::string::npos);
}
