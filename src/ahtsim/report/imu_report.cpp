#include "ahtsim/report/imu_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "ahtsim/report/chart_json.h"
#include "ahtsim/report/html_page.h"

namespace ahtsim::report {
namespace {

using nlohmann::json;

constexpr size_t kMaxPointsPerLine = 4000;  // keeps the page light; markers are always exact

json line_points(const std::vector<double>& t, const std::vector<double>& y) {
  json pts = json::array();
  const size_t stride = std::max<size_t>(1, t.size() / kMaxPointsPerLine);
  for (size_t i = 0; i < t.size(); i += stride) pts.push_back(xy(t[i], y[i]));
  return pts;
}

json marks(const std::vector<Peak>& peaks) {
  json pts = json::array();
  for (const Peak& p : peaks) pts.push_back(xy(p.time_s, p.value));
  return pts;
}

json marker_dataset(const std::string& label, const std::string& colour, const std::vector<Peak>& peaks, bool down) {
  json d = scatter_dataset(label, colour, marks(peaks), 5);
  d["pointStyle"] = "triangle";
  if (down) d["rotation"] = 180;
  return d;
}

Chart time_chart(const ImuReport& r, const ImuReportChannel& c, size_t i) {
  json ds = json::array({line_dataset(c.name, "#1f77b4", line_points(r.time_s, c.values))});
  if (!c.maxima.empty()) ds.push_back(marker_dataset(c.maxima_label, "#d62728", c.maxima, false));
  if (!c.minima.empty()) ds.push_back(marker_dataset("per-cycle minima", "#2ca02c", c.minima, true));
  return {fmt::format("time{}", i), fmt::format("{} over time", c.name),
          fmt::format("{} ({}) with marked extrema.", c.name, c.unit),
          chart_config("scatter", ds, axes("time (s)", fmt::format("{} ({})", c.name, c.unit)))};
}

Chart spectrum_chart(const ImuReport& r, const ImuReportChannel& c, size_t i) {
  std::vector<double> f, a;
  for (size_t k = 0; k < c.spectrum.frequency_hz.size() && c.spectrum.frequency_hz[k] <= r.spectrum_max_hz; ++k)
    f.push_back(c.spectrum.frequency_hz[k]), a.push_back(c.spectrum.amplitude[k]);
  const double top = a.empty() ? 1.0 : *std::max_element(a.begin(), a.end());
  json ds = json::array({line_dataset(c.name, "#1f77b4", line_points(f, a), false, true),
                         line_dataset(fmt::format("f0 = {:.3f} Hz", r.fundamental_hz), "#d62728",
                                      json::array({xy(r.fundamental_hz, 0), xy(r.fundamental_hz, top)}), true)});
  return {fmt::format("spectrum{}", i), fmt::format("{}: amplitude spectrum", c.name),
          fmt::format("Single-sided amplitude spectrum of {} ({}); resolution {:.4g} Hz; the dashed line is the "
                      "fundamental shaking frequency.",
                      c.name, c.unit, c.spectrum.resolution_hz),
          chart_config("scatter", ds, axes("frequency (Hz)", fmt::format("amplitude ({})", c.unit)))};
}

}  // namespace

std::string format_imu_report(const ImuReport& r) {
  HtmlPage page(r.title);
  for (const auto& p : r.paragraphs) page.paragraph(escape_html(p));
  page.heading("Summary");
  page.table(r.table_header, r.table_rows);
  page.heading("Time series");
  for (size_t i = 0; i < r.channels.size(); ++i) page.chart(time_chart(r, r.channels[i], i));
  page.heading("Amplitude spectra");
  for (size_t i = 0; i < r.channels.size(); ++i)
    if (!r.channels[i].spectrum.amplitude.empty()) page.chart(spectrum_chart(r, r.channels[i], i));
  if (!r.details.empty()) page.details("Analysis as JSON", r.details);
  return page.render();
}

}  // namespace ahtsim::report
