#pragma once
// A time window of a sampled series (the window of an identification or an IMU analysis).
#include <optional>
#include <string>

#include "ahtsim/numerics/time_series.h"

namespace ahtsim {

/// The rows of `series` with start_s ≤ t ≤ end_s; throws ahtsim::Error naming `origin` for an
/// empty or reversed window or one outside [t_first, t_last].
TimeSeries select_time_window(const TimeSeries& series, std::optional<double> start_s,
                              std::optional<double> end_s, const std::string& origin);

}  // namespace ahtsim
