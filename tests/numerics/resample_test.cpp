// Anti-aliased resampling: a pure tone below the new Nyquist frequency keeps its amplitude
// and phase (no delay: the filter is zero-phase), a tone above it is removed, DC and slopes
// pass exactly, and the design follows the Kaiser formulas stated in the header.
#include "ahtsim/numerics/resample.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using ahtsim::resample;
using ahtsim::ResampleOptions;
using ahtsim_test::error_of;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> tone(double f_hz, double rate_hz, size_t n, double phase = 0.3) {
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = std::sin(2 * kPi * f_hz * static_cast<double>(i) / rate_hz + phase);
  return x;
}

// Largest |y_k − expected(t_k)| over the output samples at least `margin_s` from either end.
template <class F>
double interior_error(const std::vector<double>& y, double rate_hz, double margin_s, F expected) {
  const double end_s = static_cast<double>(y.size() - 1) / rate_hz;
  double worst = 0;
  for (size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    if (t < margin_s || t > end_s - margin_s) continue;
    worst = std::max(worst, std::fabs(y[k] - expected(t)));
  }
  return worst;
}

}  // namespace

TEST(Resample, DesignFor250To100Hz) {
  const auto d = ahtsim::design_resampler(250, 100);
  EXPECT_DOUBLE_EQ(d.passband_edge_hz, 40);
  EXPECT_DOUBLE_EQ(d.stopband_edge_hz, 50);
  EXPECT_DOUBLE_EQ(d.cutoff_hz, 45);
  EXPECT_NEAR(d.kaiser_beta, 0.1102 * (80 - 8.7), 1e-12);
  // (80 − 7.95) / (2.285 · 2π · 10/250) / 2 = 62.7 input samples.
  EXPECT_NEAR(d.half_length_s * 250, 72.05 / (2.285 * 2 * kPi * 0.04) / 2, 1e-9);
}

// Tones in the passband (2, 10, 30, 39 Hz) keep amplitude and phase to 1e-3 (the Kaiser
// design's ripple is ≈ 1e-4 at 80 dB) at every interior output instant; the output grid is
// t_k = k / 100 s over the input's span.
TEST(Resample, ToneBelowTheNewNyquistKeepsItsAmplitude) {
  const size_t n = 2501;  // 10 s at 250 Hz
  for (double f : {2.0, 10.0, 30.0, 39.0}) {
    const auto y = resample(tone(f, 250, n), 250, 100);
    ASSERT_EQ(y.size(), 1001u);
    const double err = interior_error(y, 100, 0.3, [&](double t) { return std::sin(2 * kPi * f * t + 0.3); });
    EXPECT_LT(err, 1e-3) << f << " Hz";
  }
}

// Above the new Nyquist (50 Hz) nothing may alias back: a 60 Hz or 110 Hz tone (which
// plain decimation would fold to 40 Hz and 10 Hz) leaves at most 1e-4 (−80 dB).
TEST(Resample, ToneAboveTheNewNyquistIsRemoved) {
  for (double f : {60.0, 110.0}) {
    const auto y = resample(tone(f, 250, 2501), 250, 100);
    EXPECT_LT(interior_error(y, 100, 0.3, [](double) { return 0.0; }), 1e-4) << f << " Hz";
  }
}

TEST(Resample, ConstantsAndSlopesPassExactlyIncludingTheEnds) {
  std::vector<double> x(1000);
  for (size_t i = 0; i < x.size(); ++i) x[i] = 3.0 - 0.5 * static_cast<double>(i) / 250;
  const auto y = resample(x, 250, 100);
  EXPECT_LT(interior_error(y, 100, 0.0, [](double t) { return 3.0 - 0.5 * t; }), 1e-9);
}

// Any rate ratio: 250 → 99.7 Hz (irrational-like) and upsampling 100 → 250 Hz.
TEST(Resample, ArbitraryRatesKeepAPassbandTone) {
  const auto y = resample(tone(5, 250, 2501), 250, 99.7);
  EXPECT_LT(interior_error(y, 99.7, 0.3, [](double t) { return std::sin(2 * kPi * 5 * t + 0.3); }), 1e-3);
  const auto up = resample(tone(5, 100, 1001), 100, 250);
  EXPECT_EQ(up.size(), 2501u);
  EXPECT_LT(interior_error(up, 250, 0.3, [](double t) { return std::sin(2 * kPi * 5 * t + 0.3); }), 1e-3);
}

TEST(Resample, TimeSeriesNeedsUniformSampling) {
  ahtsim::TimeSeries s;
  s.time_s = {0.0, 0.004, 0.008, 0.013, 0.016};
  s.columns = {{"a", "m/s^2", {1, 1, 1, 1, 1}}};
  const std::string msg = error_of([&] { ahtsim::resample(s, 100, "rec.csv"); });
  EXPECT_NE(msg.find("rec.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("row 4"), std::string::npos) << msg;
  s.time_s = {1.0, 1.004, 1.008, 1.012, 1.016};
  const auto r = ahtsim::resample(s, 100, "rec.csv");
  ASSERT_EQ(r.rows(), 2u);
  EXPECT_DOUBLE_EQ(r.time_s[1], 1.01);
  EXPECT_NEAR(r.columns[0].values[1], 1.0, 1e-12);
  EXPECT_EQ(r.columns[0].unit, "m/s^2");
}

TEST(Resample, BadArgumentsAreErrors) {
  EXPECT_NE(error_of([] { resample({1, 2, 3}, 0, 100); }).find("input rate"), std::string::npos);
  EXPECT_NE(error_of([] { resample({1}, 250, 100); }).find("at least 2"), std::string::npos);
  ResampleOptions o;
  o.passband_fraction = 1.2;
  EXPECT_NE(error_of([&] { resample({1, 2, 3}, 250, 100, o); }).find("passband"), std::string::npos);
  EXPECT_NE(error_of([] { resample({1, NAN, 3}, 250, 100); }).find("sample 2"), std::string::npos);
}

// The phase table (Resampler) against the direct evaluation of every kernel value: the same
// filter, so the outputs agree to rounding (1e-12 of the signal's scale) for rational ratios
// (tabulated, including upsampling and ratios with Q up to 7) and for a ratio with no small
// P/Q (evaluated directly), on a random signal with the odd-reflection ends included.
TEST(Resample, PhaseTableEqualsDirectEvaluation) {
  std::vector<double> x(1500);
  unsigned long long state = 12345;
  for (double& v : x) {  // a fixed linear congruential sequence in [−1, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    v = static_cast<double>(state >> 11) / 9007199254740992.0 * 2 - 1;
  }
  struct Rates { double in, out; size_t phases; };
  for (const Rates r : {Rates{250, 100, 2}, Rates{250, 125, 1}, Rates{100, 250, 5}, Rates{250, 70, 7},
                        Rates{1000, 300, 3}, Rates{250, 99.7, 997}, Rates{250, 100 * std::sqrt(2.0), 0}}) {
    const ahtsim::Resampler resampler(r.in, r.out);
    EXPECT_EQ(resampler.phases(), r.phases) << r.in << " -> " << r.out;
    const auto fast = resampler(x);
    const auto direct = ahtsim::resample_by_direct_evaluation(x, r.in, r.out);
    ASSERT_EQ(fast.size(), direct.size());
    double worst = 0;
    for (size_t k = 0; k < fast.size(); ++k) worst = std::max(worst, std::fabs(fast[k] - direct[k]));
    EXPECT_LT(worst, 1e-12) << r.in << " -> " << r.out;
  }
}
