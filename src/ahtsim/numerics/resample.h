#pragma once
// Anti-aliased resampling of uniformly sampled signals to any rate (SPEC §9:
// the thesis's IMU data were downsampled 250 → 100 Hz before fitting).
//
// Method: band-limited interpolation with a Kaiser-windowed sinc (Smith, "Digital Audio
// Resampling", CCRMA; Oppenheim & Schafer, Discrete-Time Signal Processing, §7.5.3 for the
// Kaiser design formulas). Each output sample at time t is
//     y(t) = Σ_n x_n h(t − t_n) / Σ_n h(t − t_n),
//     h(τ) = sinc(2 f_c τ) · w_K(τ / T),   |τ| ≤ T,
// a low-pass filter evaluated at the output instant: it removes what lies above the lower of
// the two Nyquist frequencies *before* the new sampling can alias it, works for any ratio of
// rates (rational or not), and is zero-phase (h is even, so there is no delay). Dividing by
// Σ h makes the DC gain exactly 1 at every output instant.
//
// Design, with f_N = min(f_in, f_out)/2 (the lower Nyquist frequency):
//   passband edge  f_p = passband_fraction · f_N   (default 0.8: 40 Hz for 250 → 100 Hz)
//   stopband edge  f_s = f_N                       (50 Hz: nothing above the new Nyquist
//                                                   survives by more than the attenuation)
//   cutoff         f_c = (f_p + f_s)/2            (45 Hz; the gain there is about 1/2)
//   attenuation    A = stopband_attenuation_dB     (default 80 dB: stopband gain ≤ 1e-4,
//                                                   passband ripple ≤ about 1e-4 too)
//   Kaiser β = 0.1102 (A − 8.7) for A > 50, 0.5842 (A − 21)^0.4 + 0.07886 (A − 21) for
//   21 ≤ A ≤ 50, 0 below; half-length T = (A − 7.95) / (2.285 · 2π (f_s − f_p)) / 2 samples of
//   the input (250 → 100 Hz: 63 input samples, 0.25 s, either side).
//
// Edges: the signal is continued beyond each end by odd reflection about the end sample
// (x_{−k} = 2 x_0 − x_k), which keeps value and slope continuous, so a trend does not turn
// into a step at the ends; within T of an end the output is still an approximation.
//
// The output grid starts at the first input time and steps 1/f_out up to the last input
// time. The input must be uniformly sampled: every step within 1 % of the mean step.
//
// Resampler (docs/performance.md): when f_in / f_out is a ratio P/Q of small integers (250 → 100 Hz:
// 5/2), output k sits at input position u_k = k P / Q, so the fractional offsets u_k − n —
// and hence the kernel weights h and their sum — repeat with period Q in k. A Resampler
// evaluates h (sinc × Kaiser window, the Bessel I0 being the expensive part) once per output
// phase, Q × (2T + 1) kernel values instead of one set per output sample, and then each output
// is a dot product. The weights are the same formula at the same offsets, so the result equals
// the direct evaluation (resample_by_direct_evaluation) up to rounding. Other ratios, or
// ratios whose Q exceeds 1000, are evaluated directly. The table belongs to the object (no
// shared state): a const Resampler may be used from several threads.
#include <cstddef>
#include <string>
#include <vector>

#include "ahtsim/numerics/time_series.h"

namespace ahtsim {

struct ResampleOptions {
  double passband_fraction = 0.8;           ///< f_p / f_N, in (0, 1)
  double stopband_attenuation_dB = 80.0;    ///< A, ≥ 20
};

/// The filter actually used (for reports).
struct ResampleDesign {
  double cutoff_hz = 0;
  double passband_edge_hz = 0;
  double stopband_edge_hz = 0;
  double stopband_attenuation_dB = 0;
  double kaiser_beta = 0;
  double half_length_s = 0;
};

ResampleDesign design_resampler(double rate_in_hz, double rate_out_hz, const ResampleOptions& options = {});

/// A resampler for one pair of rates: the design and, for a rational ratio, the table of
/// kernel weights per output phase (see the header comment). Throws ahtsim::Error for
/// non-positive or non-finite rates or bad options.
class Resampler {
 public:
  Resampler(double rate_in_hz, double rate_out_hz, const ResampleOptions& options = {});

  const ResampleDesign& design() const { return design_; }
  /// Q of the rate ratio P/Q when the phase table is used, 0 when evaluated directly.
  size_t phases() const { return phase_first_tap_.size(); }

  /// Resamples samples x (rate_in_hz, the first at time 0) to rate_out_hz. Throws
  /// ahtsim::Error for fewer than 2 samples or a non-finite sample.
  std::vector<double> operator()(const std::vector<double>& x) const;

 private:
  double rate_in_hz_, rate_out_hz_;
  ResampleOptions options_;
  ResampleDesign design_;
  long ratio_p_ = 0;                       ///< f_in / f_out = P / Q
  std::vector<long> phase_first_tap_;      ///< per phase k < Q: first tap n for output k
  std::vector<size_t> phase_offset_;       ///< per phase: index of its first weight (Q + 1 entries)
  std::vector<double> weights_;            ///< h(u_k − n) for the phase's taps, phase by phase
  std::vector<double> phase_weight_sum_;   ///< per phase: Σ_n h(u_k − n)
};

/// Resamples samples x (rate_in_hz, the first at time 0) to rate_out_hz (a Resampler built for
/// this call). Throws ahtsim::Error for non-positive or non-finite rates, bad options, or fewer
/// than 2 samples.
std::vector<double> resample(const std::vector<double>& x, double rate_in_hz, double rate_out_hz,
                             const ResampleOptions& options = {});

/// The reference evaluation: every kernel value computed at every output sample. Same
/// result as resample() up to rounding, many times slower; kept as the definition the table
/// is tested against.
std::vector<double> resample_by_direct_evaluation(const std::vector<double>& x, double rate_in_hz, double rate_out_hz,
                                                  const ResampleOptions& options = {});

/// Resamples every column of a uniformly sampled series; throws ahtsim::Error (naming
/// `origin` and the row) when a time step differs from the mean step by more than 1 %.
TimeSeries resample(const TimeSeries& series, double rate_out_hz, const std::string& origin,
                    const ResampleOptions& options = {});

/// The mean sample rate of a series, 1 / mean step; throws ahtsim::Error (naming `origin` and
/// the row) for fewer than 2 rows or a step that differs from the mean by more than 1 %.
double uniform_sample_rate_hz(const TimeSeries& series, const std::string& origin);

}  // namespace ahtsim
