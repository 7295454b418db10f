#include "ahtsim/io/sto_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <string_view>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/text_fields.h"
#include "ahtsim/io/time_series_rows.h"

namespace ahtsim::io {
namespace {

using Lines = std::vector<std::string_view>;

[[noreturn]] void fail_at(const std::string& origin, size_t line, const std::string& what) {
  throw Error(fmt::format("{}:{}: {}", origin, line, what));
}

struct Count {
  size_t value = 0;
  size_t line = 0;
};

struct Header {
  std::string name;
  std::optional<bool> in_degrees;
  std::optional<Count> rows, columns;  // nColumns includes time
  size_t first_data_line = 0;          // 0-based index of the line after endheader
};

Count parse_count(std::string_view text, std::string_view key, const std::string& origin,
                  size_t line) {
  Count c{0, line};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), c.value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    fail_at(origin, line, fmt::format("header {}: '{}' is not a count", excerpt(key), excerpt(text)));
  return c;
}

void read_key_value(std::string_view line, size_t number, const std::string& origin, Header& h) {
  const size_t eq = line.find('=');
  const std::string_view key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
  if (key == "nRows") h.rows = parse_count(value, key, origin, number);
  if (key == "nColumns") h.columns = parse_count(value, key, origin, number);
  if (key != "inDegrees") return;
  if (value != "yes" && value != "no")
    fail_at(origin, number, fmt::format("header inDegrees: '{}' is neither yes nor no", excerpt(value)));
  h.in_degrees = value == "yes";
}

// Old SIMM-style "datarows N" / "datacolumns N"; other lines are ignored.
void read_old_style(std::string_view line, size_t number, const std::string& origin, Header& h) {
  const auto fields = split_whitespace(line);
  if (fields.size() != 2) return;
  if (fields[0] == "datarows") h.rows = parse_count(fields[1], fields[0], origin, number);
  if (fields[0] == "datacolumns") h.columns = parse_count(fields[1], fields[0], origin, number);
}

std::string name_from(std::string_view first_line) {
  const std::string_view t = trim(first_line);
  const auto fields = split_whitespace(t);
  if (fields.size() >= 2 && fields[0] == "name") return std::string(trim(t.substr(4)));
  return std::string(t);
}

Header parse_header(const Lines& lines, const std::string& origin) {
  Header h;
  for (size_t k = 0; k < lines.size(); ++k) {
    const std::string_view line = trim(lines[k]);
    if (line == "endheader") {
      h.first_data_line = k + 1;
      return h;
    }
    if (line.find('=') != std::string_view::npos)
      read_key_value(line, k + 1, origin, h);
    else if (k == 0)
      h.name = name_from(line);
    else
      read_old_style(line, k + 1, origin, h);
  }
  throw Error(
      fmt::format("{}: no 'endheader' line: not an OpenSim Storage (.sto/.mot) file", origin));
}

std::vector<std::string> parse_labels(std::string_view line, size_t number,
                                      const std::string& origin) {
  std::vector<std::string_view> cells =
      line.find('\t') != std::string_view::npos ? split_cells(line, '\t') : split_whitespace(line);
  while (!cells.empty() && cells.back().empty()) cells.pop_back();  // trailing tabs
  std::vector<std::string> labels;
  for (std::string_view cell : cells) {
    if (cell.empty()) fail_at(origin, number, fmt::format("column {}: empty column label", labels.size() + 1));
    for (const auto& other : labels)
      if (other == cell) fail_at(origin, number, fmt::format("column '{}' appears twice", excerpt(cell)));
    labels.emplace_back(cell);
  }
  if (labels.empty() || (labels[0] != "time" && labels[0] != "Time"))
    fail_at(origin, number,
            labels.empty() ? std::string("column 'time': no column labels after endheader")
                           : fmt::format("column 'time': the first label must be time, not '{}'", excerpt(labels[0])));
  return labels;
}

void add_row(std::string_view line, size_t number, const std::vector<std::string>& labels,
             const std::string& origin, TimeSeries& ts) {
  const auto fields = split_whitespace(line);
  if (fields.size() != labels.size()) {
    const std::string& last = labels[std::min(fields.size(), labels.size() - 1)];
    fail_at(origin, number,
            fmt::format("column '{}': {} values for {} columns", excerpt(last), fields.size(),
                        labels.size()));
  }
  for (size_t i = 0; i < fields.size(); ++i) {
    const auto value = parse_finite_number(fields[i]);
    if (!value)
      fail_at(origin, number,
              fmt::format("column '{}': '{}' is not a finite number", excerpt(labels[i]), excerpt(fields[i])));
    if (i > 0) {
      ts.columns[i - 1].values.push_back(*value);
    } else if (!ts.time_s.empty() && !(*value > ts.time_s.back())) {
      fail_at(origin, number,
              fmt::format("column '{}': time '{}' does not increase (previous "
                          "row: {})",
                          labels[0], excerpt(fields[0]), ts.time_s.back()));
    } else {
      ts.time_s.push_back(*value);
    }
  }
}

void check_counts(const Header& h, const TimeSeries& ts, const std::string& origin) {
  if (h.rows && h.rows->value != ts.rows())
    fail_at(origin, h.rows->line,
            fmt::format("header says {} rows but the file has {}", h.rows->value, ts.rows()));
  if (h.columns && h.columns->value != ts.columns.size() + 1)
    fail_at(origin, h.columns->line,
            fmt::format("header says {} columns but the label line has {} (time included)",
                        h.columns->value, ts.columns.size() + 1));
}

void check_unit(const TimeSeries::Column& c, bool in_degrees) {
  const bool rad = c.unit.rfind("rad", 0) == 0, deg = c.unit.rfind("deg", 0) == 0;
  if ((in_degrees && rad) || (!in_degrees && deg))
    throw Error(
        fmt::format("Storage column '{}': unit '{}' contradicts inDegrees={} (values are "
                    "written unconverted)",
                    c.name, c.unit, in_degrees ? "yes" : "no"));
}

void check_writable(const TimeSeries& ts, const std::string& name, bool in_degrees) {
  if (name.empty() || name.find_first_of("=\n\r") != std::string::npos)
    throw Error(fmt::format("Storage name '{}' is empty or holds '=' or a newline", name));
  for (size_t r = 1; r < ts.rows(); ++r)
    if (!(ts.time_s[r] > ts.time_s[r - 1]))
      throw Error(fmt::format("Storage column 'time': row {} ({}) does not increase from {}", r + 1,
                              ts.time_s[r], ts.time_s[r - 1]));
  for (size_t i = 0; i < ts.columns.size(); ++i) {
    const auto& c = ts.columns[i];
    if (c.name.empty() || c.name == "time" || ts.find(c.name) != static_cast<int>(i) ||
        c.name.find_first_of(" \t\n\r") != std::string::npos)
      throw Error(
          fmt::format("Storage column {}: label '{}' is empty, 'time', a duplicate or "
                      "holds whitespace",
                      i + 1, c.name));
    if (c.values.size() != ts.rows())
      throw Error(fmt::format("Storage column '{}': {} values for {} times", c.name,
                              c.values.size(), ts.rows()));
    check_unit(c, in_degrees);
  }
}

}  // namespace

StorageFile parse_storage(const std::string& text, const std::string& origin) {
  const Lines lines = split_lines(text);
  const Header h = parse_header(lines, origin);
  size_t k = h.first_data_line;
  while (k < lines.size() && trim(lines[k]).empty()) ++k;
  if (k == lines.size()) fail_at(origin, k, "no label line after endheader");
  const std::vector<std::string> labels = parse_labels(trim(lines[k]), k + 1, origin);
  StorageFile out{h.name, h.in_degrees, {}};
  for (size_t i = 1; i < labels.size(); ++i) out.series.columns.push_back({labels[i], "", {}});
  for (++k; k < lines.size(); ++k)
    if (!trim(lines[k]).empty()) add_row(lines[k], k + 1, labels, origin, out.series);
  check_counts(h, out.series, origin);
  return out;
}

StorageFile read_storage(const std::string& path) {
  return parse_storage(read_text_file(path), path);
}

TimeSeries read_sto(const std::string& path) { return read_storage(path).series; }

std::string format_sto(const TimeSeries& series, const std::string& name, bool in_degrees,
                       const std::vector<std::string>& description) {
  check_writable(series, name, in_degrees);
  std::string out = fmt::format("{}\nversion=1\nnRows={}\nnColumns={}\ninDegrees={}\n", name,
                                series.rows(), series.columns.size() + 1, in_degrees ? "yes" : "no");
  for (const auto& line : description) {
    if (line.find_first_of("=\n\r") != std::string::npos || trim(line) == "endheader")
      throw Error(fmt::format("Storage description line '{}' holds '=', a newline or is endheader", line));
    out += line + '\n';
  }
  out += "endheader\n";
  out += "time";
  for (const auto& c : series.columns) out += "\t" + c.name;
  out += '\n';
  append_time_series_rows(out, series, '\t', "Storage");
  return out;
}

void write_sto(const TimeSeries& series, const std::string& path, const std::string& name,
               bool in_degrees, const std::vector<std::string>& description) {
  write_file_atomically(path, format_sto(series, name, in_degrees, description));
}

}  // namespace ahtsim::io
