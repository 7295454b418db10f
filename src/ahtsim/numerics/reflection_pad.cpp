#include "ahtsim/numerics/reflection_pad.h"

#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim {

std::vector<double> pad_by_odd_reflection(const std::vector<double>& x, size_t count) {
  const size_t n = x.size();
  if (count >= n && count > 0)
    throw Error(fmt::format("padding by reflection: {} samples asked for a signal of {}", count, n));
  std::vector<double> out;
  out.reserve(n + 2 * count);
  for (size_t k = count; k >= 1; --k) out.push_back(2 * x[0] - x[k]);
  out.insert(out.end(), x.begin(), x.end());
  for (size_t k = 1; k <= count; ++k) out.push_back(2 * x[n - 1] - x[n - 1 - k]);
  return out;
}

}  // namespace ahtsim
