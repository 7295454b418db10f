#pragma once
// Deterministic one-at-a-time sensitivity (SPEC §9; thesis Ch. 3 Fig. 3.8, Ch. 5): each chosen
// parameter is moved alone, the others held at the model's values, over
//   standard scores z: θ = μ + z σ (μ ± 2σ; σ from the identification file or the model's sd), or
//   percentages q: θ = μ (1 + q/100) (±10 %, ±20 %),
// and each run is compared with the measured data: the objective F, the RMSE of every channel,
// and the change of each channel's peak max|y| relative to the nominal run (step 0).
// The runs are independent and run in parallel.
#include <string>
#include <vector>

#include "ahtsim/identify/simulation_objective.h"

namespace ahtsim::identify {

struct SweepPoint {
  double step = 0.0;    ///< z or percent
  double value = 0.0;   ///< the parameter's value
  bool ok = true;
  std::string failure;
  double objective = 0.0;                   ///< F = Σ r²
  std::vector<double> rmse;                 ///< per channel, against the data
  std::vector<double> peak;                 ///< per channel, max|y_sim| over the window
  std::vector<double> peak_change_percent;  ///< against the nominal run
};

struct ParameterSweep {
  std::string name;
  double nominal = 0.0;
  double sd = 0.0;  ///< standard-score sweeps only
  std::vector<SweepPoint> points;
};

struct SensitivityResult {
  std::string name;
  std::string model;
  SweepKind kind = SweepKind::kStandardScore;
  std::vector<std::string> channels, units;
  std::vector<double> measured_peak;  ///< per channel
  SweepPoint nominal;
  std::vector<ParameterSweep> sweeps;
  int threads = 1;
  double wall_time_s = 0.0;
};

/// Throws ahtsim::Error for an unknown parameter, or a standard-score sweep of a parameter
/// without σ, naming the identification file.
SensitivityResult run_sensitivity(const SimulationObjective& objective, int threads = 0);

std::string format_sensitivity_json(const SensitivityResult& r);
void print_sensitivity_table(std::ostream& out, const SensitivityResult& r);

}  // namespace ahtsim::identify
