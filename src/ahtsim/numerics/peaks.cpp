#include "ahtsim/numerics/peaks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

// Local maxima; a plateau counts once, at its middle.
std::vector<size_t> local_maxima(const std::vector<double>& y) {
  std::vector<size_t> out;
  for (size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > y[i - 1])) continue;
    size_t j = i;
    while (j + 1 < y.size() && y[j + 1] == y[i]) ++j;
    if (j + 1 < y.size() && y[j + 1] < y[i]) out.push_back((i + j) / 2);
    i = j;
  }
  return out;
}

double prominence(const std::vector<double>& y, size_t peak) {
  const double h = y[peak];
  double left_base = h, right_base = h;
  for (size_t i = peak; i-- > 0 && y[i] <= h;) left_base = std::min(left_base, y[i]);
  for (size_t i = peak + 1; i < y.size() && y[i] <= h; ++i) right_base = std::min(right_base, y[i]);
  return h - std::max(left_base, right_base);
}

}  // namespace

std::vector<Peak> find_peaks(const std::vector<double>& time_s, const std::vector<double>& y,
                             const PeakCriteria& c) {
  if (time_s.size() != y.size())
    throw Error(fmt::format("find_peaks: {} times for {} values", time_s.size(), y.size()));
  std::vector<Peak> candidates;
  for (size_t i : local_maxima(y)) {
    const Peak p{i, time_s[i], y[i], prominence(y, i)};
    if (p.value >= c.min_height && p.prominence >= c.min_prominence) candidates.push_back(p);
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Peak& a, const Peak& b) { return a.value > b.value; });
  std::vector<Peak> chosen;
  for (const Peak& p : candidates) {
    const bool near = std::any_of(chosen.begin(), chosen.end(), [&](const Peak& q) {
      return std::fabs(q.time_s - p.time_s) < c.min_separation_s;
    });
    if (!near) chosen.push_back(p);
  }
  std::sort(chosen.begin(), chosen.end(), [](const Peak& a, const Peak& b) { return a.index < b.index; });
  return chosen;
}

}  // namespace ahtsim
