#include "ahtsim/analysis/imu_analysis.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ahtsim/error.h"

namespace ahtsim::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool is_acceleration(const TimeSeries::Column& c) { return c.unit == "m/s^2"; }
bool is_angular_velocity(const TimeSeries::Column& c) { return c.unit == "rad/s"; }

void check_options(const ImuAnalysisOptions& o, const std::string& origin) {
  if (!(o.band_low_hz > 0) || !(o.band_high_hz > o.band_low_hz) || !std::isfinite(o.band_high_hz))
    throw Error(fmt::format("{}: fundamental band [{}, {}] Hz must satisfy 0 < low < high", origin,
                            o.band_low_hz, o.band_high_hz));
  if (!(o.contact.min_separation_s >= 0) || !(o.contact.min_prominence >= 0))
    throw Error(fmt::format("{}: contact peak prominence ({}) and separation ({} s) must be ≥ 0", origin,
                            o.contact.min_prominence, o.contact.min_separation_s));
}

// The reference channel's index (see the header comment).
size_t choose_reference(const TimeSeries& s, const std::vector<ChannelAnalysis>& channels,
                        const ImuAnalysisOptions& o, const std::string& origin) {
  if (!o.reference_channel.empty()) {
    const int i = s.find(o.reference_channel);
    if (i < 0) throw Error(fmt::format("{}: reference channel '{}' is not among the analysed channels", origin, o.reference_channel));
    return static_cast<size_t>(i);
  }
  std::optional<size_t> best;
  for (bool gyro : {true, false}) {
    for (size_t i = 0; i < s.columns.size(); ++i) {
      if (gyro ? !is_angular_velocity(s.columns[i]) : !is_acceleration(s.columns[i])) continue;
      if (!best || channels[i].peak.bin_amplitude > channels[*best].peak.bin_amplitude) best = i;
    }
    if (best) return *best;
  }
  return 0;
}

void check_channels(const TimeSeries& s, const std::string& origin) {
  if (s.columns.empty()) throw Error(origin + ": no channels to analyse");
  for (const auto& c : s.columns)
    if (!is_acceleration(c) && !is_angular_velocity(c))
      throw Error(fmt::format("{}: column '{}': unit '{}' is neither m/s^2 nor rad/s", origin, c.name, c.unit));
}

nlohmann::json to_json(const CycleStatistic& s) {
  return {{"mean", s.mean}, {"sd", s.sd}, {"count", s.values.size()}, {"values", s.values}, {"times_s", s.times_s}};
}

nlohmann::json to_json(const SpectralPeak& p) {
  return {{"frequency_hz", p.frequency_hz}, {"amplitude", p.amplitude}, {"bin_frequency_hz", p.bin_frequency_hz},
          {"bin_amplitude", p.bin_amplitude}};
}

}  // namespace

FundamentalComponent fit_fundamental(const std::vector<double>& time_s, const std::vector<double>& x, double f0_hz) {
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  const double w = 2 * kPi * f0_hz;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = time_s[static_cast<size_t>(i)];
    A(i, 0) = 1;
    A(i, 1) = std::cos(w * t);
    A(i, 2) = std::sin(w * t);
    b(i) = x[static_cast<size_t>(i)];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  // c1 cos + c2 sin = R sin(wt + φ) with R sin φ = c1, R cos φ = c2.
  return {c(0), std::hypot(c(1), c(2)), std::atan2(c(1), c(2))};
}

CycleStatistic summarize(std::vector<double> times_s, std::vector<double> values) {
  CycleStatistic s;
  s.times_s = std::move(times_s);
  s.values = std::move(values);
  const double n = static_cast<double>(s.values.size());
  if (s.values.empty()) return s;
  for (double v : s.values) s.mean += v / n;
  if (s.values.size() > 1) {
    double ss = 0;
    for (double v : s.values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (n - 1));
  }
  return s;
}

CycleExtrema cycle_extrema(const std::vector<double>& time_s, const std::vector<double>& x, double f0_hz,
                           const std::string& channel) {
  const FundamentalComponent fc = fit_fundamental(time_s, x, f0_hz);
  const double w = 2 * kPi * f0_hz;
  // Upward zero crossings of sin(wt + φ): wt + φ = 2πm.
  const double first = time_s.front(), last = time_s.back();
  CycleExtrema out;
  for (long m = static_cast<long>(std::ceil((w * first + fc.phase_rad) / (2 * kPi) - 1e-12));; ++m) {
    const double t = (2 * kPi * static_cast<double>(m) - fc.phase_rad) / w;
    if (t > last + 1e-12) break;
    out.boundaries_s.push_back(t);
  }
  if (out.boundaries_s.size() < 2)
    throw Error(fmt::format("channel '{}': the record [{}, {}] s holds no complete cycle of {} Hz", channel, first,
                            last, f0_hz));
  std::vector<double> tmax, vmax, tmin, vmin;
  size_t i = 0;
  for (size_t m = 0; m + 1 < out.boundaries_s.size(); ++m) {
    while (i < time_s.size() && time_s[i] < out.boundaries_s[m]) ++i;
    size_t hi = i, lo = i;
    bool any = false;
    for (size_t k = i; k < time_s.size() && time_s[k] < out.boundaries_s[m + 1]; ++k) {
      if (x[k] > x[hi]) hi = k;
      if (x[k] < x[lo]) lo = k;
      any = true;
    }
    if (!any) continue;
    tmax.push_back(time_s[hi]), vmax.push_back(x[hi]);
    tmin.push_back(time_s[lo]), vmin.push_back(x[lo]);
  }
  out.maxima = summarize(std::move(tmax), std::move(vmax));
  out.minima = summarize(std::move(tmin), std::move(vmin));
  return out;
}

ImuAnalysis run_imu_analysis(const TimeSeries& recording, const ImuAnalysisOptions& o, const std::string& origin) {
  check_options(o, origin);
  check_channels(recording, origin);
  ImuAnalysis a;
  a.origin = origin;
  a.options = o;
  const TimeSeries s = o.resample_hz ? resample(recording, *o.resample_hz, origin, o.resampling) : recording;
  if (o.resample_hz) a.resampling = design_resampler(uniform_sample_rate_hz(recording, origin), *o.resample_hz, o.resampling);
  a.sample_rate_hz = uniform_sample_rate_hz(s, origin);
  a.samples = s.rows();
  a.start_s = s.time_s.front();
  a.end_s = s.time_s.back();
  a.time_s = s.time_s;
  for (const auto& c : s.columns) {
    ChannelAnalysis ch;
    ch.name = c.name;
    ch.unit = c.unit;
    ch.values = c.values;
    ch.spectrum = amplitude_spectrum(c.values, a.sample_rate_hz, o.window);
    ch.peak = find_spectral_peak(ch.spectrum, o.band_low_hz, o.band_high_hz);
    ch.mean = ch.spectrum.amplitude.front();
    a.channels.push_back(std::move(ch));
  }
  const size_t ref = choose_reference(s, a.channels, o, origin);
  a.reference_channel = s.columns[ref].name;
  a.fundamental = a.channels[ref].peak;
  for (size_t i = 0; i < s.columns.size(); ++i) {
    ChannelAnalysis& ch = a.channels[i];
    ch.amplitude_at_f0 = ch.spectrum.amplitude[a.fundamental.bin];
    ch.cycles = cycle_extrema(s.time_s, s.columns[i].values, a.fundamental.frequency_hz, ch.name);
  }
  a.acceleration_magnitude.assign(s.rows(), 0.0);
  for (const auto& c : s.columns) {
    if (!is_acceleration(c)) continue;
    a.magnitude_channels.push_back(c.name);
    for (size_t r = 0; r < s.rows(); ++r) a.acceleration_magnitude[r] += c.values[r] * c.values[r];
  }
  for (double& v : a.acceleration_magnitude) v = std::sqrt(v);
  if (a.magnitude_channels.empty()) {
    a.acceleration_magnitude.clear();
    return a;
  }
  a.contact_peaks = find_peaks(s.time_s, a.acceleration_magnitude, o.contact);
  std::vector<double> t, v;
  for (const Peak& p : a.contact_peaks) t.push_back(p.time_s), v.push_back(p.value);
  a.contact_peak_heights = summarize(std::move(t), std::move(v));
  return a;
}

std::string format_imu_analysis_json(const ImuAnalysis& a) {
  nlohmann::json j;
  j["source"] = a.origin;
  j["samples"] = a.samples;
  j["sample_rate_hz"] = a.sample_rate_hz;
  j["window_s"] = {a.start_s, a.end_s};
  if (a.resampling)
    j["resampling"] = {{"method", "Kaiser-windowed sinc, zero-phase"},
                       {"cutoff_hz", a.resampling->cutoff_hz},
                       {"passband_edge_hz", a.resampling->passband_edge_hz},
                       {"stopband_edge_hz", a.resampling->stopband_edge_hz},
                       {"stopband_attenuation_dB", a.resampling->stopband_attenuation_dB}};
  j["spectral_window"] = a.options.window == SpectralWindow::kHann ? "hann" : "rectangular";
  j["fundamental"] = to_json(a.fundamental);
  j["fundamental"]["reference_channel"] = a.reference_channel;
  j["fundamental"]["band_hz"] = {a.options.band_low_hz, a.options.band_high_hz};
  j["cycle_split"] = "upward zero crossings of each channel's least-squares fundamental component at f0";
  const double spectrum_max_hz = 4 * a.options.band_high_hz;
  for (const auto& ch : a.channels) {
    nlohmann::json c;
    c["name"] = ch.name;
    c["unit"] = ch.unit;
    c["mean"] = ch.mean;
    c["amplitude_at_f0"] = ch.amplitude_at_f0;
    c["own_peak"] = to_json(ch.peak);
    c["cycles"] = ch.cycles.maxima.values.size();
    c["cycle_boundaries_s"] = ch.cycles.boundaries_s;
    c["maxima"] = to_json(ch.cycles.maxima);
    c["minima"] = to_json(ch.cycles.minima);
    std::vector<double> f, amp;
    for (size_t k = 0; k < ch.spectrum.frequency_hz.size() && ch.spectrum.frequency_hz[k] <= spectrum_max_hz; ++k)
      f.push_back(ch.spectrum.frequency_hz[k]), amp.push_back(ch.spectrum.amplitude[k]);
    c["spectrum"] = {{"resolution_hz", ch.spectrum.resolution_hz}, {"frequency_hz", f}, {"amplitude", amp}};
    j["channels"].push_back(c);
  }
  if (!a.magnitude_channels.empty()) {
    nlohmann::json peaks = nlohmann::json::array();
    for (const Peak& p : a.contact_peaks)
      peaks.push_back({{"time_s", p.time_s}, {"value_mps2", p.value}, {"prominence_mps2", p.prominence}});
    j["acceleration_magnitude"] = {
        {"channels", a.magnitude_channels},
        {"criteria", {{"min_height_mps2", a.options.contact.min_height},
                      {"min_prominence_mps2", a.options.contact.min_prominence},
                      {"min_separation_s", a.options.contact.min_separation_s}}},
        {"contact_peaks", peaks},
        {"contact_peak_mean_mps2", a.contact_peak_heights.mean},
        {"contact_peak_sd_mps2", a.contact_peak_heights.sd},
        {"max_mps2", *std::max_element(a.acceleration_magnitude.begin(), a.acceleration_magnitude.end())}};
  }
  return j.dump(2) + "\n";
}

}  // namespace ahtsim::analysis
