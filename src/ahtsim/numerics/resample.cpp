#include "ahtsim/numerics/resample.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kUniformTolerance = 0.01;  // relative step deviation accepted as uniform

double sinc(double x) { return x == 0.0 ? 1.0 : std::sin(kPi * x) / (kPi * x); }

double kaiser_beta(double attenuation_dB) {
  const double a = attenuation_dB;
  if (a > 50) return 0.1102 * (a - 8.7);
  if (a >= 21) return 0.5842 * std::pow(a - 21, 0.4) + 0.07886 * (a - 21);
  return 0.0;
}

void check_rate(double rate_hz, const char* what) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz))
    throw Error(fmt::format("resample: {} rate {} Hz is not positive and finite", what, rate_hz));
}

// x extended beyond both ends by odd reflection about the end samples.
double extended(const std::vector<double>& x, long n) {
  const long last = static_cast<long>(x.size()) - 1;
  if (n >= 0 && n <= last) return x[static_cast<size_t>(n)];
  if (n < 0) return 2 * x.front() - x[static_cast<size_t>(std::min(-n, last))];
  return 2 * x.back() - x[static_cast<size_t>(std::max(2 * last - n, 0L))];
}

}  // namespace

ResampleDesign design_resampler(double rate_in_hz, double rate_out_hz, const ResampleOptions& o) {
  check_rate(rate_in_hz, "input");
  check_rate(rate_out_hz, "output");
  if (!(o.passband_fraction > 0 && o.passband_fraction < 1))
    throw Error(fmt::format("resample: passband fraction {} is not in (0, 1)", o.passband_fraction));
  if (!(o.stopband_attenuation_dB >= 20 && o.stopband_attenuation_dB <= 200))
    throw Error(fmt::format("resample: stopband attenuation {} dB is not in [20, 200]",
                            o.stopband_attenuation_dB));
  ResampleDesign d;
  const double nyquist_hz = std::min(rate_in_hz, rate_out_hz) / 2;
  d.passband_edge_hz = o.passband_fraction * nyquist_hz;
  d.stopband_edge_hz = nyquist_hz;
  d.cutoff_hz = (d.passband_edge_hz + d.stopband_edge_hz) / 2;
  d.stopband_attenuation_dB = o.stopband_attenuation_dB;
  d.kaiser_beta = kaiser_beta(o.stopband_attenuation_dB);
  const double transition_rad_per_sample = 2 * kPi * (d.stopband_edge_hz - d.passband_edge_hz) / rate_in_hz;
  const double taps_minus_one = (o.stopband_attenuation_dB - 7.95) / (2.285 * transition_rad_per_sample);
  d.half_length_s = std::max(taps_minus_one / 2, 1.0) / rate_in_hz;
  return d;
}

namespace {

constexpr long kMaxPhases = 1000;            // largest Q of a tabulated ratio P/Q
constexpr double kRatioTolerance = 1e-13;    // |f_in/f_out − P/Q| / (P/Q) accepted as rational
constexpr double kMaxDriftSamples = 1e-10;   // largest offset of u_k from k P/Q over the outputs

void check_samples(const std::vector<double>& x) {
  if (x.size() < 2) throw Error(fmt::format("resample: {} sample(s), need at least 2", x.size()));
  for (size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) throw Error(fmt::format("resample: sample {} is {}", i + 1, x[i]));
}

size_t output_count(size_t samples, double rate_in_hz, double rate_out_hz) {
  const double span_s = static_cast<double>(samples - 1) / rate_in_hz;
  return static_cast<size_t>(std::floor(span_s * rate_out_hz * (1 + 1e-12) + 1e-9)) + 1;
}

// The kernel taps of the output at input position u (in input samples): calls
// tap(n, h(u − n)) for every n with |u − n| ≤ T. The one definition of the filter, used by
// the direct evaluation and to fill the phase table.
template <class Tap>
void for_each_tap(double u, const ResampleDesign& d, double rate_in_hz, Tap tap) {
  const double half_samples = d.half_length_s * rate_in_hz;
  const double i0_beta = std::cyl_bessel_i(0.0, d.kaiser_beta);
  for (long n = static_cast<long>(std::ceil(u - half_samples)); n <= static_cast<long>(std::floor(u + half_samples)); ++n) {
    const double r = (u - static_cast<double>(n)) / half_samples;
    const double window = std::cyl_bessel_i(0.0, d.kaiser_beta * std::sqrt(std::max(0.0, 1 - r * r))) / i0_beta;
    tap(n, sinc(2 * d.cutoff_hz * (u - static_cast<double>(n)) / rate_in_hz) * window);
  }
}

// Smallest Q ≤ kMaxPhases with ratio ≈ P/Q (relative kRatioTolerance); {0, 0} if none.
std::pair<long, long> rational_ratio(double ratio) {
  for (long q = 1; q <= kMaxPhases; ++q) {
    const double p = std::round(ratio * static_cast<double>(q));
    if (p >= 1 && std::fabs(ratio * static_cast<double>(q) - p) <= kRatioTolerance * p)
      return {static_cast<long>(p), q};
  }
  return {0, 0};
}

}  // namespace

std::vector<double> resample_by_direct_evaluation(const std::vector<double>& x, double rate_in_hz, double rate_out_hz,
                                                  const ResampleOptions& options) {
  const ResampleDesign d = design_resampler(rate_in_hz, rate_out_hz, options);
  check_samples(x);
  std::vector<double> y(output_count(x.size(), rate_in_hz, rate_out_hz));
  for (size_t k = 0; k < y.size(); ++k) {
    const double u = static_cast<double>(k) * rate_in_hz / rate_out_hz;  // in input samples
    double sum = 0, weight = 0;
    for_each_tap(u, d, rate_in_hz, [&](long n, double h) {
      sum += h * extended(x, n);
      weight += h;
    });
    y[k] = sum / weight;
  }
  return y;
}

Resampler::Resampler(double rate_in_hz, double rate_out_hz, const ResampleOptions& options)
    : rate_in_hz_(rate_in_hz),
      rate_out_hz_(rate_out_hz),
      options_(options),
      design_(design_resampler(rate_in_hz, rate_out_hz, options)) {
  const auto [p, q] = rational_ratio(rate_in_hz / rate_out_hz);
  if (q == 0) return;
  ratio_p_ = p;
  phase_offset_.push_back(0);
  for (long k = 0; k < q; ++k) {
    // Output k's position, computed as the direct evaluation computes it.
    const double u = static_cast<double>(k) * rate_in_hz / rate_out_hz;
    bool first = true;
    double weight = 0;
    for_each_tap(u, design_, rate_in_hz, [&](long n, double h) {
      if (first) phase_first_tap_.push_back(n);
      first = false;
      weights_.push_back(h);
      weight += h;
    });
    phase_weight_sum_.push_back(weight);
    phase_offset_.push_back(weights_.size());
  }
}

std::vector<double> Resampler::operator()(const std::vector<double>& x) const {
  check_samples(x);
  const size_t outputs = output_count(x.size(), rate_in_hz_, rate_out_hz_);
  const size_t q = phases();
  const double ratio = rate_in_hz_ / rate_out_hz_;
  const double drift_samples =
      q == 0 ? 0.0 : static_cast<double>(outputs) * std::fabs(ratio - static_cast<double>(ratio_p_) / static_cast<double>(q));
  if (q == 0 || drift_samples > kMaxDriftSamples)
    return resample_by_direct_evaluation(x, rate_in_hz_, rate_out_hz_, options_);
  const long last = static_cast<long>(x.size()) - 1;
  std::vector<double> y(outputs);
  for (size_t k = 0; k < outputs; ++k) {
    const size_t phase = k % q;
    const long first_tap = phase_first_tap_[phase] + static_cast<long>(k / q) * ratio_p_;
    const double* h = weights_.data() + phase_offset_[phase];
    const long taps = static_cast<long>(phase_offset_[phase + 1] - phase_offset_[phase]);
    double sum = 0;
    if (first_tap >= 0 && first_tap + taps - 1 <= last) {
      const double* xs = x.data() + first_tap;
      for (long i = 0; i < taps; ++i) sum += h[i] * xs[i];
    } else {
      for (long i = 0; i < taps; ++i) sum += h[i] * extended(x, first_tap + i);
    }
    y[k] = sum / phase_weight_sum_[phase];
  }
  return y;
}

std::vector<double> resample(const std::vector<double>& x, double rate_in_hz, double rate_out_hz,
                             const ResampleOptions& options) {
  return Resampler(rate_in_hz, rate_out_hz, options)(x);
}

double uniform_sample_rate_hz(const TimeSeries& series, const std::string& origin) {
  const size_t n = series.rows();
  if (n < 2) throw Error(fmt::format("{}: column 'time': {} row(s), need at least 2 to resample", origin, n));
  const double mean_step = (series.time_s.back() - series.time_s.front()) / static_cast<double>(n - 1);
  for (size_t r = 1; r < n; ++r) {
    const double step = series.time_s[r] - series.time_s[r - 1];
    if (std::fabs(step - mean_step) > kUniformTolerance * mean_step)
      throw Error(fmt::format(
          "{}: column 'time': row {} (t = {} s): step {} s differs from the mean step {} s by more "
          "than 1 % (resampling needs uniform sampling)",
          origin, r + 1, series.time_s[r], step, mean_step));
  }
  return 1.0 / mean_step;
}

TimeSeries resample(const TimeSeries& series, double rate_out_hz, const std::string& origin,
                    const ResampleOptions& options) {
  const double rate_in_hz = uniform_sample_rate_hz(series, origin);
  const Resampler resampler(rate_in_hz, rate_out_hz, options);
  TimeSeries out;
  for (const auto& c : series.columns) {
    if (c.values.size() != series.rows())
      throw Error(fmt::format("{}: column '{}': {} values for {} times", origin, c.name, c.values.size(), series.rows()));
    out.columns.push_back({c.name, c.unit, resampler(c.values)});
  }
  const size_t outputs = out.columns.empty()
                             ? resampler(std::vector<double>(series.rows(), 0.0)).size()
                             : out.columns.front().values.size();
  for (size_t k = 0; k < outputs; ++k) out.time_s.push_back(series.time_s.front() + static_cast<double>(k) / rate_out_hz);
  return out;
}

}  // namespace ahtsim
