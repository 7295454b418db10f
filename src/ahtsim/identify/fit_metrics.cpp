#include "ahtsim/identify/fit_metrics.h"

#include <algorithm>
#include <cmath>

#include "ahtsim/error.h"

namespace ahtsim::identify {

ChannelMetrics channel_metrics(const std::vector<double>& sim, const std::vector<double>& exp) {
  if (sim.empty() || sim.size() != exp.size())
    throw Error("fit metrics: " + std::to_string(sim.size()) + " simulated and " + std::to_string(exp.size()) +
                " measured samples (need equal, non-zero counts)");
  double ss = 0, peak_sim = 0, peak_exp = 0;
  for (size_t i = 0; i < sim.size(); ++i) {
    ss += (sim[i] - exp[i]) * (sim[i] - exp[i]);
    peak_sim = std::max(peak_sim, std::abs(sim[i]));
    peak_exp = std::max(peak_exp, std::abs(exp[i]));
  }
  const auto [lo, hi] = std::minmax_element(exp.begin(), exp.end());
  ChannelMetrics m;
  m.rmse = std::sqrt(ss / static_cast<double>(sim.size()));
  m.nrmse_percent = *hi > *lo ? m.rmse / (*hi - *lo) * 100.0 : std::nan("");
  m.peak_difference_percent = peak_exp > 0 ? (peak_sim - peak_exp) / peak_exp * 100.0 : std::nan("");
  return m;
}

double marker_rmse(double objective, int frames, int markers) {
  if (frames <= 0 || markers <= 0) throw Error("marker RMSE: frames and markers must be positive");
  return std::sqrt(objective / (static_cast<double>(markers) * frames));
}

}  // namespace ahtsim::identify
