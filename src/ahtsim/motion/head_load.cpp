#include "ahtsim/motion/head_load.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim {

std::string to_string(LoadFrame frame) { return frame == LoadFrame::kHead ? "head" : "ground"; }

void HeadLoad::validate() const {
  const size_t n = time_s.size();
  if (n == 0) throw Error(source + ": the head load has no samples");
  if (force_x_N.size() != n || force_y_N.size() != n || torque_z_Nm.size() != n)
    throw Error(source + ": the head load's force and torque series must have one value per time");
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(time_s[i]) || !std::isfinite(force_x_N[i]) || !std::isfinite(force_y_N[i]) ||
        !std::isfinite(torque_z_Nm[i]))
      throw Error(fmt::format("{}: head load sample {} (t = {} s) is not finite", source, i, time_s[i]));
    if (i > 0 && !(time_s[i] > time_s[i - 1]))
      throw Error(fmt::format("{}: head load times must increase strictly (sample {}: {} s after {} s)", source, i, time_s[i],
                              time_s[i - 1]));
  }
  for (double p : point_m)
    if (!std::isfinite(p)) throw Error(source + ": the head load's point is not finite");
}

HeadLoadSample HeadLoad::at(double t) const {
  const size_t n = time_s.size();
  if (n == 1 || t <= time_s.front()) return {force_x_N.front(), force_y_N.front(), torque_z_Nm.front()};
  if (t >= time_s.back()) return {force_x_N.back(), force_y_N.back(), torque_z_Nm.back()};
  const size_t i = static_cast<size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  const double w = (t - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
  auto lerp = [&](const std::vector<double>& v) { return v[i - 1] + w * (v[i] - v[i - 1]); };
  return {lerp(force_x_N), lerp(force_y_N), lerp(torque_z_Nm)};
}

std::string HeadLoad::describe() const {
  return fmt::format("head load: {} samples over {:g} s, force at ({:g}, {:g}, {:g}) m on the head, {} frame, from {}",
                     time_s.size(), time_s.back() - time_s.front(), point_m[0], point_m[1], point_m[2], to_string(frame), source);
}

}  // namespace ahtsim
