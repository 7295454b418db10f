#include "ahtsim/io/time_series_rows.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "ahtsim/error.h"

namespace ahtsim::io {
namespace {

void append_number(std::string& out, double value, const std::string& format,
                   const std::string& column, size_t row) {
  if (!std::isfinite(value))
    throw Error(fmt::format("{} column '{}': row {} is {}, which cannot be read back", format,
                            column, row + 1, value));
  fmt::format_to(std::back_inserter(out), "{}", value);
}

}  // namespace

void append_time_series_rows(std::string& out, const TimeSeries& series, char separator,
                             const std::string& format) {
  for (size_t r = 0; r < series.rows(); ++r) {
    append_number(out, series.time_s[r], format, "time", r);
    for (const auto& c : series.columns) {
      out += separator;
      append_number(out, c.values[r], format, c.name, r);
    }
    out += '\n';
  }
}

}  // namespace ahtsim::io
