#include "ahtsim/tools/calibrate_tool.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/version.h"

namespace ahtsim::tools {
namespace {

// JSON has no infinity or NaN: a non-finite number is written as null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

identify::CalibrationObjective prepare_calibration(const identify::Calibration& c) {
  return identify::prepare_calibration(c, io::load_model(c.model), io::load_shaker(c.shaker));
}

CalibrationRun run_calibration(const identify::Calibration& c, const identify::FitProgress& progress, int threads_override) {
  identify::Calibration cal = c;
  if (threads_override > 0) cal.fit.threads = threads_override;
  CalibrationRun run;
  run.objective = std::make_shared<const identify::CalibrationObjective>(prepare_calibration(cal));
  run.result = identify::calibrate(*run.objective, progress);
  return run;
}

std::string format_calibration_json(const CalibrationRun& run) {
  using nlohmann::json;
  const identify::Calibration& c = run.objective->calibration();
  const identify::CalibrationResult& r = run.result;
  const identify::Identifiability& id = r.identifiability;
  json j;
  j["format"] = "ahtsim-calibration-result/1";
  j["ahtsim_version"] = kVersion;
  j["name"] = c.name;
  j["calibration_file"] = c.origin;
  j["model"] = c.model;
  j["shaker"] = c.shaker;
  j["engine"] = run.objective->engine_note();
  j["accuracy"] = c.accuracy;
  j["duration_s"] = c.duration_s;
  j["set"] = json::object();
  for (const auto& [k, v] : c.sets) j["set"][k] = v;
  j["objective"] = "F = sum_i ((y_i - published_i) / sigma_i)^2 over the targets (SPEC §9 weighted form, Eq. 3.2)";
  j["objective_value"] = r.fit.best_start().objective;
  for (size_t i = 0; i < c.targets.size(); ++i) {
    const auto& t = c.targets[i];
    const PeakQuantity& q = peak_quantity(t.quantity);
    j["targets"].push_back({{"protocol", identify::to_string(t.protocol)}, {"quantity", q.name}, {"unit", q.unit},
                            {"published", t.value}, {"sigma", t.sigma}, {"source", t.source},
                            {"at_first_start", number(r.first_values[i])}, {"fitted", number(r.fitted_values[i])},
                            {"residual_in_sigma", number((r.fitted_values[i] - t.value) / t.sigma)}});
  }
  const auto& best = r.fit.best_start().fitted;
  for (size_t k = 0; k < c.parameters.size(); ++k) {
    const auto& p = c.parameters[k];
    j["parameters"].push_back({{"name", p.name}, {"lower", p.lower}, {"upper", p.upper}, {"fitted", best[k]},
                               {"standard_error", number(id.standard_errors[k])},
                               {"ci95", {number(id.ci95_lower[k]), number(id.ci95_upper[k])}},
                               {"at_bound", best[k] <= p.lower + 1e-9 * (p.upper - p.lower) || best[k] >= p.upper - 1e-9 * (p.upper - p.lower)},
                               {"spread_over_starts_percent", number(r.spread_percent[k])}});
  }
  json corr = json::array();
  for (long a = 0; a < id.correlation.rows(); ++a) {
    json row = json::array();
    for (long b = 0; b < id.correlation.cols(); ++b) row.push_back(number(id.correlation(a, b)));
    corr.push_back(row);
  }
  j["identifiability"] = {{"hessian", "H = 2 J^T J at the optimum (Eq. 5.3), J of the residuals (y - published)/sigma"},
                          {"d_optimality", number(id.d_optimality)},
                          {"condition_lambda_min_over_max", number(id.condition)},
                          {"m_optimality", number(id.m_optimality)},
                          {"d_optimality_relative_parameters", number(id.d_optimality_relative)},
                          {"condition_relative_parameters", number(id.condition_relative)},
                          {"eigenvalues", id.eigenvalues},
                          {"ci_method", "linearised: C = (J^T J)^-1 (the targets' sigma as standard deviations, s^2 = 1), 95 % = +-1.96 sqrt(C_jj)"},
                          {"correlation", corr}};
  j["starts_at_optimum"] = r.starts_at_optimum;
  for (const auto& s : r.fit.starts)
    j["starts"].push_back({{"start", s.start}, {"fitted", s.fitted}, {"initial_objective", s.initial_objective},
                           {"objective", s.objective}, {"iterations", s.iterations}, {"evaluations", s.evaluations},
                           {"converged", s.converged}, {"termination", s.termination}});
  j["threads"] = r.fit.threads;
  j["wall_time_s"] = r.fit.wall_time_s;
  return j.dump(2) + "\n";
}

std::string format_calibration_table(const CalibrationRun& run) {
  const identify::Calibration& c = run.objective->calibration();
  const identify::CalibrationResult& r = run.result;
  std::string s = fmt::format("calibration '{}': model {}, shaker {}, F = {:.6g} (first start {:.6g}), {} of {} starts at the optimum\n",
                              c.name, c.model, c.shaker, r.fit.best_start().objective, r.fit.starts[0].initial_objective,
                              r.starts_at_optimum, r.fit.starts.size());
  s += fmt::format("  {:<7} {:<38} {:>11} {:>9} {:>11} {:>11} {:>9}\n", "shake", "quantity", "published", "sigma", "first", "fitted",
                   "res/sigma");
  for (size_t i = 0; i < c.targets.size(); ++i) {
    const auto& t = c.targets[i];
    s += fmt::format("  {:<7} {:<38} {:>11.5g} {:>9.3g} {:>11.5g} {:>11.5g} {:>9.3f}\n", identify::to_string(t.protocol),
                     peak_quantity(t.quantity).name, t.value, t.sigma, r.first_values[i], r.fitted_values[i],
                     (r.fitted_values[i] - t.value) / t.sigma);
  }
  s += fmt::format("  {:<36} {:>12} {:>27} {:>12}\n", "parameter", "fitted", "95 % interval", "spread %");
  const auto& id = r.identifiability;
  for (size_t k = 0; k < c.parameters.size(); ++k)
    s += fmt::format("  {:<36} {:>12.6g} [{:>12.6g}, {:>12.6g}] {:>12.3g}\n", c.parameters[k].name, r.fit.best_start().fitted[k],
                     id.ci95_lower[k], id.ci95_upper[k], r.spread_percent[k]);
  s += fmt::format("  identifiability (Eq. 5.3): lambda_min/lambda_max {:.3g} (relative parameters {:.3g}), M-optimality {:.3g}\n",
                   id.condition, id.condition_relative, id.m_optimality);
  return s;
}

}  // namespace ahtsim::tools
