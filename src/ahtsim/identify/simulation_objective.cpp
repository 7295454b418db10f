#include "ahtsim/identify/simulation_objective.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/identify/quasi_static.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/numerics/resample.h"
#include "ahtsim/numerics/time_window.h"

namespace ahtsim::identify {
namespace {

MeasuredData measured_channels(const Identification& id, TimeSeries series) {
  MeasuredData d;
  d.original_rate_hz = series.rows() >= 2 ? (series.rows() - 1) / (series.time_s.back() - series.time_s.front()) : 0.0;
  d.resampling = "none";
  if (id.resample_hz) {
    const double rate_in = uniform_sample_rate_hz(series, id.data_file);
    // Resampling above the recording's rate adds no information: the fit would weigh
    // interpolated samples as if measured, and its standard errors (SPEC §9) would shrink by
    // √(resample_hz / rate) for nothing. Refused before the fit.
    if (*id.resample_hz > rate_in * (1 + 1e-9))
      throw Error(fmt::format("{}: data.resample_hz = {:g}: above the sampling rate of {} ({:g} Hz); resampling up would fit "
                              "interpolated samples as if measured: give at most {:g} Hz, or leave resample_hz out",
                              id.origin, *id.resample_hz, id.data_file, rate_in, rate_in));
    const std::vector<double> recording_times = series.time_s;
    const ResampleDesign design = design_resampler(rate_in, *id.resample_hz);
    TimeSeries resampled = resample(series, *id.resample_hz, id.data_file);
    d.resampling = fmt::format("{:g} -> {:g} Hz, anti-aliased (Kaiser-windowed sinc, cutoff {:g} Hz, {:g} dB)",
                               rate_in, *id.resample_hz, design.cutoff_hz, design.stopband_attenuation_dB);
    series = std::move(resampled);
    d.recording_time_s = recording_times;
  }
  series = select_time_window(series, id.window_start_s, id.window_end_s, id.data_file + " (window of " + id.origin + ")");
  d.time_s = series.time_s;
  d.sample_rate_hz = series.rows() >= 2 ? (series.rows() - 1) / (series.time_s.back() - series.time_s.front()) : 0.0;
  for (const Channel& c : id.channels) {
    const int k = series.find(c.name);
    if (k < 0) throw Error(id.data_file + ": channel '" + c.name + "' missing after reading");
    if (id.objective == ObjectiveKind::kAccelerationMagnitude && series.columns[k].unit != "m/s^2")
      throw Error(id.origin + ": data.channels (" + c.name + "): the acceleration-magnitude objective (Eq. 5.2) takes "
                  "accelerometer channels only, not '" + series.columns[k].unit + "'");
    d.channels.push_back(series.columns[k].values);
    d.units.push_back(series.columns[k].unit);
  }
  if (d.time_s.size() < 3) throw Error(id.origin + ": window: fewer than 3 samples of " + id.data_file + " inside it");
  return d;
}

}  // namespace

double interpolate(const std::vector<double>& grid, const std::vector<double>& v, double t) {
  if (t <= grid.front()) return v.front();
  if (t >= grid.back()) return v.back();
  const size_t i = static_cast<size_t>(std::upper_bound(grid.begin(), grid.end(), t) - grid.begin());
  const double w = (t - grid[i - 1]) / (grid[i] - grid[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

double mean_crossing_frequency_hz(const std::vector<double>& t, const std::vector<double>& y) {
  if (y.size() < 3) return 0.0;
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  std::vector<double> ups;  // interpolated times of upward mean crossings
  for (size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < mean && y[i] >= mean) ups.push_back(t[i - 1] + (mean - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]));
  if (ups.size() < 2) return 0.0;
  return static_cast<double>(ups.size() - 1) / (ups.back() - ups.front());
}

std::vector<double> SimulationObjective::magnitude(const std::vector<std::vector<double>>& channels) {
  std::vector<double> m(channels.empty() ? 0 : channels[0].size(), 0.0);
  for (const auto& c : channels)
    for (size_t i = 0; i < m.size(); ++i) m[i] += c[i] * c[i];
  for (double& v : m) v = std::sqrt(v);
  return m;
}

std::shared_ptr<const SplineBaseMotion> measured_base_motion(const Identification& id, const TimeSeries& poses) {
  if (id.base_cutoff_hz)
    return std::make_shared<SplineBaseMotion>(SplineBaseMotion::with_cutoff(poses, *id.base_cutoff_hz, id.base_motion_file));
  return std::make_shared<SplineBaseMotion>(SplineBaseMotion::with_lambda(poses, *id.base_smoothing_lambda, id.base_motion_file));
}

int SimulationObjective::residual_count() const {
  if (id_.objective == ObjectiveKind::kAccelerationMagnitude) return objective_samples_.second - objective_samples_.first;
  return static_cast<int>(data_.time_s.size() * id_.channels.size());
}

Model SimulationObjective::model_with(const std::vector<double>& theta) const {
  Model m = model_;
  std::vector<std::pair<int, double>> assign;
  for (size_t j = 0; j < fields_.size(); ++j)
    for (int f : fields_[j]) assign.emplace_back(f, theta[j]);
  set_fields(m, assign);
  return m;
}

SimulatedChannels SimulationObjective::simulate_model(const Model& model) const {
  SimulatedChannels out;
  try {
    out.run = engine_->run(model, *drive_, protocol_, solver_);
  } catch (const Error& e) {  // e.g. a parameter value the model rejects
    out.ok = false;
    out.failure = e.what();
    return out;
  }
  if (!out.run.ok) {
    out.ok = false;
    out.failure = out.run.failure;
    return out;
  }
  const TimeSeries& s = out.run.series;
  const double t0 = t0_;
  if (id_.objective == ObjectiveKind::kMarkerDistance) {
    std::vector<double> times(data_.time_s.size());
    for (size_t i = 0; i < times.size(); ++i) times[i] = data_.time_s[i] - t0;
    out.channels = simulated_marker_channels(model, s, id_.channels, times);
    return out;
  }
  for (const Channel& c : id_.channels) {
    const int k = s.find(c.simulated);
    if (k < 0) {
      std::string names;
      for (const auto& col : s.columns) names += (names.empty() ? "" : ", ") + col.name;
      throw Error(id_.origin + ": data.channels (" + c.name + "): simulated output '" + c.simulated +
                  "' does not exist; the simulation writes: " + names);
    }
    if (data_.recording_time_s.empty()) {
      std::vector<double> v(data_.time_s.size());
      for (size_t i = 0; i < v.size(); ++i) v[i] = interpolate(s.time_s, s.columns[k].values, data_.time_s[i] - t0);
      out.channels.push_back(std::move(v));
      continue;
    }
    // The data's path: the recording's times, the same resampler, the same window.
    TimeSeries rec;
    rec.time_s = data_.recording_time_s;
    rec.columns.push_back({c.name, "", std::vector<double>(rec.time_s.size())});
    for (size_t i = 0; i < rec.time_s.size(); ++i)
      rec.columns[0].values[i] = interpolate(s.time_s, s.columns[k].values, rec.time_s[i] - t0);
    const TimeSeries resampled = select_time_window(resample(rec, *id_.resample_hz, id_.data_file), id_.window_start_s,
                                                        id_.window_end_s, id_.data_file);
    if (resampled.rows() != data_.time_s.size())
      throw Error(id_.origin + ": internal: resampled simulation has " + std::to_string(resampled.rows()) + " samples, data " +
                  std::to_string(data_.time_s.size()));
    out.channels.push_back(resampled.columns[0].values);
  }
  return out;
}

SimulatedChannels SimulationObjective::simulate(const std::vector<double>& theta) const {
  return simulate_model(model_with(theta));
}

bool SimulationObjective::evaluate(const std::vector<double>& theta, std::vector<double>& r) const {
  const SimulatedChannels sim = simulate(theta);
  return sim.ok && residuals_of(sim, r);
}

bool SimulationObjective::residuals_of(const SimulatedChannels& sim, std::vector<double>& r) const {
  r.resize(residual_count());
  if (id_.objective == ObjectiveKind::kAccelerationMagnitude) {
    const std::vector<double> a = magnitude(sim.channels);
    const auto [b, e] = objective_samples_;
    const double scale = 1.0 / std::sqrt(static_cast<double>(e - b));
    for (int i = b; i < e; ++i) r[i - b] = (a[i] - measured_magnitude_[i]) * scale;
  } else {
    size_t k = 0;
    for (size_t c = 0; c < id_.channels.size(); ++c)
      for (size_t i = 0; i < data_.time_s.size(); ++i)
        r[k++] = (sim.channels[c][i] - data_.channels[c][i]) / id_.channels[c].sigma;
  }
  for (double v : r)
    if (!std::isfinite(v)) return false;
  return true;
}

SimulationObjective prepare_objective(const Identification& id, const IdentificationInputs& inputs) {
  SimulationObjective o;
  o.id_ = id;
  o.model_ = inputs.model;
  for (const auto& [name, value] : id.sets) {
    try {
      set_value(o.model_, name, value);
    } catch (const Error& e) {
      throw Error(id.origin + ": set." + name + ": " + e.what());
    }
  }
  for (size_t j = 0; j < id.parameters.size(); ++j) {
    try {
      o.fields_.push_back(field_indices(o.model_, id.parameters[j].name));
    } catch (const Error& e) {
      throw Error(id.origin + ": parameters[" + std::to_string(j) + "] (" + id.parameters[j].name + "): " + e.what());
    }
  }
  if (id.objective == ObjectiveKind::kMarkerDistance) add_fixture_markers(id, o.model_);
  if (!id.base_motion_file.empty() || id.objective != ObjectiveKind::kMarkerDistance) {
    o.base_ = measured_base_motion(id, inputs.base_poses);
    o.drive_ = o.base_;
    o.t0_ = o.base_->start_time_s();
    o.base_description_ = o.base_->describe();
  } else {  // Eq. 4.8 with the torso fixed: t = 0 at the load's first sample
    const auto& p = id.quasi_static.fixed_base_pose;
    o.drive_ = std::make_shared<FixedBaseMotion>(PlanarPose{p[0], p[1], p[2]});
    if (inputs.head_load.rows() < 1) throw Error(id.quasi_static.load_file + ": no samples");
    o.t0_ = inputs.head_load.time_s.front();
    o.base_description_ = fmt::format("torso fixed at x = {:g} m, y = {:g} m, pitch = {:g} rad", p[0], p[1], p[2]);
  }
  if (id.objective == ObjectiveKind::kMarkerDistance) {
    o.data_ = marker_data(id, inputs.markers);
    o.head_load_ = measured_head_load(id, inputs.head_load, o.t0_);
    o.base_description_ += "; " + o.head_load_->describe();
  } else {
    o.data_ = measured_channels(id, inputs.recording);
  }
  const double t0 = o.t0_;
  if (id.window_start_s < t0)
    throw Error(id.origin + ": window.start_s = " + std::to_string(id.window_start_s) +
                " lies before the simulation's start (" + std::to_string(t0) + " s: the base motion's or the load's first sample)");
  EngineChoice choice = choose_engine(id.engine, o.model_, IntegratorKind::kCpodes, id.origin + ": [solver] engine =");
  o.engine_ = std::move(choice.engine);
  o.engine_note_ = choice.note;
  o.solver_.accuracy = id.accuracy;
  o.solver_.validate();
  o.protocol_.settle_duration_s = o.model_.initial_state.settle_duration_s;
  // Beyond the window by the resampler's half-length (plus a step), so that resampling the
  // simulated channels sees simulated values on both sides of every window sample.
  const double tail_s = id.resample_hz ? design_resampler(o.data_.original_rate_hz, *id.resample_hz).half_length_s : 0.0;
  o.protocol_.duration_s = id.window_end_s - t0 + tail_s + id.output_step_s;
  o.protocol_.output_step_s = id.output_step_s;
  o.protocol_.window_start_s = 0.0;
  o.protocol_.window_end_s = o.protocol_.duration_s;
  o.protocol_.head_load = o.head_load_;
  o.protocol_.validate();
  o.objective_samples_ = {0, static_cast<int>(o.data_.time_s.size())};
  if (id.objective == ObjectiveKind::kAccelerationMagnitude) {
    o.measured_magnitude_ = SimulationObjective::magnitude(o.data_.channels);
    double f = id.shake_frequency_hz.value_or(0.0);
    if (f <= 0) {
      std::vector<double> x(o.data_.time_s.size());
      for (size_t i = 0; i < x.size(); ++i) x[i] = o.drive_->at(o.data_.time_s[i] - t0).position.x_m;
      f = mean_crossing_frequency_hz(o.data_.time_s, x);
      if (f <= 0)
        throw Error(id.origin + ": objective: cannot find the shaking period from the base motion (it does not "
                    "oscillate in the window); give objective.shake_frequency_hz");
    }
    o.period_frequency_hz_ = f;
    const auto& a = o.measured_magnitude_;
    const size_t peak = static_cast<size_t>(std::max_element(a.begin(), a.end()) - a.begin());
    const double tp = o.data_.time_s[peak], half = 0.5 / f;
    const auto& t = o.data_.time_s;
    const int b = static_cast<int>(std::lower_bound(t.begin(), t.end(), tp - half) - t.begin());
    const int e = static_cast<int>(std::upper_bound(t.begin(), t.end(), tp + half) - t.begin());
    o.objective_samples_ = {b, e};
    if (e - b < 3) throw Error(id.origin + ": objective: the largest-acceleration period holds fewer than 3 samples");
  }
  // One simulation at the first start: checks the simulated column names now.
  const SimulatedChannels first = o.simulate(id.start(0));
  if (!first.ok) throw Error(id.origin + ": the simulation at the first start failed: " + first.failure);
  return o;
}

}  // namespace ahtsim::identify
