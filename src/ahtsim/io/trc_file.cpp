#include "ahtsim/io/trc_file.h"

#include <fmt/format.h>

#include <filesystem>
#include <cmath>
#include <iterator>
#include <limits>
#include <string_view>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/text_fields.h"

namespace ahtsim::io {
namespace {

using Lines = std::vector<std::string_view>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail_at(const std::string& origin, size_t line, const std::string& what) {
  throw Error(fmt::format("{}:{}: {}", origin, line, what));
}

std::vector<std::string_view> cells_of(std::string_view line) {
  if (line.find('\t') != std::string_view::npos) return split_cells(line, '\t');
  return split_whitespace(line);
}

double number_at(std::string_view text, const std::string& what, const std::string& origin,
                 size_t line) {
  const auto v = parse_finite_number(text);
  if (!v) fail_at(origin, line, fmt::format("{}: '{}' is not a finite number", what, excerpt(text)));
  return *v;
}

int count_at(std::string_view text, const std::string& what, const std::string& origin,
             size_t line) {
  const double v = number_at(text, what, origin, line);
  if (v != std::floor(v) || v < 0 || v > 1e9)
    fail_at(origin, line, fmt::format("{}: '{}' is not a count", what, excerpt(text)));
  return static_cast<int>(v);
}

struct Header {
  int num_frames = 0;
  int num_markers = 0;
};

// Lines 2 and 3: the keyword line and its values, matched by keyword.
Header read_rates(const Lines& lines, const std::string& origin, MarkerTrajectories& out) {
  if (lines.size() < 5) fail_at(origin, lines.size(), "a TRC file needs at least 5 header lines");
  if (trim(lines[0]).rfind("PathFileType", 0) != 0)
    fail_at(origin, 1, "not a TRC file: the first line does not start with PathFileType");
  const auto keys = cells_of(trim(lines[1])), values = cells_of(trim(lines[2]));
  if (keys.size() != values.size())
    fail_at(origin, 3, fmt::format("{} values for the {} keywords of line 2", values.size(), keys.size()));
  Header h;
  bool have_rate = false, have_frames = false, have_markers = false, have_units = false;
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string key(keys[i]);
    if (key == "DataRate") out.data_rate_hz = number_at(values[i], key, origin, 3), have_rate = true;
    else if (key == "CameraRate") out.camera_rate_hz = number_at(values[i], key, origin, 3);
    else if (key == "NumFrames") h.num_frames = count_at(values[i], key, origin, 3), have_frames = true;
    else if (key == "NumMarkers") h.num_markers = count_at(values[i], key, origin, 3), have_markers = true;
    else if (key == "Units") out.units = std::string(values[i]), have_units = true;
    else if (key == "OrigDataRate") out.orig_data_rate_hz = number_at(values[i], key, origin, 3);
    else if (key == "OrigDataStartFrame") out.orig_data_start_frame = count_at(values[i], key, origin, 3);
    else if (key == "OrigNumFrames") out.orig_num_frames = count_at(values[i], key, origin, 3);
  }
  if (!have_rate || !have_frames || !have_markers || !have_units)
    fail_at(origin, 2, "header keywords DataRate, NumFrames, NumMarkers and Units are required");
  metres_per_unit(out.units, origin + ":3");
  return h;
}

void read_marker_names(std::string_view line, size_t number, const Header& h,
                       const std::string& origin, MarkerTrajectories& out) {
  const auto cells = cells_of(line);
  if (cells.size() < 2 || cells[0] != "Frame#" || cells[1] != "Time")
    fail_at(origin, number, "the marker-name line must start with Frame# and Time");
  for (size_t i = 2; i < cells.size(); ++i) {
    if (cells[i].empty()) continue;
    for (const auto& other : out.marker_names)
      if (other == cells[i]) fail_at(origin, number, fmt::format("marker '{}' appears twice", excerpt(cells[i])));
    out.marker_names.emplace_back(cells[i]);
  }
  if (static_cast<int>(out.marker_names.size()) != h.num_markers)
    fail_at(origin, number, fmt::format("header says NumMarkers {} but this line names {}", h.num_markers,
                                        out.marker_names.size()));
}

void add_frame(std::string_view line, size_t number, double scale, const std::string& origin,
               MarkerTrajectories& out) {
  const auto cells = cells_of(line);
  const size_t nm = out.marker_names.size(), wanted = 2 + 3 * nm;
  for (size_t i = wanted; i < cells.size(); ++i)
    if (!cells[i].empty())
      fail_at(origin, number, fmt::format("{} fields for {} markers (at most {}): extra '{}'", cells.size(), nm,
                                          wanted, excerpt(cells[i])));
  if (cells.size() < 2) fail_at(origin, number, fmt::format("a frame line needs Frame# and Time ({} field)", cells.size()));
  out.frame_numbers.push_back(count_at(cells[0], "Frame#", origin, number));
  const double t = number_at(cells[1], "Time", origin, number);
  if (!out.time_s.empty() && !(t > out.time_s.back()))
    fail_at(origin, number, fmt::format("Time '{}' does not increase (previous frame: {})", excerpt(cells[1]), out.time_s.back()));
  out.time_s.push_back(t);
  std::vector<std::array<double, 3>> frame(nm, {kNaN, kNaN, kNaN});
  for (size_t m = 0; m < nm; ++m) {
    size_t empty = 0;
    for (size_t k = 0; k < 3; ++k) {
      const size_t c = 2 + 3 * m + k;
      if (c >= cells.size() || cells[c].empty()) { ++empty; continue; }
      const auto v = parse_finite_number(cells[c]);
      if (!v)
        fail_at(origin, number, fmt::format("marker '{}' {}: '{}' is not a finite number", out.marker_names[m],
                                            "XYZ"[k], excerpt(cells[c])));
      frame[m][k] = *v * scale;
    }
    if (empty != 0 && empty != 3)
      fail_at(origin, number, fmt::format("marker '{}': {} of its 3 coordinates are empty", out.marker_names[m], empty));
    if (empty == 3) frame[m] = {kNaN, kNaN, kNaN};
  }
  out.positions_m.push_back(std::move(frame));
}

void check_writable(const MarkerTrajectories& d) {
  for (const auto& n : d.marker_names)
    if (n.empty() || n.find_first_of("\t\n\r") != std::string::npos)
      throw Error(fmt::format("TRC marker name '{}' is empty or holds a tab or newline", n));
  if (d.positions_m.size() != d.frames() || (!d.frame_numbers.empty() && d.frame_numbers.size() != d.frames()))
    throw Error(fmt::format("TRC data: {} times but {} frames of positions", d.frames(), d.positions_m.size()));
  for (size_t f = 0; f < d.frames(); ++f) {
    if (d.positions_m[f].size() != d.marker_names.size())
      throw Error(fmt::format("TRC frame {}: {} positions for {} markers", f + 1, d.positions_m[f].size(),
                              d.marker_names.size()));
    if (!std::isfinite(d.time_s[f]) || (f > 0 && !(d.time_s[f] > d.time_s[f - 1])))
      throw Error(fmt::format("TRC frame {}: time {} is not finite or does not increase", f + 1, d.time_s[f]));
  }
}

}  // namespace

double metres_per_unit(const std::string& units, const std::string& origin) {
  if (units == "mm") return 1e-3;
  if (units == "cm") return 1e-2;
  if (units == "m") return 1.0;
  throw Error(fmt::format("{}: Units '{}' is not one of mm, cm, m", origin, units));
}

MarkerTrajectories parse_trc(const std::string& text, const std::string& origin) {
  const Lines lines = split_lines(text);
  MarkerTrajectories out;
  const Header h = read_rates(lines, origin, out);
  read_marker_names(trim(lines[3]), 4, h, origin, out);
  const double scale = metres_per_unit(out.units, origin);
  // Line 5 holds the X1 Y1 Z1 ... labels; data follow (after an optional blank line).
  for (size_t k = 5; k < lines.size(); ++k)
    if (!trim(lines[k]).empty()) add_frame(lines[k], k + 1, scale, origin, out);
  if (static_cast<int>(out.frames()) != h.num_frames)
    fail_at(origin, 3, fmt::format("header says NumFrames {} but the file has {} frames", h.num_frames, out.frames()));
  return out;
}

MarkerTrajectories read_trc(const std::string& path) { return parse_trc(read_text_file(path), path); }

std::string format_trc(const MarkerTrajectories& d, const std::string& file_name, const std::string& units) {
  check_writable(d);
  const double per_unit = 1.0 / metres_per_unit(units, "TRC output");
  std::string out = fmt::format("PathFileType\t4\t(X/Y/Z)\t{}\n", file_name);
  out += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  out += fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", d.data_rate_hz, d.camera_rate_hz, d.frames(),
                     d.marker_names.size(), units, d.orig_data_rate_hz, d.orig_data_start_frame,
                     d.orig_num_frames ? d.orig_num_frames : static_cast<int>(d.frames()));
  out += "Frame#\tTime";
  for (const auto& n : d.marker_names) out += "\t" + n + "\t\t";
  out += "\n\t";
  for (size_t m = 1; m <= d.marker_names.size(); ++m) out += fmt::format("\tX{0}\tY{0}\tZ{0}", m);
  out += "\n\n";
  for (size_t f = 0; f < d.frames(); ++f) {
    const int frame = d.frame_numbers.empty() ? static_cast<int>(f) + 1 : d.frame_numbers[f];
    fmt::format_to(std::back_inserter(out), "{}\t{}", frame, d.time_s[f]);
    for (const auto& p : d.positions_m[f])
      for (double c : p) {
        out += '\t';
        if (std::isfinite(c)) fmt::format_to(std::back_inserter(out), "{}", c * per_unit);
      }
    out += '\n';
  }
  return out;
}

void write_trc(const MarkerTrajectories& d, const std::string& path, const std::string& units) {
  write_file_atomically(path, format_trc(d, std::filesystem::path(path).filename().string(), units));
}

}  // namespace ahtsim::io
