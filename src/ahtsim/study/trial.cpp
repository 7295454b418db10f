#include "ahtsim/study/trial.h"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/arm_kinetics.h"
#include "ahtsim/shaker/arm_motion.h"
#include "ahtsim/study/sampling.h"

namespace ahtsim::study {
namespace {

double* shake_field(shaker::ShakeSinusoids& s, const std::string& name) {
  if (name == "shake.frequency_hz") return &s.frequency_hz;
  if (name == "shake.amplitude_shoulder_rad") return &s.amplitude_rad[0];
  if (name == "shake.amplitude_elbow_rad") return &s.amplitude_rad[1];
  if (name == "shake.amplitude_wrist_rad") return &s.amplitude_rad[2];
  if (name == "shake.phase_rad") return &s.phase_rad;
  return nullptr;
}

}  // namespace

std::string to_string(TrialStatus s) {
  switch (s) {
    case TrialStatus::kOk: return "ok";
    case TrialStatus::kInvalidSample: return "invalid_sample";
    case TrialStatus::kSolverFailed: return "solver_failed";
  }
  return "?";
}

PreparedStudy prepare_study(const Study& st, Model model, shaker::ShakerArm arm) {
  PreparedStudy p;
  p.study = st;
  p.model = std::move(model);
  p.arm = std::move(arm);
  p.base_shake = st.shake.value_or(p.arm.arc_shake);
  for (const auto& v : st.random) {
    Distribution d = v.distribution;
    const std::string what = st.origin + ": random variable '" + v.name + "'";
    if (!is_shake_variable(v.name)) {
      Model probe = p.model;
      try {
        set_value(probe, v.name, 1.0);
      } catch (const Error& e) {  // an unknown name: say where it came from, keep the list of parameters
        throw Error(what + " is not a parameter or field of model '" + p.model.name + "' (" + e.what() + ")");
      }
      if (std::isnan(d.mean) || std::isnan(d.sd)) {
        const Parameter* param = p.model.find_parameter(v.name);
        if (!param) throw Error(what + ": give mean and sd (it is a field, not a model parameter with a value and sd)");
        if (std::isnan(d.mean)) d.mean = param->value;
        if (std::isnan(d.sd)) {
          if (!param->standard_deviation) throw Error(what + ": give sd (the model gives none for this parameter)");
          d.sd = *param->standard_deviation;
        }
      }
    } else if (std::isnan(d.mean) || std::isnan(d.sd)) {
      throw Error(what + ": give the distribution's parameters (mean and sd)");
    }
    d.validate(what);
    p.distributions.push_back(d);
    p.field_positions.push_back(is_shake_variable(v.name) ? std::vector<int>{} : field_indices(p.model, v.name));
    int pi = -1;
    for (size_t k = 0; k < p.model.parameters.size(); ++k)
      if (p.model.parameters[k].name == v.name) pi = static_cast<int>(k);
    p.parameter_index.push_back(pi);
  }
  EngineChoice e = choose_engine(st.engine, p.model, st.solver.integrator);
  p.engine = std::move(e.engine);
  p.engine_note = e.note;
  p.protocol = Protocol::for_model(p.model, st.duration_s);
  // Studies keep peaks, not time series, unless the neck-load kinetics need the 1-kHz grid.
  p.protocol.output_step_s = st.kinetic_filter.neck_load ? 1e-3 : st.duration_s;
  return p;
}

void apply_trial_sample(const PreparedStudy& p, long index, const std::vector<double>& inputs, Model& model,
                        shaker::ShakeSinusoids& shake) {
  std::vector<std::pair<int, double>> assignments;
  for (size_t i = 0; i < p.study.random.size(); ++i) {
    if (double* f = shake_field(shake, p.study.random[i].name)) *f = inputs[i];
    for (int pos : p.field_positions[i]) assignments.emplace_back(pos, inputs[i]);
    if (p.parameter_index[i] >= 0) model.parameters[p.parameter_index[i]].value = inputs[i];
  }
  set_fields(model, assignments);
  validate(model, "trial " + std::to_string(index));
  if (!(shake.frequency_hz > 0))
    throw Error(fmt::format("trial {}: shake.frequency_hz = {} must be positive", index, shake.frequency_hz));
}

TrialResult run_trial(const PreparedStudy& p, long index, const SolverOptions& solver) {
  return run_trial_at(p, index, sample_trial(p.distributions, p.study.seed, static_cast<uint64_t>(index)), solver);
}

TrialResult run_trial_at(const PreparedStudy& p, long index, std::vector<double> inputs, const SolverOptions& solver) {
  TrialResult r;
  r.index = index;
  if (inputs.size() != p.study.random.size())
    throw Error(fmt::format("trial {}: {} inputs for {} random variables", index, inputs.size(), p.study.random.size()));
  r.inputs = std::move(inputs);
  Model model = p.model;
  shaker::ShakeSinusoids shake = p.base_shake;
  try {
    apply_trial_sample(p, index, r.inputs, model, shake);
  } catch (const Error& e) {
    r.status = TrialStatus::kInvalidSample;
    r.reason = e.what();
    return r;
  }
  const shaker::ShakerArmMotion motion(p.arm, shake);
  RunResult run;
  try {
    run = p.engine->run(model, motion, p.protocol, solver);
  } catch (const std::exception& e) {
    run.ok = false;
    run.failure = e.what();
  }
  if (!run.ok) {
    r.status = TrialStatus::kSolverFailed;
    r.reason = run.failure;
    return r;
  }
  for (const PeakQuantity& q : peak_quantities()) r.peaks[q.id] = {run.peaks[q.id].value, run.peaks[q.id].time_s};
  r.steps = run.stats.steps_taken;
  // Shaker kinetics (SPEC §5.3): the infant as one rigid load, half on each arm, impacts
  // excluded (the thesis's method), sampled at 1 kHz over the shake.
  const double strength = p.study.kinetic_filter.strength_factor;
  const shaker::KineticsSummary k =
      p.study.kinetic_filter.neck_load
          ? shaker::summarise_kinetics_with_base_load(p.arm, shake, shaker::base_rigid_load(model),
                                                      shaker::base_load_samples(run.series), strength)
          : shaker::summarise_kinetics(p.arm, shake, shaker::infant_rigid_load(model), p.study.duration_s, 1e-3, strength);
  r.peak_positive_torque_Nm = k.peak_positive_Nm;
  r.peak_negative_torque_Nm = k.peak_negative_Nm;
  r.within_strength = k.within_limits;
  return r;
}

}  // namespace ahtsim::study
