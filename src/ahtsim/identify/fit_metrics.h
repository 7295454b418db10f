#pragma once
// Fit quality of one channel (SPEC §9, thesis Eqs. 3.3–3.5), simulated y_sim against
// measured y_exp on the same samples:
//   RMSE  = √(mean((y_sim − y_exp)²))
//   NRMSE = RMSE / (max y_exp − min y_exp) × 100 %
//   peak difference = (max|y_sim| − max|y_exp|) / max|y_exp| × 100 %
// and the marker RMSE of the quasi-static objective (Eq. 4.9): √(F / (markers · n)).
#include <vector>

namespace ahtsim::identify {

struct ChannelMetrics {
  double rmse = 0.0;
  double nrmse_percent = 0.0;
  double peak_difference_percent = 0.0;
};

/// Throws ahtsim::Error for empty or mismatched inputs.
ChannelMetrics channel_metrics(const std::vector<double>& simulated, const std::vector<double>& measured);

/// Eq. 4.9: F summed over n frames of `markers` marker distances squared.
double marker_rmse(double objective, int frames, int markers = 6);

}  // namespace ahtsim::identify
