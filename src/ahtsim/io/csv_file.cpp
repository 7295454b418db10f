#include "ahtsim/io/csv_file.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string_view>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/text_fields.h"
#include "ahtsim/io/time_series_rows.h"

namespace ahtsim::io {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Table {
  TimeSeries series;
  size_t header_line = 0;
  std::string origin;
};

[[noreturn]] void fail_at(const std::string& origin, size_t line, const std::string& what) {
  throw Error(fmt::format("{}:{}: {}", origin, line, what));
}

bool skipped(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

// "name [unit]" → {name, unit}.
TimeSeries::Column parse_header_cell(std::string_view cell, const std::string& origin,
                                     size_t line) {
  const size_t open = cell.find('[');
  const std::string name(trim(cell.substr(0, open)));
  if (name.empty())
    fail_at(origin, line, fmt::format("empty column name in header cell '{}'", excerpt(cell)));
  if (open == std::string_view::npos) return {name, "", {}};
  const size_t close = cell.find(']', open);
  if (close == std::string_view::npos || close + 1 != cell.size())
    fail_at(origin, line,
            fmt::format("column '{}': malformed unit '{}' (expected 'name [unit]')", excerpt(name), excerpt(cell)));
  return {name, std::string(trim(cell.substr(open + 1, close - open - 1))), {}};
}

// The header's columns, in file order (the time column included).
std::vector<TimeSeries::Column> parse_header(std::string_view line, const std::string& origin,
                                             size_t number) {
  std::vector<TimeSeries::Column> columns;
  for (std::string_view cell : split_cells(line, ',')) {
    TimeSeries::Column c = parse_header_cell(cell, origin, number);
    for (const auto& other : columns)
      if (other.name == c.name)
        fail_at(origin, number, fmt::format("column '{}' appears twice in the header", excerpt(c.name)));
    columns.push_back(std::move(c));
  }
  return columns;
}

size_t find_time(const std::vector<TimeSeries::Column>& columns, const std::string& time_column,
                 const std::string& time_unit, const std::string& origin, size_t line) {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name != time_column) continue;
    if (!columns[i].unit.empty() && columns[i].unit != time_unit)
      fail_at(origin, line,
              fmt::format("column '{}': time unit must be {}, not '{}'", time_column, time_unit,
                          excerpt(columns[i].unit)));
    return i;
  }
  fail_at(origin, line, fmt::format("column '{}': no such column in the header", time_column));
}

void add_row(std::string_view line, size_t number, const std::vector<TimeSeries::Column>& header,
             size_t time_index, Table& table) {
  const auto cells = split_cells(line, ',');
  if (cells.size() != header.size()) {
    const std::string which =
        cells.size() < header.size()
            ? fmt::format("column '{}' has no value", excerpt(header[cells.size()].name))
            : fmt::format("cell {} is beyond the last column '{}'", header.size() + 1,
                          excerpt(header.back().name));
    fail_at(table.origin, number,
            fmt::format("{} cells for {} columns ({})", cells.size(), header.size(), which));
  }
  TimeSeries& ts = table.series;
  for (size_t i = 0, data = 0; i < cells.size(); ++i) {
    const auto value = parse_finite_number(cells[i]);
    if (!value)
      fail_at(table.origin, number,
              fmt::format("column '{}': '{}' is not a finite number", excerpt(header[i].name), excerpt(cells[i])));
    if (i != time_index) {
      ts.columns[data++].values.push_back(*value);
      continue;
    }
    if (!ts.time_s.empty() && !(*value > ts.time_s.back()))
      fail_at(table.origin, number,
              fmt::format("column '{}': time '{}' does not increase (previous row: {})",
                          excerpt(header[i].name), excerpt(cells[i]), ts.time_s.back()));
    ts.time_s.push_back(*value);
  }
}

Table parse_table(const std::string& text, const std::string& origin,
                  const std::string& time_column, const std::string& time_unit = "s") {
  if (time_unit != "s" && time_unit != "ms")
    throw Error(fmt::format("{}: column '{}': time unit '{}' is not s or ms", origin, time_column,
                            time_unit));
  Table table;
  table.origin = origin;
  const auto lines = split_lines(text);
  std::vector<TimeSeries::Column> header;
  size_t time_index = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    if (skipped(lines[k])) continue;
    if (header.empty()) {
      table.header_line = k + 1;
      header = parse_header(lines[k], origin, k + 1);
      time_index = find_time(header, time_column, time_unit, origin, k + 1);
      for (size_t i = 0; i < header.size(); ++i)
        if (i != time_index) table.series.columns.push_back(header[i]);
      continue;
    }
    add_row(lines[k], k + 1, header, time_index, table);
  }
  if (header.empty()) throw Error(origin + ":1: empty file (no header line of column names)");
  if (table.series.rows() == 0)
    fail_at(origin, table.header_line,
            fmt::format("column '{}': the file has a header but no data rows", time_column));
  if (time_unit == "ms")
    for (double& t : table.series.time_s) t *= 1e-3;
  return table;
}

// Multiplier to SI for one planar-pose column, or an error naming file, line and column.
double si_factor(const TimeSeries::Column& c, const std::string& si_unit, const Table& table) {
  if (c.unit.empty() || c.unit == si_unit) return 1.0;
  if (si_unit == "m" && c.unit == "mm") return 1e-3;
  if (si_unit == "rad" && c.unit == "deg") return kPi / 180.0;
  const char* allowed = si_unit == "m" ? "m or mm" : "rad or deg";
  fail_at(table.origin, table.header_line,
          fmt::format("column '{}': unit '{}' is not {}", c.name, c.unit, allowed));
}

TimeSeries::Column pose_column(const Table& table, const std::string& name,
                               const std::string& si_unit) {
  const int i = table.series.find(name);
  if (i < 0)
    fail_at(table.origin, table.header_line,
            fmt::format("column '{}': required for a planar pose (time, x, y, pitch)", name));
  const TimeSeries::Column& c = table.series.columns[static_cast<size_t>(i)];
  const double factor = si_factor(c, si_unit, table);
  TimeSeries::Column out{name + "_" + si_unit, si_unit, c.values};
  for (double& v : out.values) v *= factor;
  return out;
}

void check_label(const std::string& text, const char* what, const std::string& column) {
  if (text.find_first_of(",[]#\n\r") != std::string::npos || trim(text) != text)
    throw Error(
        fmt::format("CSV column '{}': {} '{}' cannot be written (it contains , [ ] # a "
                    "newline or surrounding blanks)",
                    column, what, text));
}

void check_writable(const TimeSeries& series) {
  for (size_t r = 1; r < series.rows(); ++r)
    if (!(series.time_s[r] > series.time_s[r - 1]))
      throw Error(fmt::format("CSV column 'time': row {} ({}) does not increase from row {} ({})",
                              r + 1, series.time_s[r], r, series.time_s[r - 1]));
  for (size_t i = 0; i < series.columns.size(); ++i) {
    const auto& c = series.columns[i];
    if (c.name.empty() || c.name == "time" || series.find(c.name) != static_cast<int>(i))
      throw Error(
          fmt::format("CSV column {}: name '{}' is empty, 'time' or a duplicate", i + 1, c.name));
    check_label(c.name, "name", c.name);
    check_label(c.unit, "unit", c.name);
    if (c.values.size() != series.rows())
      throw Error(fmt::format("CSV column '{}': {} values for {} times", c.name, c.values.size(),
                              series.rows()));
  }
}

}  // namespace

TimeSeries parse_csv_time_series(const std::string& text, const std::string& origin,
                                 const std::string& time_column, const std::string& time_unit) {
  return parse_table(text, origin, time_column, time_unit).series;
}

TimeSeries read_csv_time_series(const std::string& path, const std::string& time_column,
                                const std::string& time_unit) {
  return parse_csv_time_series(read_text_file(path), path, time_column, time_unit);
}

std::string format_csv(const TimeSeries& series) {
  check_writable(series);
  std::string out = "time [s]";
  for (const auto& c : series.columns)
    out += c.unit.empty() ? "," + c.name : fmt::format(",{} [{}]", c.name, c.unit);
  out += '\n';
  append_time_series_rows(out, series, ',', "CSV");
  return out;
}

void write_csv(const TimeSeries& series, const std::string& path) {
  write_file_atomically(path, format_csv(series));
}

TimeSeries read_planar_pose_csv(const std::string& path) {
  const Table table = parse_table(read_text_file(path), path, "time");
  TimeSeries out;
  out.time_s = table.series.time_s;
  out.columns = {pose_column(table, "x", "m"), pose_column(table, "y", "m"),
                 pose_column(table, "pitch", "rad")};
  return out;
}

}  // namespace ahtsim::io
