#include "ahtsim/numerics/time_window.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

bool within(double t, double lo, double hi) {
  const double tol = 1e-9 * std::max({1.0, std::fabs(lo), std::fabs(hi)});
  return t >= lo - tol && t <= hi + tol;
}

}  // namespace

TimeSeries select_time_window(const TimeSeries& series, std::optional<double> start_s,
                              std::optional<double> end_s, const std::string& origin) {
  if (series.rows() == 0) throw Error(origin + ": no samples to select a window from");
  const double first = series.time_s.front(), last = series.time_s.back();
  const double lo = start_s.value_or(first), hi = end_s.value_or(last);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    throw Error(fmt::format("{}: column 'time': window [{}, {}] s is empty or reversed", origin, lo, hi));
  if (!within(lo, first, last) || !within(hi, first, last))
    throw Error(fmt::format("{}: column 'time': window [{}, {}] s lies outside the record [{}, {}] s",
                            origin, lo, hi, first, last));
  TimeSeries out;
  out.columns = series.columns;
  for (auto& c : out.columns) c.values.clear();
  const double tol = 1e-9 * std::max({1.0, std::fabs(lo), std::fabs(hi)});
  for (size_t r = 0; r < series.rows(); ++r) {
    const double t = series.time_s[r];
    if (t < lo - tol || t > hi + tol) continue;
    out.time_s.push_back(t);
    for (size_t i = 0; i < series.columns.size(); ++i) out.columns[i].values.push_back(series.columns[i].values[r]);
  }
  if (out.rows() < 2)
    throw Error(fmt::format("{}: column 'time': window [{}, {}] s holds {} sample(s), fewer than 2",
                            origin, lo, hi, out.rows()));
  return out;
}

}  // namespace ahtsim
