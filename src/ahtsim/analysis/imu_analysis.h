#pragma once
// IMU analysis of a shaking recording (docs/imu-analysis.md): the quantities of the thesis's
// Tables 5.1 and 5.2 (§5.3.1), for a measured or a simulated recording.
//
//  - Spectrum: the single-sided amplitude spectrum of every channel (numerics/spectrum.h;
//    rectangular window by default, as the thesis's plain FFT).
//  - Fundamental shaking frequency f0: the largest spectral peak within the plausible band
//    [band_low_hz, band_high_hz] of the reference channel, refined by Gaussian interpolation.
//    The reference channel is the one named, else the angular-velocity channel (rad/s) with
//    the largest in-band peak (a gyroscope has no DC offset from gravity or centripetal
//    acceleration, thesis §5.3.1), else the acceleration channel with the largest in-band peak.
//    Each channel also gets |x|_f0, its amplitude in f0's bin (Table 5.1's |a_x|f0 …).
//  - Per-cycle maxima and minima (Table 5.2): each channel's own fundamental component
//    x₁(t) = a cos(2π f0 t) + b sin(2π f0 t) is fitted by least squares (with a constant);
//    cycles run from one upward zero crossing of x₁ to the next, so every cycle holds one
//    crest and one trough of the fundamental, each a quarter period from the cycle's ends
//    (extrema — contact spikes included — sit near those, not at the cut; cutting at the
//    signal's own zero crossings fails when harmonics or contact spikes cross zero several
//    times a cycle). Only complete cycles within the record count. The maximum and the
//    minimum of the samples in each cycle are reported with their mean and sample standard
//    deviation (n − 1; 0 for a single cycle).
//  - Contact peaks of the acceleration magnitude |a| = √(Σ a_i²) over the acceleration
//    channels (m/s²): peaks by numerics/peaks.h with the criteria given (height, prominence,
//    separation), with the mean ± sd of their heights. The defaults are [assumption]s
//    chosen for the thesis's lamb data (contact peaks 200–250 m/s², motion peaks below
//    about 160 m/s²): height ≥ 180 m/s², prominence ≥ 50 m/s², 0.1 s apart.
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/numerics/peaks.h"
#include "ahtsim/numerics/resample.h"
#include "ahtsim/numerics/spectrum.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::analysis {

struct ImuAnalysisOptions {
  double band_low_hz = 0.5;   ///< plausible shaking band [assumption]: manual shaking is
  double band_high_hz = 8.0;  ///< 1–5 Hz (thesis Ch. 6: f ~ LogNormal(2, 0.5) Hz)
  SpectralWindow window = SpectralWindow::kRectangular;
  std::string reference_channel;          ///< empty: chosen as in the header comment
  std::optional<double> resample_hz;      ///< resample (anti-aliased) before the analysis
  ResampleOptions resampling;
  PeakCriteria contact{180.0, 50.0, 0.1};  ///< [assumption], see the header comment
};

/// Mean and sample standard deviation of per-cycle values.
struct CycleStatistic {
  std::vector<double> times_s;
  std::vector<double> values;
  double mean = 0;
  double sd = 0;
};

struct CycleExtrema {
  std::vector<double> boundaries_s;  ///< cycle m spans [boundaries[m], boundaries[m+1])
  CycleStatistic maxima;
  CycleStatistic minima;
};

/// The least-squares fundamental component of x at f0: x ≈ mean + amplitude·sin(2π f0 t + phase).
struct FundamentalComponent {
  double mean = 0;
  double amplitude = 0;
  double phase_rad = 0;
};
FundamentalComponent fit_fundamental(const std::vector<double>& time_s, const std::vector<double>& x, double f0_hz);

/// Per-cycle extrema of x, cycles split at the upward zero crossings of its fundamental
/// component (see the header comment). Throws ahtsim::Error when no complete cycle fits.
CycleExtrema cycle_extrema(const std::vector<double>& time_s, const std::vector<double>& x, double f0_hz,
                           const std::string& channel);

/// Mean and sample standard deviation (n − 1; sd = 0 for one value).
CycleStatistic summarize(std::vector<double> times_s, std::vector<double> values);

struct ChannelAnalysis {
  std::string name;
  std::string unit;
  std::vector<double> values;     ///< the analysed samples (on ImuAnalysis::time_s)
  AmplitudeSpectrum spectrum;
  SpectralPeak peak;              ///< this channel's own largest in-band peak
  double amplitude_at_f0 = 0;     ///< A in the reference fundamental's bin (Table 5.1)
  double mean = 0;                ///< the spectrum's DC term
  CycleExtrema cycles;            ///< Table 5.2
};

struct ImuAnalysis {
  std::string origin;
  double sample_rate_hz = 0;
  size_t samples = 0;
  double start_s = 0, end_s = 0;
  std::optional<ResampleDesign> resampling;
  std::string reference_channel;
  SpectralPeak fundamental;  ///< of the reference channel
  std::vector<ChannelAnalysis> channels;
  std::vector<std::string> magnitude_channels;  ///< channels summed into |a| (empty: none)
  std::vector<double> time_s;                   ///< the analysed grid
  std::vector<double> acceleration_magnitude;   ///< |a| on it
  std::vector<Peak> contact_peaks;
  CycleStatistic contact_peak_heights;
  ImuAnalysisOptions options;
};

/// Analyses a uniformly sampled recording (io/imu_csv.h) whose columns are accelerations
/// (m/s^2) and/or angular velocities (rad/s). Throws ahtsim::Error naming `origin` for
/// unusable data (non-uniform sampling, too short for one cycle, unknown reference channel).
ImuAnalysis run_imu_analysis(const TimeSeries& recording, const ImuAnalysisOptions& options, const std::string& origin);

/// The analysis as JSON (no per-sample data except the spectra up to band_high_hz × 4 and
/// the contact peaks), for `ahtsim imu analyze --json`.
std::string format_imu_analysis_json(const ImuAnalysis& analysis);

}  // namespace ahtsim::analysis
