#include "ahtsim/io/identification_result_file.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ahtsim/io/csv_file.h"

namespace ahtsim::io {

using identify::ChannelMetrics;
using identify::Identifiability;
using identify::IdentificationResult;

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }  // JSON has no inf/NaN

json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

json metrics(const ChannelMetrics& m) {
  return {{"rmse", number(m.rmse)}, {"nrmse_percent", number(m.nrmse_percent)},
          {"peak_difference_percent", number(m.peak_difference_percent)}};
}

std::vector<std::string> curve_names(const IdentificationResult& r) {
  std::vector<std::string> names;
  for (const auto& c : r.channels) names.push_back(c.name);
  if (names.size() > r.measured.size()) names.back() = "|a|";  // the magnitude curve covers every sample
  return names;
}

}  // namespace

std::string format_result_json(const IdentificationResult& r) {
  json j;
  j["format"] = "ahtsim-identify-result/1";
  j["name"] = r.name;
  j["identification_file"] = r.origin;
  j["model"] = r.model;
  j["engine"] = r.engine_note;
  j["objective"] = r.objective;
  j["base_motion"] = r.base_motion;
  j["data_resampling"] = r.resampling;
  if (r.period_frequency_hz > 0)
    j["objective_period"] = {{"frequency_hz", r.period_frequency_hz}, {"start_s", r.period_start_s}, {"end_s", r.period_end_s}};
  j["residuals"] = r.residual_count;
  j["threads"] = r.fit.threads;
  j["wall_time_s"] = r.fit.wall_time_s;
  const auto& best = r.fit.best_start();
  const Identifiability& id = r.identifiability;
  json params = json::array();
  for (size_t k = 0; k < r.parameters.size(); ++k)
    params.push_back({{"name", r.parameters[k]}, {"lower", r.lower[k]}, {"upper", r.upper[k]},
                      {"fitted", best.fitted[k]}, {"standard_error", number(id.standard_errors[k])},
                      {"ci95", numbers({id.ci95_lower[k], id.ci95_upper[k]})},
                      {"over_starts", {{"min", r.spread[k].min}, {"max", r.spread[k].max},
                                       {"spread_percent", number(r.spread[k].spread_percent)}}}});
  j["parameters"] = params;
  json starts = json::array();
  for (const auto& s : r.fit.starts)
    starts.push_back({{"start", s.start}, {"fitted", s.fitted}, {"initial_objective", number(s.initial_objective)},
                      {"objective", number(s.objective)}, {"iterations", s.iterations}, {"simulations", s.evaluations},
                      {"converged", s.converged}, {"termination", s.termination}, {"wall_time_s", s.wall_time_s}});
  j["starts"] = starts;
  j["best_start"] = r.fit.best;
  j["starts_at_optimum"] = r.starts_at_optimum;  // F within 1 % of the best; the spread is over these
  j["objective_value"] = best.objective;
  json ch = json::array();
  for (const auto& c : r.channels)
    ch.push_back({{"name", c.name}, {"unit", c.unit}, {"first_start", metrics(c.first)}, {"optimum", metrics(c.final)}});
  j["channels"] = ch;
  if (!r.markers_final.markers.empty()) {
    json per = json::array();
    for (size_t k = 0; k < r.markers_final.markers.size(); ++k)
      per.push_back({{"marker", r.markers_final.markers[k]}, {"first_start_m", number(r.markers_first.rmse_m[k])},
                     {"optimum_m", number(r.markers_final.rmse_m[k])}});
    j["marker_rmse"] = {{"equation", "Eq. 4.9: RMSE = sqrt(F / (M n)), F = sum over frames and markers of d^2; per marker sqrt(sum_t d^2 / n)"},
                        {"markers", r.markers_final.markers.size()},
                        {"total_first_start_m", number(r.markers_first.total_m)},
                        {"total_optimum_m", number(r.markers_final.total_m)},
                        {"per_marker", per}};
  }
  json corr = json::array();
  for (long a = 0; a < id.correlation.rows(); ++a) {
    std::vector<double> row(id.correlation.cols());
    for (long b = 0; b < id.correlation.cols(); ++b) row[b] = id.correlation(a, b);
    corr.push_back(numbers(row));
  }
  j["identifiability"] = {{"hessian", "H = 2 J^T J at the optimum (Eq. 5.3)"},
                          {"d_optimality", number(id.d_optimality)},
                          {"condition_lambda_min_over_max", number(id.condition)},
                          {"m_optimality", number(id.m_optimality)},
                          {"d_optimality_relative_parameters", number(id.d_optimality_relative)},
                          {"condition_relative_parameters", number(id.condition_relative)},
                          {"eigenvalues", numbers(id.eigenvalues)},
                          {"residual_variance", number(id.residual_variance)},
                          {"correlation", corr},
                          {"ci_method", "linearised least squares: C = s^2 (J^T J)^-1, s^2 = F/(m-p), 95 % = ±1.96 sqrt(C_jj)"}};
  return j.dump(2) + "\n";
}

void print_result_table(std::ostream& out, const IdentificationResult& r) {
  const auto& best = r.fit.best_start();
  const Identifiability& id = r.identifiability;
  out << fmt::format("identification '{}': model {}, {}\n  {}\n  base motion: {}\n  data resampling: {}\n", r.name, r.model,
                     r.objective, r.engine_note, r.base_motion, r.resampling);
  if (r.period_frequency_hz > 0)
    out << fmt::format("  objective period: f = {:.3f} Hz, t = [{:.3f}, {:.3f}] s\n", r.period_frequency_hz, r.period_start_s,
                       r.period_end_s);
  out << fmt::format("  {} residuals, {} starts on {} threads, {:.2f} s; best start {} with F = {:.6g}; {} of {} starts reached it "
                     "(F within 1 %: the spread is over these)\n\n",
                     r.residual_count, r.fit.starts.size(), r.fit.threads, r.fit.wall_time_s, r.fit.best + 1, best.objective,
                     r.starts_at_optimum, r.fit.starts.size());
  out << fmt::format("  {:<22} {:>13} {:>13} {:>27} {:>11}   bounds\n", "parameter", "fitted", "std. error", "95 % CI",
                     "spread %");
  for (size_t k = 0; k < r.parameters.size(); ++k)
    out << fmt::format("  {:<22} {:>13.6g} {:>13.3g} [{:>12.6g}, {:>12.6g}] {:>11.3g}   [{:g}, {:g}]\n", r.parameters[k],
                       best.fitted[k], id.standard_errors[k], id.ci95_lower[k], id.ci95_upper[k], r.spread[k].spread_percent,
                       r.lower[k], r.upper[k]);
  out << "\n  starts:\n";
  for (size_t s = 0; s < r.fit.starts.size(); ++s) {
    const auto& st = r.fit.starts[s];
    std::string a, b;
    for (double v : st.start) a += fmt::format("{:.4g} ", v);
    for (double v : st.fitted) b += fmt::format("{:.6g} ", v);
    out << fmt::format("    {:>2}: from {}-> {}F {:.6g} → {:.6g}, {} iterations, {} simulations, {}\n", s + 1, a, b,
                       st.initial_objective, st.objective, st.iterations, st.evaluations, st.converged ? "converged" : st.termination);
  }
  out << fmt::format("\n  {:<24} {:>9} {:>12} {:>10} {:>12}   {:>12} {:>10} {:>12}\n", "channel (first → optimum)", "unit",
                     "RMSE", "NRMSE %", "peak diff %", "RMSE", "NRMSE %", "peak diff %");
  for (const auto& c : r.channels)
    out << fmt::format("  {:<24} {:>9} {:>12.4g} {:>10.3g} {:>12.3g}   {:>12.4g} {:>10.3g} {:>12.3g}\n", c.name, c.unit,
                       c.first.rmse, c.first.nrmse_percent, c.first.peak_difference_percent, c.final.rmse, c.final.nrmse_percent,
                       c.final.peak_difference_percent);
  if (!r.markers_final.markers.empty()) {
    out << fmt::format("\n  marker RMSE (Eq. 4.9, {} markers): first start {:.4g} mm → optimum {:.4g} mm\n", r.markers_final.markers.size(),
                       1e3 * r.markers_first.total_m, 1e3 * r.markers_final.total_m);
    for (size_t k = 0; k < r.markers_final.markers.size(); ++k)
      out << fmt::format("    {:<22} {:>10.4g} mm → {:>10.4g} mm\n", r.markers_final.markers[k], 1e3 * r.markers_first.rmse_m[k],
                         1e3 * r.markers_final.rmse_m[k]);
  }
  out << fmt::format("\n  identifiability at the optimum (Eq. 5.3, H = 2 JᵀJ): D-optimality det H = {:.4g}, λmin/λmax = {:.4g}, "
                     "M-optimality = {:.4g}\n    relative parameters θ/θ̂: det H = {:.4g}, λmin/λmax = {:.4g}; residual variance s² = {:.4g}\n",
                     id.d_optimality, id.condition, id.m_optimality, id.d_optimality_relative, id.condition_relative,
                     id.residual_variance);
  out << "  parameter correlation:\n";
  for (long a = 0; a < id.correlation.rows(); ++a) {
    out << fmt::format("    {:<22}", r.parameters[a]);
    for (long b = 0; b < id.correlation.cols(); ++b) out << fmt::format(" {:>8.4f}", id.correlation(a, b));
    out << "\n";
  }
}

std::string format_channels_csv(const IdentificationResult& r) {
  TimeSeries s;
  s.time_s = r.time_s;
  const std::vector<std::string> names = curve_names(r);
  for (size_t c = 0; c < r.measured.size(); ++c) {
    const std::string n = names[c] == "|a|" ? "accel_magnitude" : names[c];
    const std::string unit = c < r.channels.size() ? r.channels[c].unit : "m/s^2";
    s.columns.push_back({n + "_measured", unit, r.measured[c]});
    s.columns.push_back({n + "_first", unit, r.simulated_first[c]});
    s.columns.push_back({n + "_fitted", unit, r.simulated_final[c]});
  }
  return io::format_csv(s);
}

}  // namespace ahtsim::io
