#pragma once
// Number formatting for .osim files: shortest text that reads back to the same double
// (17 significant digits at most), so export → import is exact.
#include <cstdio>
#include <string>
#include <vector>

#include "ahtsim/model/model.h"

namespace ahtsim::io::osim {

inline std::string number_text(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

inline std::string numbers_text(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + number_text(v[i]);
  return s;
}

inline std::string vec3_text(const Vec3& v) { return numbers_text({v[0], v[1], v[2]}); }

}  // namespace ahtsim::io::osim
