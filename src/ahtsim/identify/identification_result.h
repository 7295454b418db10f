#pragma once
// Everything one identification produced, as plain data (written by io/identification_result_file.h,
// drawn by report/fit_report.h): the fit from every start, the spread over starts, the fit
// metrics per channel (Eqs. 3.3–3.5), the identifiability at the optimum (Eq. 5.3) with the
// approximate confidence intervals and correlations, and the simulated channels at the first
// start and at the optimum beside the measured ones.
#include <string>
#include <vector>

#include "ahtsim/identify/fit.h"
#include "ahtsim/identify/fit_metrics.h"
#include "ahtsim/identify/identifiability.h"
#include "ahtsim/identify/identification.h"
#include "ahtsim/identify/quasi_static.h"

namespace ahtsim::identify {

struct ParameterSpread {
  double min = 0.0, max = 0.0;
  double spread_percent = 0.0;  ///< (max − min) / |best| × 100 over the starts at the optimum
};

struct ChannelFit {
  std::string name;
  std::string unit;
  ChannelMetrics first;  ///< at the first start
  ChannelMetrics final;  ///< at the optimum
};

struct IdentificationResult {
  std::string name;
  std::string origin;
  std::string model;
  std::string engine_note;
  std::string objective;
  std::string base_motion;            ///< the spline's description (cutoff / λ)
  std::string resampling;
  double period_frequency_hz = 0.0;   ///< Eq. 5.2 only
  double period_start_s = 0.0, period_end_s = 0.0;
  std::vector<std::string> parameters;
  std::vector<double> lower, upper;
  FitResult fit;
  std::vector<ParameterSpread> spread;  ///< over the starts that reached the optimum
  int starts_at_optimum = 0;            ///< F within 1 % of the best start's
  std::vector<ChannelFit> channels;   ///< per channel; for Eq. 5.2 also "|a|"
  Identifiability identifiability;
  // Curves for the overlay: measured and simulated at the first start and the optimum.
  std::vector<double> time_s;
  std::vector<std::vector<double>> measured, simulated_first, simulated_final;
  int residual_count = 0;
  /// Eq. 4.9 marker RMSE per marker and over all, at the first start and the optimum (the
  /// marker objective only; empty otherwise).
  MarkerRmse markers_first, markers_final;
};

}  // namespace ahtsim::identify
