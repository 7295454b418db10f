#include "ahtsim/numerics/butterworth_lowpass.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

struct Coefficients {
  std::array<double, 4> b, a;
};

Coefficients design(double step_s, double cutoff_hz) {
  const double wa = std::tan(M_PI * cutoff_hz * step_s);
  const double wa2 = wa * wa, wa3 = wa2 * wa;
  const double d = (wa + 1.0) * (wa2 + wa + 1.0);
  return {{wa3 / d, 3 * wa3 / d, 3 * wa3 / d, wa3 / d},
          {1.0, (3 * wa3 + 2 * wa2 - 2 * wa - 3) / d, (3 * wa3 - 2 * wa2 - 2 * wa + 3) / d,
           (wa - 1) * (wa2 - wa + 1) / d}};
}

std::vector<double> one_pass(const std::vector<double>& x, const Coefficients& c) {
  std::vector<double> y(x.begin(), x.begin() + 3);  // first three samples copied (OpenSim)
  y.resize(x.size());
  for (size_t i = 3; i < x.size(); ++i)
    y[i] = c.b[0] * x[i] + c.b[1] * x[i - 1] + c.b[2] * x[i - 2] + c.b[3] * x[i - 3] -
           c.a[1] * y[i - 1] - c.a[2] * y[i - 2] - c.a[3] * y[i - 3];
  return y;
}

void check(double step_s, double cutoff_hz) {
  if (!(step_s > 0) || !std::isfinite(step_s))
    throw Error(fmt::format("low-pass filter: sample step {} s must be positive", step_s));
  if (!(cutoff_hz > 0) || !std::isfinite(cutoff_hz))
    throw Error(fmt::format("low-pass filter: cutoff {} Hz must be positive", cutoff_hz));
  if (cutoff_hz >= 0.5 / step_s)
    throw Error(fmt::format("low-pass filter: cutoff {} Hz is not below half the sampling rate ({} Hz)",
                            cutoff_hz, 0.5 / step_s));
}

}  // namespace

std::vector<double> butterworth3_lowpass_forward_backward(const std::vector<double>& signal,
                                                          double step_s, double cutoff_hz) {
  check(step_s, cutoff_hz);
  if (signal.size() < 4)
    throw Error(fmt::format("low-pass filter: {} samples, at least 4 needed", signal.size()));
  const Coefficients c = design(step_s, cutoff_hz);
  std::vector<double> forward = one_pass(signal, c);
  std::reverse(forward.begin(), forward.end());
  std::vector<double> backward = one_pass(forward, c);
  std::reverse(backward.begin(), backward.end());
  return backward;
}

double butterworth3_forward_backward_gain(double frequency_hz, double step_s, double cutoff_hz) {
  check(step_s, cutoff_hz);
  const double r = std::tan(M_PI * frequency_hz * step_s) / std::tan(M_PI * cutoff_hz * step_s);
  return 1.0 / (1.0 + std::pow(r, 6));
}

}  // namespace ahtsim
