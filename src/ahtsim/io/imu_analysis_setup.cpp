#include "ahtsim/io/imu_analysis_setup.h"

#include <cmath>
#include <filesystem>

#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/imu_data_section.h"
#include "ahtsim/io/relative_path.h"
#include "ahtsim/io/toml_table.h"

namespace ahtsim::io {
namespace {

double finite(io::TomlTable& t, const std::string& key, double fallback, bool positive) {
  const double v = t.number(key).value_or(fallback);
  if (!std::isfinite(v) || (positive ? !(v > 0) : !(v >= 0)))
    t.fail(key, std::string("must be a ") + (positive ? "positive" : "non-negative") + " number, not " + io::toml_number(v));
  return v;
}

void read_window(io::TomlTable& t, io::ImuCsvMapping& m) {
  m.window_start_s = t.number("start_s");
  m.window_end_s = t.number("end_s");
  if (m.window_start_s && m.window_end_s && !(*m.window_end_s > *m.window_start_s))
    t.fail("end_s", "must be after start_s (" + io::toml_number(*m.window_start_s) + "), not " + io::toml_number(*m.window_end_s));
  t.reject_unknown_keys();
}

void read_spectrum(io::TomlTable& t, analysis::ImuAnalysisOptions& o) {
  if (auto band = t.numbers("band_hz")) {
    if (band->size() != 2 || !((*band)[0] > 0) || !((*band)[1] > (*band)[0]) || !std::isfinite((*band)[1]))
      t.fail("band_hz", "must be [low, high] with 0 < low < high (Hz)");
    o.band_low_hz = (*band)[0];
    o.band_high_hz = (*band)[1];
  }
  o.reference_channel = t.string("reference").value_or("");
  const std::string window = t.string("window").value_or("rectangular");
  if (window == "rectangular") o.window = SpectralWindow::kRectangular;
  else if (window == "hann") o.window = SpectralWindow::kHann;
  else t.fail("window", "\"" + window + "\" is not rectangular or hann");
  t.reject_unknown_keys();
}

void read_contact(io::TomlTable& t, PeakCriteria& c) {
  c.min_height = finite(t, "min_height_mps2", c.min_height, false);
  c.min_prominence = finite(t, "min_prominence_mps2", c.min_prominence, false);
  c.min_separation_s = finite(t, "min_separation_s", c.min_separation_s, false);
  t.reject_unknown_keys();
}

}  // namespace

ImuAnalysisSetup parse_imu_analysis_setup(const std::string& text, const std::string& origin) {
  toml::table doc = io::parse_toml(text, origin);
  io::TomlTable root(doc, origin, "");
  root.expect_format("ahtsim-imu-analysis/1");
  ImuAnalysisSetup setup;
  setup.name = root.string("name").value_or(std::filesystem::path(origin).stem().string());
  root.string("description");
  auto data = root.table("data");
  if (!data) root.fail("data", "is required: the recording ([data] file and [[data.channels]])");
  const io::ImuDataSection d = io::read_imu_data_section(*data, origin);
  data->reject_unknown_keys();
  ImuAnalysisToolOptions& s = setup.options;
  s.recording = d.file;
  s.mapping = d.mapping;
  s.analysis.resample_hz = d.resample_hz;
  if (auto t = root.table("window")) read_window(*t, s.mapping);
  if (auto t = root.table("spectrum")) read_spectrum(*t, s.analysis);
  if (auto t = root.table("contact")) read_contact(*t, s.analysis.contact);
  if (auto t = root.table("output")) {
    setup.output_folder = io::resolve_against_file(t->required_string("folder"), origin);
    t->reject_unknown_keys();
  }
  root.reject_unknown_keys();
  return setup;
}

ImuAnalysisSetup read_imu_analysis_setup(const std::string& path) {
  return parse_imu_analysis_setup(io::read_text_file(path), path);
}

void write_into_folder(ImuAnalysisToolOptions& s, const std::string& folder) {
  s.json_path = (std::filesystem::path(folder) / "imu-analysis.json").string();
  s.html_path = (std::filesystem::path(folder) / "imu-analysis.html").string();
}

}  // namespace ahtsim::io
