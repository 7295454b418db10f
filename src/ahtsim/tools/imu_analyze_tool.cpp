#include "ahtsim/tools/imu_analyze_tool.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ahtsim/io/atomic_file.h"
#include "ahtsim/report/imu_report.h"

namespace ahtsim::tools {
namespace {

std::string mean_sd(const analysis::CycleStatistic& s) {
  if (s.values.empty()) return "-";
  const double sd = s.sd < 1e-9 * std::fabs(s.mean) ? 0.0 : s.sd;  // rounding noise of equal values
  return fmt::format("{:.4g} ± {:.3g}", s.mean, sd);
}

std::vector<Peak> as_marks(const analysis::CycleStatistic& s) {
  std::vector<Peak> out;
  for (size_t i = 0; i < s.values.size(); ++i) out.push_back({0, s.times_s[i], s.values[i], 0});
  return out;
}

std::string settings_line(const analysis::ImuAnalysis& a) {
  std::string s = fmt::format("{} samples at {:.6g} Hz, t = {:.6g} … {:.6g} s", a.samples, a.sample_rate_hz, a.start_s, a.end_s);
  if (a.resampling)
    s += fmt::format(" (resampled: Kaiser-windowed sinc, zero-phase, cutoff {:.4g} Hz, passband to {:.4g} Hz, "
                     "≥ {:.0f} dB above {:.4g} Hz)",
                     a.resampling->cutoff_hz, a.resampling->passband_edge_hz, a.resampling->stopband_attenuation_dB,
                     a.resampling->stopband_edge_hz);
  return s;
}

std::string fundamental_line(const analysis::ImuAnalysis& a) {
  return fmt::format("fundamental f0 = {:.4f} Hz (bin {:.4f} Hz, resolution {:.4g} Hz) from '{}', band [{:.3g}, {:.3g}] Hz, {} window",
                     a.fundamental.frequency_hz, a.fundamental.bin_frequency_hz,
                     a.channels.empty() ? 0.0 : a.channels.front().spectrum.resolution_hz, a.reference_channel,
                     a.options.band_low_hz, a.options.band_high_hz,
                     a.options.window == SpectralWindow::kHann ? "Hann" : "rectangular");
}

std::string contact_line(const analysis::ImuAnalysis& a) {
  const auto& c = a.options.contact;
  return fmt::format("contact peaks of |a| (from {}): height ≥ {:.4g} m/s^2, prominence ≥ {:.4g} m/s^2, ≥ {:.3g} s apart",
                     fmt::join(a.magnitude_channels, ", "), c.min_height, c.min_prominence, c.min_separation_s);
}

}  // namespace

ImuSummaryTable imu_summary_table(const analysis::ImuAnalysis& a) {
  ImuSummaryTable t;
  t.header = {"channel", "unit", "mean", "|x|_f0", "own peak (Hz)", "cycles", "max (mean ± sd)", "min (mean ± sd)"};
  for (const auto& c : a.channels)
    t.rows.push_back({c.name, c.unit, fmt::format("{:.4g}", c.mean), fmt::format("{:.4g}", c.amplitude_at_f0),
                      fmt::format("{:.4f}", c.peak.frequency_hz), std::to_string(c.cycles.maxima.values.size()),
                      mean_sd(c.cycles.maxima), mean_sd(c.cycles.minima)});
  if (!a.magnitude_channels.empty()) {
    const double max = *std::max_element(a.acceleration_magnitude.begin(), a.acceleration_magnitude.end());
    t.rows.push_back({"|a|", "m/s^2", "-", "-", "-", fmt::format("{} contact peaks", a.contact_peaks.size()),
                      fmt::format("peaks {}", mean_sd(a.contact_peak_heights)), fmt::format("overall max {:.4g}", max)});
  }
  return t;
}

std::string format_imu_analysis_text(const analysis::ImuAnalysis& a) {
  const ImuSummaryTable t = imu_summary_table(a);
  std::vector<size_t> width(t.header.size());
  for (size_t i = 0; i < t.header.size(); ++i) width[i] = t.header[i].size();
  auto display_width = [](const std::string& s) {
    size_t n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;  // count UTF-8 code points
    return n;
  };
  for (const auto& r : t.rows)
    for (size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], display_width(r[i]));
  std::string out = "IMU analysis of " + a.origin + "\n  " + settings_line(a) + "\n  " + fundamental_line(a) + "\n";
  if (!a.magnitude_channels.empty()) out += "  " + contact_line(a) + "\n";
  out += "  cycles: split at the upward zero crossings of each channel's fundamental component\n\n";
  auto row = [&](const std::vector<std::string>& r) {
    out += " ";
    for (size_t i = 0; i < r.size(); ++i) out += " " + r[i] + std::string(width[i] - display_width(r[i]), ' ');
    out += "\n";
  };
  row(t.header);
  for (const auto& r : t.rows) row(r);
  return out;
}

std::string format_imu_analysis_html(const analysis::ImuAnalysis& a) {
  report::ImuReport r;
  r.title = "ahtsim IMU analysis: " + a.origin;
  r.paragraphs = {settings_line(a), fundamental_line(a),
                  "Per-cycle maxima and minima: cycles run from one upward zero crossing of each channel's "
                  "least-squares fundamental component (at f0) to the next; only complete cycles count; sd is the "
                  "sample standard deviation (n − 1)."};
  if (!a.magnitude_channels.empty()) r.paragraphs.push_back(contact_line(a));
  const ImuSummaryTable t = imu_summary_table(a);
  r.table_header = t.header;
  r.table_rows = t.rows;
  r.fundamental_hz = a.fundamental.frequency_hz;
  r.spectrum_max_hz = 4 * a.options.band_high_hz;
  r.time_s = a.time_s;
  for (size_t i = 0; i < a.channels.size(); ++i) {
    const auto& c = a.channels[i];
    report::ImuReportChannel rc;
    rc.name = c.name;
    rc.unit = c.unit;
    rc.values = c.values;
    rc.spectrum = c.spectrum;
    rc.maxima = as_marks(c.cycles.maxima);
    rc.minima = as_marks(c.cycles.minima);
    r.channels.push_back(std::move(rc));
  }
  if (!a.magnitude_channels.empty()) {
    report::ImuReportChannel m;
    m.name = "|a|";
    m.unit = "m/s^2";
    m.values = a.acceleration_magnitude;
    m.maxima = a.contact_peaks;
    m.maxima_label = "contact peaks";
    r.channels.push_back(std::move(m));
  }
  r.details = analysis::format_imu_analysis_json(a);
  return report::format_imu_report(r);
}

ImuAnalysisToolRun run_imu_analysis_tool(const io::ImuAnalysisToolOptions& s) {
  const TimeSeries recording = io::read_imu_csv(s.recording, s.mapping);
  ImuAnalysisToolRun run;
  run.analysis = analysis::run_imu_analysis(recording, s.analysis, s.recording);
  const std::string json = analysis::format_imu_analysis_json(run.analysis);
  const std::string html = s.html_path.empty() ? "" : format_imu_analysis_html(run.analysis);
  if (!s.json_path.empty()) {
    io::create_parent_directories(s.json_path);
    io::write_file_atomically(s.json_path, json);
    run.written.push_back(s.json_path);
  }
  if (!s.html_path.empty()) {
    io::create_parent_directories(s.html_path);
    io::write_file_atomically(s.html_path, html);
    run.written.push_back(s.html_path);
  }
  return run;
}

}  // namespace ahtsim::tools
