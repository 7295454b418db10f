// The OpenSim-style 3rd-order Butterworth low-pass run forward and backward: its measured gain
// on long sinusoids equals the closed form |H|² = 1 / (1 + (tan(πfT)/tan(πf_cT))⁶) (exactly 1/2
// at the cutoff), DC passes unchanged, and reflection padding keeps value and slope.
#include "ahtsim/numerics/butterworth_lowpass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ahtsim/error.h"
#include "ahtsim/numerics/reflection_pad.h"

using ahtsim::butterworth3_forward_backward_gain;
using ahtsim::butterworth3_lowpass_forward_backward;
using ahtsim::pad_by_odd_reflection;

namespace {

// Amplitude of the filtered sinusoid in the middle of a long record (start-up transients gone).
double measured_gain(double f_hz, double step, double fc) {
  const int n = 20000;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(2 * M_PI * f_hz * i * step + 0.3);
  const auto y = butterworth3_lowpass_forward_backward(x, step, fc);
  double a = 0, b = 0;  // least-squares fit of y = a sin + b cos on the middle half
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (int i = n / 4; i < 3 * n / 4; ++i) {
    const double s = std::sin(2 * M_PI * f_hz * i * step + 0.3), c = std::cos(2 * M_PI * f_hz * i * step + 0.3);
    ss += s * s, cc += c * c, sc += s * c, ys += y[i] * s, yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  EXPECT_NEAR(b, 0.0, 1e-6) << "zero phase at " << f_hz << " Hz";
  return std::hypot(a, b);
}

}  // namespace

TEST(ButterworthLowpass, GainMatchesClosedFormAndIsHalfAtCutoff) {
  const double step = 1.0 / 120, fc = 6.0;
  EXPECT_DOUBLE_EQ(butterworth3_forward_backward_gain(fc, step, fc), 0.5);
  for (double f : {1.0, 3.0, 6.0, 9.0, 20.0}) {
    const double expected = butterworth3_forward_backward_gain(f, step, fc);
    EXPECT_NEAR(measured_gain(f, step, fc), expected, 1e-6) << f << " Hz";
  }
  EXPECT_NEAR(measured_gain(6.0, step, 6.0), 0.5, 1e-6);
}

TEST(ButterworthLowpass, PassesConstantsAndRejectsBadInput) {
  const std::vector<double> c(50, 2.5);
  for (double v : butterworth3_lowpass_forward_backward(c, 0.01, 5.0)) EXPECT_NEAR(v, 2.5, 1e-12);
  EXPECT_THROW(butterworth3_lowpass_forward_backward({1, 2, 3}, 0.01, 5.0), ahtsim::Error);
  EXPECT_THROW(butterworth3_lowpass_forward_backward(c, 0.01, 50.0), ahtsim::Error);  // at Nyquist
  EXPECT_THROW(butterworth3_lowpass_forward_backward(c, 0.0, 5.0), ahtsim::Error);
}

TEST(ReflectionPad, OddReflectionKeepsValueAndSlope) {
  const std::vector<double> x{1, 2, 4, 7, 11};
  const auto p = pad_by_odd_reflection(x, 2);
  EXPECT_EQ(p, (std::vector<double>{2 * 1 - 4, 2 * 1 - 2, 1, 2, 4, 7, 11, 2 * 11 - 7, 2 * 11 - 4}));
  // A straight line continues as itself (value and slope kept).
  const auto line = pad_by_odd_reflection({0.0, 0.5, 1.0, 1.5}, 3);
  for (size_t i = 0; i < line.size(); ++i) EXPECT_DOUBLE_EQ(line[i], 0.5 * (static_cast<double>(i) - 3));
  EXPECT_THROW(pad_by_odd_reflection(x, 5), ahtsim::Error);
  EXPECT_EQ(pad_by_odd_reflection(x, 0), x);
}
