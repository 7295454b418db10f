#include "ahtsim/identify/sensitivity.h"

#include <chrono>
#include <cmath>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ahtsim/error.h"
#include "ahtsim/identify/parallel.h"
#include "ahtsim/model/fields.h"

namespace ahtsim::identify {
namespace {

double current_value(Model& m, const std::string& name, const std::string& origin) {
  if (const Parameter* p = m.find_parameter(name)) return p->value;
  if (const double* f = find_field(m, name)) return *f;
  field_indices(m, name);  // throws the standard "unknown" message
  throw Error(origin + ": sensitivity: '" + name + "' is unknown");
}

SweepPoint evaluate_point(const SimulationObjective& o, const std::string& name, double step, double value) {
  SweepPoint p;
  p.step = step;
  p.value = value;
  Model m = o.base_model();
  set_value(m, name, value);
  const SimulatedChannels sim = o.simulate_model(m);
  if (!sim.ok) {
    p.ok = false;
    p.failure = sim.failure;
    return p;
  }
  std::vector<double> r;
  p.ok = o.residuals_of(sim, r);
  for (double v : r) p.objective += v * v;
  const auto& data = o.data();
  for (size_t c = 0; c < sim.channels.size(); ++c) {
    double ss = 0, peak = 0;
    for (size_t i = 0; i < sim.channels[c].size(); ++i) {
      ss += std::pow(sim.channels[c][i] - data.channels[c][i], 2);
      peak = std::max(peak, std::abs(sim.channels[c][i]));
    }
    p.rmse.push_back(std::sqrt(ss / sim.channels[c].size()));
    p.peak.push_back(peak);
  }
  return p;
}

}  // namespace

SensitivityResult run_sensitivity(const SimulationObjective& o, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const Identification& id = o.identification();
  SensitivityResult out;
  out.name = id.name;
  out.model = o.base_model().name;
  out.kind = id.sensitivity.kind;
  out.threads = resolve_threads(threads > 0 ? threads : id.fit.threads);
  for (size_t c = 0; c < id.channels.size(); ++c) {
    out.channels.push_back(id.channels[c].name);
    out.units.push_back(o.data().units[c]);
    double peak = 0;
    for (double v : o.data().channels[c]) peak = std::max(peak, std::abs(v));
    out.measured_peak.push_back(peak);
  }
  std::vector<std::string> names = id.sensitivity.parameters;
  if (names.empty())
    for (const auto& p : id.parameters) names.push_back(p.name);
  Model m = o.base_model();
  for (const std::string& n : names) {
    ParameterSweep s;
    s.name = n;
    s.nominal = current_value(m, n, id.origin);
    if (out.kind == SweepKind::kStandardScore) {
      std::optional<double> sd;
      for (const auto& fp : id.parameters)
        if (fp.name == n) sd = fp.sd;
      if (!sd)
        if (const Parameter* p = m.find_parameter(n)) sd = p->standard_deviation;
      if (!sd || !(*sd > 0))
        throw Error(id.origin + ": sensitivity: parameter '" + n + "' has no σ for a standard-score sweep (give sd in "
                    "[[parameters]], or kind = \"percent\")");
      s.sd = *sd;
    }
    for (double step : id.sensitivity.steps) {
      SweepPoint p;
      p.step = step;
      p.value = out.kind == SweepKind::kStandardScore ? s.nominal + step * s.sd : s.nominal * (1 + step / 100.0);
      s.points.push_back(p);
    }
    out.sweeps.push_back(s);
  }
  struct Job { int sweep, point; };
  std::vector<Job> jobs;
  for (size_t s = 0; s < out.sweeps.size(); ++s)
    for (size_t p = 0; p < out.sweeps[s].points.size(); ++p) jobs.push_back({static_cast<int>(s), static_cast<int>(p)});
  parallel_for(static_cast<int>(jobs.size()) + 1, out.threads, [&](int k) {
    if (k == static_cast<int>(jobs.size())) {
      out.nominal = evaluate_point(o, names.front(), 0.0, out.sweeps.front().nominal);
      return;
    }
    ParameterSweep& s = out.sweeps[jobs[k].sweep];
    SweepPoint& p = s.points[jobs[k].point];
    p = evaluate_point(o, s.name, p.step, p.value);
  });
  if (!out.nominal.ok) throw Error(id.origin + ": sensitivity: the nominal run failed: " + out.nominal.failure);
  for (auto& s : out.sweeps)
    for (auto& p : s.points)
      if (p.ok)
        for (size_t c = 0; c < p.peak.size(); ++c)
          p.peak_change_percent.push_back(out.nominal.peak[c] > 0 ? (p.peak[c] / out.nominal.peak[c] - 1) * 100 : std::nan(""));
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string format_sensitivity_json(const SensitivityResult& r) {
  using nlohmann::json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  auto arr = [&](const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(num(x));
    return a;
  };
  json j;
  j["format"] = "ahtsim-sensitivity-result/1";
  j["name"] = r.name;
  j["model"] = r.model;
  j["kind"] = r.kind == SweepKind::kStandardScore ? "standard_score" : "percent";
  j["channels"] = r.channels;
  j["units"] = r.units;
  j["measured_peak"] = arr(r.measured_peak);
  j["nominal"] = {{"objective", num(r.nominal.objective)}, {"rmse", arr(r.nominal.rmse)}, {"peak", arr(r.nominal.peak)}};
  json sweeps = json::array();
  for (const auto& s : r.sweeps) {
    json pts = json::array();
    for (const auto& p : s.points)
      pts.push_back({{"step", p.step}, {"value", p.value}, {"ok", p.ok}, {"failure", p.failure}, {"objective", num(p.objective)},
                     {"rmse", arr(p.rmse)}, {"peak", arr(p.peak)}, {"peak_change_percent", arr(p.peak_change_percent)}});
    sweeps.push_back({{"parameter", s.name}, {"nominal", s.nominal}, {"sd", num(s.sd)}, {"points", pts}});
  }
  j["sweeps"] = sweeps;
  j["threads"] = r.threads;
  j["wall_time_s"] = r.wall_time_s;
  return j.dump(2) + "\n";
}

void print_sensitivity_table(std::ostream& out, const SensitivityResult& r) {
  const bool z = r.kind == SweepKind::kStandardScore;
  out << fmt::format("sensitivity '{}': model {}, one parameter at a time ({}), {} runs on {} threads in {:.2f} s\n", r.name,
                     r.model, z ? "μ + z σ" : "μ (1 + q/100)", r.sweeps.size() * (r.sweeps.empty() ? 0 : r.sweeps[0].points.size()) + 1,
                     r.threads, r.wall_time_s);
  std::string head = fmt::format("  {:<20} {:>7} {:>12} {:>12}", "parameter", z ? "z" : "q %", "value", "F");
  for (size_t c = 0; c < r.channels.size(); ++c) head += fmt::format(" {:>11} {:>10}", "RMSE " + r.channels[c], "Δpeak %");
  out << head << "\n";
  for (const auto& s : r.sweeps)
    for (const auto& p : s.points) {
      std::string line = fmt::format("  {:<20} {:>7.3g} {:>12.6g} ", s.name, p.step, p.value);
      if (!p.ok) {
        out << line << "failed: " << p.failure << "\n";
        continue;
      }
      line += fmt::format("{:>12.6g}", p.objective);
      for (size_t c = 0; c < p.rmse.size(); ++c) line += fmt::format(" {:>11.4g} {:>10.3g}", p.rmse[c], p.peak_change_percent[c]);
      out << line << "\n";
    }
}

}  // namespace ahtsim::identify
