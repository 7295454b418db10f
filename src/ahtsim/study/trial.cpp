#include "ahtsim/study/trial.h"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/error.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/arm_kinetics.h"
#include "ahtsim/shaker/arm_motion.h"
#include "ahtsim/shaker/torque_drive.h"
#include "ahtsim/study/sampling.h"

namespace ahtsim::study {
namespace {

constexpr const char* kJointNames[3] = {"shoulder", "elbow", "wrist"};

int torque_joint(const std::string& name) {
  for (int j = 0; j < 3; ++j)
    if (name.find(std::string("_") + kJointNames[j] + "_") != std::string::npos) return j;
  return -1;
}

// Sets a torque-profile variable (is_torque_variable) on the drive's first harmonics.
void set_torque_variable(ArmDrive& d, const std::string& name, double value) {
  if (name == "torque.frequency_hz") {
    for (JointTorqueProfile& p : d.profile.joints)
      if (!p.harmonics.empty()) p.harmonics[0].frequency_hz = value;
    return;
  }
  TorqueHarmonic& h = d.profile.joints[torque_joint(name)].harmonics[0];
  (name.rfind("torque.amplitude_", 0) == 0 ? h.amplitude_Nm : h.phase_rad) = value;
}

// The study's torque-driven shaker: the drive at the study's strength, each joint that a
// torque variable names given a first harmonic (amplitude 0 at the profile's frequency when
// it had none). Throws ahtsim::Error naming the study file for what cannot vary.
ArmDrive prepare_arm_drive(const Study& st, const shaker::ShakerArm& arm) {
  const std::string where = st.origin + ": shaker '" + arm.name + "' is torque-driven ([torque_drive], SPEC §14.1)";
  if (st.kinetic_filter.enabled)
    throw Error(where + ": its torques are clamped to the limits × strength, so no trial needs rejecting; drop [kinetic_filter] "
                        "and give [torque_drive] strength_factor instead");
  if (st.shake) throw Error(where + ": it has no sinusoids; [shake] does not apply");
  ArmTorqueProfile profile = *arm.torque_drive;
  for (int j = 0; j < 3; ++j) {
    const auto& t = profile.joints[j].knot_time_s;
    if (!t.empty() && t.back() < st.duration_s * (1 - 1e-12))
      throw Error(fmt::format("{}: torque_drive.{}.knots_time_s ends at {:g} s but the trials shake to {:g} s ([solver] duration_s)",
                              where, kJointNames[j], t.back(), st.duration_s));
  }
  double frequency_hz = 0.0;
  for (const JointTorqueProfile& p : profile.joints)
    if (!p.harmonics.empty() && frequency_hz == 0.0) frequency_hz = p.harmonics[0].frequency_hz;
  for (const RandomVariable& v : st.random) {
    if (is_shake_variable(v.name))
      throw Error(where + ": random variable '" + v.name + "' is a shake variable; vary the torque profile (torque.*) instead");
    if (!is_torque_variable(v.name) || v.name == "torque.frequency_hz") continue;
    JointTorqueProfile& p = profile.joints[torque_joint(v.name)];
    if (!p.knot_time_s.empty())
      throw Error(where + ": random variable '" + v.name + "' needs harmonics, but that joint's profile is a knot spline");
    if (p.harmonics.empty()) {
      if (frequency_hz == 0.0)
        throw Error(where + ": random variable '" + v.name + "': the profile has no harmonic to take a frequency from");
      p.harmonics.push_back({frequency_hz, 0.0, 0.0});
    }
  }
  return shaker::make_arm_drive(arm, profile, st.torque_strength_factor.value_or(1.0));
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
  if (p.arm.torque_drive && st.engine == "spatial")
    throw Error(st.origin + ": [solver] engine = \"spatial\": shaker '" + p.arm.name + "' is torque-driven ([torque_drive], SPEC §14.1), "
                "and the coupled arm and infant run on the planar chain engine or Simbody only (use chain, simbody or auto)");
  if (p.arm.torque_drive) p.arm_drive = prepare_arm_drive(st, p.arm);
  else if (st.torque_strength_factor)
    throw Error(st.origin + ": [torque_drive] applies to a torque-driven shaker, but shaker '" + p.arm.name +
                "' has no [torque_drive] (name one such as examples/shakers/torque-harmonic-4.5mo.toml)");
  for (const auto& v : st.random) {
    Distribution d = v.distribution;
    const std::string what = st.origin + ": random variable '" + v.name + "'";
    if (is_torque_variable(v.name) && !p.arm_drive)
      throw Error(what + " varies a torque profile, but shaker '" + p.arm.name + "' has none (name a shaker file with [torque_drive])");
    const bool shaker_variable = is_shake_variable(v.name) || is_torque_variable(v.name);
    if (!shaker_variable) {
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
    p.field_positions.push_back(shaker_variable ? std::vector<int>{} : field_indices(p.model, v.name));
    int pi = -1;
    for (size_t k = 0; k < p.model.parameters.size(); ++k)
      if (p.model.parameters[k].name == v.name) pi = static_cast<int>(k);
    p.parameter_index.push_back(pi);
  }
  // An off-axis shake (fixed, or a random off-axis amplitude) moves the torso out of the plane.
  bool off_axis = p.base_shake.is_off_axis();
  for (const auto& v : p.study.random) off_axis = off_axis || is_off_axis_variable(v.name);
  p.off_axis = off_axis;
  EngineChoice e = choose_engine(st.engine, p.model, st.solver.integrator, off_axis, st.origin + ": [solver] engine =");
  p.engine = std::move(e.engine);
  p.engine_note = e.note;
  p.protocol = Protocol::for_model(p.model, st.duration_s);
  // Studies keep peaks, not time series, unless the neck-load kinetics need the 1-kHz grid.
  p.protocol.output_step_s = st.kinetic_filter.neck_load ? 1e-3 : st.duration_s;
  return p;
}

double* shake_field(shaker::ShakeSinusoids& s, const std::string& name) {
  if (name == "shake.frequency_hz") return &s.frequency_hz;
  if (name == "shake.amplitude_shoulder_rad") return &s.amplitude_rad[0];
  if (name == "shake.amplitude_elbow_rad") return &s.amplitude_rad[1];
  if (name == "shake.amplitude_wrist_rad") return &s.amplitude_rad[2];
  if (name == "shake.phase_rad") return &s.phase_rad;
  if (name == "shake.lateral_amplitude_m") return &s.lateral_amplitude_m;
  if (name == "shake.lateral_phase_rad") return &s.lateral_phase_rad;
  if (name == "shake.twist_amplitude_rad") return &s.twist_amplitude_rad;
  if (name == "shake.twist_phase_rad") return &s.twist_phase_rad;
  return nullptr;
}

void apply_trial_sample(const PreparedStudy& p, long index, const std::vector<double>& inputs, Model& model,
                        shaker::ShakeSinusoids& shake, std::optional<ArmDrive>& drive) {
  std::vector<std::pair<int, double>> assignments;
  for (size_t i = 0; i < p.study.random.size(); ++i) {
    if (double* f = shake_field(shake, p.study.random[i].name)) *f = inputs[i];
    if (is_torque_variable(p.study.random[i].name)) set_torque_variable(*drive, p.study.random[i].name, inputs[i]);
    for (int pos : p.field_positions[i]) assignments.emplace_back(pos, inputs[i]);
    if (p.parameter_index[i] >= 0) model.parameters[p.parameter_index[i]].value = inputs[i];
  }
  set_fields(model, assignments);
  validate(model, "trial " + std::to_string(index));
  if (!(shake.frequency_hz > 0))
    throw Error(fmt::format("trial {}: shake.frequency_hz = {} must be positive", index, shake.frequency_hz));
  if (drive)
    for (int j = 0; j < 3; ++j)
      for (const TorqueHarmonic& h : drive->profile.joints[j].harmonics) {
        if (!(h.frequency_hz > 0))
          throw Error(fmt::format("trial {}: torque.frequency_hz = {} must be positive", index, h.frequency_hz));
        if (!(h.amplitude_Nm >= 0))
          throw Error(fmt::format("trial {}: torque.amplitude_{}_Nm = {} must not be negative", index, kJointNames[j], h.amplitude_Nm));
      }
}

RunResult simulate_trial(const PreparedStudy& p, const Model& model, const shaker::ShakeSinusoids& shake,
                         const std::optional<ArmDrive>& drive, const Protocol& protocol, const SolverOptions& solver) {
  if (!drive) return p.engine->run(model, shaker::ShakerArmMotion(p.arm, shake), protocol, solver);
  // The torque-driven shaker (SPEC §14.1): the arm and the infant as one coupled system.
  if (p.engine->name() == "chain") return ChainEngine().run_arm_driven(model, *drive, protocol, solver);
  return SimbodyEngine().run_arm_driven(model, *drive, protocol, solver);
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
  std::optional<ArmDrive> drive = p.arm_drive;
  try {
    apply_trial_sample(p, index, r.inputs, model, shake, drive);
  } catch (const Error& e) {
    r.status = TrialStatus::kInvalidSample;
    r.reason = e.what();
    return r;
  }
  RunResult run;
  try {
    run = simulate_trial(p, model, shake, drive, p.protocol, solver);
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
  r.head_frame_peaks = run.head_frame_peaks;
  if (drive) {  // the applied torques, clamped to the limits × strength (SPEC §14.1)
    r.peak_positive_torque_Nm = run.arm_drive->peak_positive_Nm;
    r.peak_negative_torque_Nm = run.arm_drive->peak_negative_Nm;
    r.within_strength = true;
    return r;
  }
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
