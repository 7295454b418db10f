#include "ahtsim/identify/identification_run.h"

#include <algorithm>
#include <cmath>

#include "ahtsim/error.h"

namespace ahtsim::identify {
namespace {

std::vector<ChannelFit> channel_fits(const SimulationObjective& o, const SimulatedChannels& first,
                                     const SimulatedChannels& final) {
  const Identification& id = o.identification();
  std::vector<ChannelFit> out;
  for (size_t c = 0; c < id.channels.size(); ++c) {
    ChannelFit f;
    f.name = id.channels[c].name;
    f.unit = o.data().units[c];
    f.first = channel_metrics(first.channels[c], o.data().channels[c]);
    f.final = channel_metrics(final.channels[c], o.data().channels[c]);
    out.push_back(f);
  }
  if (id.objective == ObjectiveKind::kAccelerationMagnitude) {
    const std::pair<int, int> samples = o.objective_samples();  // [first, last): the objective period
    auto period = [&](const std::vector<double>& v) {
      return std::vector<double>(v.begin() + samples.first, v.begin() + samples.second);
    };
    const std::vector<double> exp = period(o.measured_magnitude());
    ChannelFit f;
    f.name = "|a| (objective period)";
    f.unit = "m/s^2";
    f.first = channel_metrics(period(SimulationObjective::magnitude(first.channels)), exp);
    f.final = channel_metrics(period(SimulationObjective::magnitude(final.channels)), exp);
    out.push_back(f);
  }
  return out;
}

}  // namespace

bool reached_optimum(const FitResult& fit, const StartResult& s) {
  return s.objective <= fit.best_start().objective * (1 + kOptimumTolerance);
}

std::vector<ParameterSpread> spread_over_starts(const FitResult& fit) {
  const size_t p = fit.best_start().fitted.size();
  std::vector<ParameterSpread> out(p);
  for (size_t j = 0; j < p; ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : fit.starts) {
      if (!reached_optimum(fit, s)) continue;
      lo = std::min(lo, s.fitted[j]);
      hi = std::max(hi, s.fitted[j]);
    }
    const double best = fit.best_start().fitted[j];
    out[j] = {lo, hi, best != 0 ? (hi - lo) / std::abs(best) * 100.0 : std::nan("")};
  }
  return out;
}

IdentificationResult identify_with(const SimulationObjective& o, const FitOptions& settings, const FitProgress& progress) {
  const Identification& id = o.identification();
  std::vector<std::vector<double>> starts;
  for (int s = 0; s < id.starts(); ++s) starts.push_back(id.start(s));
  IdentificationResult r;
  r.name = id.name;
  r.origin = id.origin;
  r.model = o.base_model().name;
  r.engine_note = o.engine_note();
  r.objective = to_string(id.objective);
  r.base_motion = o.base_motion_description();
  r.resampling = o.data().resampling;
  for (const auto& p : id.parameters) r.parameters.push_back(p.name), r.lower.push_back(p.lower), r.upper.push_back(p.upper);
  r.fit = fit_least_squares(o, starts, r.lower, r.upper, settings, progress);
  r.spread = spread_over_starts(r.fit);
  for (const auto& s : r.fit.starts) r.starts_at_optimum += reached_optimum(r.fit, s) ? 1 : 0;
  r.identifiability = assess_identifiability(r.fit.jacobian, r.fit.residuals, r.fit.best_start().fitted);
  r.residual_count = o.residual_count();
  const SimulatedChannels first = o.simulate(starts[0]);
  const SimulatedChannels final = o.simulate(r.fit.best_start().fitted);
  if (!first.ok || !final.ok) throw Error(id.origin + ": re-running the first start or the optimum failed");
  r.channels = channel_fits(o, first, final);
  r.time_s = o.data().time_s;
  r.measured = o.data().channels;
  r.simulated_first = first.channels;
  r.simulated_final = final.channels;
  if (id.objective == ObjectiveKind::kMarkerDistance) {
    r.markers_first = marker_rmse_of(id.channels, first.channels, o.data().channels);
    r.markers_final = marker_rmse_of(id.channels, final.channels, o.data().channels);
  }
  if (id.objective == ObjectiveKind::kAccelerationMagnitude) {
    r.measured.push_back(o.measured_magnitude());
    r.simulated_first.push_back(SimulationObjective::magnitude(first.channels));
    r.simulated_final.push_back(SimulationObjective::magnitude(final.channels));
    r.period_frequency_hz = o.period_frequency_hz();
    r.period_start_s = r.time_s[o.objective_samples().first];
    r.period_end_s = r.time_s[o.objective_samples().second - 1];
  }
  return r;
}

}  // namespace ahtsim::identify
