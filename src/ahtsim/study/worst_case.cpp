#include "ahtsim/study/worst_case.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/error.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/arm_kinetics.h"
#include "ahtsim/shaker/arm_motion.h"
#include "ahtsim/shaker/torque_drive.h"
#include "ahtsim/study/trial.h"

namespace ahtsim::study {
namespace {

constexpr const char* kShakeVariables[] = {"shake.frequency_hz", "shake.amplitude_shoulder_rad", "shake.amplitude_elbow_rad",
                                           "shake.amplitude_wrist_rad", "shake.phase_rad"};

// (b)'s profile before x: at the shared frequency, one harmonic of zero amplitude per joint
// or a cycle of zero knots (variables not searched keep these values).
struct TorqueSearchProfile {
  double frequency_hz = 2.0;
  std::array<double, 3> amplitude_Nm{0, 0, 0}, phase_rad{0, 0, 0};
  std::array<std::vector<double>, 3> knot_Nm;  ///< per joint, one cycle (spline searches)
};

// Joint j and knot k of `torque.knot_<joint>_<k>_Nm` (k any whole number), or nullopt.
std::optional<std::pair<int, int>> knot_of(const std::string& name) {
  const std::string prefix = "torque.knot_", suffix = "_Nm";
  if (name.rfind(prefix, 0) != 0 || name.size() <= prefix.size() + suffix.size() ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const std::string mid = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());  // <joint>_<k>
  for (int j = 0; j < 3; ++j) {
    const std::string joint = std::string(kShakerJoints[j]) + "_";
    if (mid.rfind(joint, 0) != 0) continue;
    const std::string digits = mid.substr(joint.size());
    if (digits.empty() || digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::make_pair(j, std::stoi(digits));
  }
  return std::nullopt;
}

// Joint j of `torque.knots_<joint>_Nm` (every knot of the joint, expanded by prepare), or −1.
int knots_joint_of(const std::string& name) {
  for (int j = 0; j < 3; ++j)
    if (name == fmt::format("torque.knots_{}_Nm", kShakerJoints[j])) return j;
  return -1;
}

bool is_harmonic_variable(const std::string& name) {
  for (int j = 0; j < 3; ++j)
    if (name == fmt::format("torque.amplitude_{}_Nm", kShakerJoints[j]) || name == fmt::format("torque.phase_{}_rad", kShakerJoints[j]))
      return true;
  return false;
}

// Sets variable `name` of the profile; false if it is not one of its variables.
bool set_torque_variable(TorqueSearchProfile& t, const std::string& name, double value) {
  if (name == "torque.frequency_hz") return t.frequency_hz = value, true;
  for (int j = 0; j < 3; ++j) {
    if (name == fmt::format("torque.amplitude_{}_Nm", kShakerJoints[j])) return t.amplitude_Nm[j] = value, true;
    if (name == fmt::format("torque.phase_{}_rad", kShakerJoints[j])) return t.phase_rad[j] = value, true;
  }
  if (auto jk = knot_of(name)) {
    auto& knots = t.knot_Nm[jk->first];
    if (jk->second >= static_cast<int>(knots.size())) return false;
    knots[jk->second] = value;
    return true;
  }
  return false;
}

TorqueSearchProfile torque_search_profile_of(const PreparedWorstCase& p, const std::vector<double>& x) {
  TorqueSearchProfile t;
  for (auto& k : t.knot_Nm) k.assign(p.worst_case.knots_per_cycle, 0.0);
  for (size_t i = 0; i < p.space.names.size(); ++i) set_torque_variable(t, p.space.names[i], x[i]);
  return t;
}

}  // namespace

std::string to_string(WorstCaseObjective o) {
  switch (o) {
    case WorstCaseObjective::kPeakAngularVelocity: return "peak_angular_velocity_rad_per_s";
    case WorstCaseObjective::kPeakAngularAcceleration: return "peak_angular_acceleration_rad_per_s2";
    case WorstCaseObjective::kConcussionMargin: return "concussion_margin";
    case WorstCaseObjective::kSdhMargin: return "sdh_margin";
  }
  return "?";
}

std::optional<WorstCaseObjective> objective_from_string(const std::string& name) {
  for (auto o : {WorstCaseObjective::kPeakAngularVelocity, WorstCaseObjective::kPeakAngularAcceleration,
                 WorstCaseObjective::kConcussionMargin, WorstCaseObjective::kSdhMargin})
    if (to_string(o) == name) return o;
  return std::nullopt;
}

bool is_worst_case_shake_variable(const std::string& name) {
  return std::find(std::begin(kShakeVariables), std::end(kShakeVariables), name) != std::end(kShakeVariables);
}

bool is_worst_case_torque_variable(const std::string& name) {
  return name == "torque.frequency_hz" || is_harmonic_variable(name) || knot_of(name) || knots_joint_of(name) >= 0;
}

std::vector<double> spline_knot_times(double frequency_hz, int knots_per_cycle, double duration_s) {
  const double step_s = 1.0 / (knots_per_cycle * frequency_hz);
  std::vector<double> t;
  for (long k = 0;; ++k) {
    t.push_back(static_cast<double>(k) * step_s);
    if (t.back() >= duration_s) break;
  }
  t.push_back(static_cast<double>(t.size()) * step_s);
  return t;
}

double worst_case_objective(WorstCaseObjective o, double omega, double alpha, const injury::InjuryThresholds& thr) {
  switch (o) {
    case WorstCaseObjective::kPeakAngularVelocity: return omega;
    case WorstCaseObjective::kPeakAngularAcceleration: return alpha;
    case WorstCaseObjective::kConcussionMargin:
      return std::min(alpha / thr.concussion_alpha_rad_per_s2, omega / thr.concussion_omega_rad_per_s) - 1.0;
    case WorstCaseObjective::kSdhMargin:
      return std::min(alpha / thr.sdh_alpha_rad_per_s2, omega / thr.sdh_omega_rad_per_s) - 1.0;
  }
  return 0.0;
}

PreparedWorstCase prepare_worst_case(const WorstCase& wc, Model model, shaker::ShakerArm arm) {
  PreparedWorstCase p;
  p.worst_case = wc;
  p.model = std::move(model);
  p.arm = std::move(arm);
  const bool torque = wc.kind == WorstCaseKind::kTorqueDriven;
  const bool spline = torque && wc.torque_profile == TorqueProfileKind::kSpline;
  if (spline && !(wc.knots_per_cycle >= 2))
    throw Error(fmt::format("{}: a spline torque profile needs knots_per_cycle ≥ 2, not {}", wc.origin, wc.knots_per_cycle));
  // `torque.knots_<joint>_Nm` stands for every knot of the joint, with the same bounds.
  std::vector<WorstCaseVariable> variables;
  for (const WorstCaseVariable& v : wc.variables) {
    const int j = knots_joint_of(v.name);
    if (j < 0 || !spline) {
      variables.push_back(v);
      continue;
    }
    for (int k = 0; k < wc.knots_per_cycle; ++k) {
      WorstCaseVariable knot = v;
      knot.name = fmt::format("torque.knot_{}_{}_Nm", kShakerJoints[j], k);
      variables.push_back(knot);
    }
  }
  for (const WorstCaseVariable& v : variables) {
    const std::string what = wc.origin + ": variable '" + v.name + "'";
    double lower = v.lower, upper = v.upper;
    std::vector<int> positions;
    int pi = -1;
    if (is_worst_case_shake_variable(v.name)) {
      if (torque) throw Error(what + " is a prescribed-shake variable; a torque-driven search takes torque.* variables");
      if (v.sigmas) throw Error(what + ": sigmas applies to model parameters only; give lower and upper");
    } else if (is_worst_case_torque_variable(v.name)) {
      if (!torque) throw Error(what + " is a torque-driven variable; a prescribed search takes shake.* variables");
      if (v.sigmas) throw Error(what + ": sigmas applies to model parameters only; give lower and upper");
      if (!spline && v.name != "torque.frequency_hz" && !is_harmonic_variable(v.name))
        throw Error(what + " is a spline knot; a harmonic profile ([torque] profile = \"harmonic\") takes torque.amplitude_<joint>_Nm "
                           "and torque.phase_<joint>_rad");
      if (spline && is_harmonic_variable(v.name))
        throw Error(what + " is a harmonic's; a spline profile takes torque.knot_<joint>_<k>_Nm or torque.knots_<joint>_Nm");
      if (auto jk = knot_of(v.name); jk && jk->second >= wc.knots_per_cycle)
        throw Error(fmt::format("{}: knot {} does not exist with knots_per_cycle = {} (knots 0 … {})", what, jk->second,
                                wc.knots_per_cycle, wc.knots_per_cycle - 1));
    } else {
      const Parameter* param = p.model.find_parameter(v.name);
      if (!param)
        throw Error(what + " is not a shake." + std::string(torque ? "/torque." : "") + " variable or a parameter of model '" +
                    p.model.name + "'");
      if (!v.sigmas) throw Error(what + ": a model parameter's bounds are value ± sigmas × sd; give sigmas");
      if (!param->standard_deviation)
        throw Error(what + ": model '" + p.model.name + "' gives no sd for this parameter, so ±kσ has no meaning");
      lower = param->value - *v.sigmas * *param->standard_deviation;
      upper = param->value + *v.sigmas * *param->standard_deviation;
      positions = field_indices(p.model, v.name);
      for (size_t k = 0; k < p.model.parameters.size(); ++k)
        if (p.model.parameters[k].name == v.name) pi = static_cast<int>(k);
    }
    p.space.names.push_back(v.name);
    p.space.lower.push_back(lower);
    p.space.upper.push_back(upper);
    p.field_positions.push_back(positions);
    p.parameter_index.push_back(pi);
  }
  p.space.validate(wc.origin);
  wc.optimiser.validate(wc.origin + ": [optimiser]");
  if (wc.first_start_static) {
    // The static pose: no torque on top of the static one, the gentlest profile (a spline's
    // lower corner, every knot at its lower bound, is a violent shake). The open-loop arm may
    // still drift off it past its ranges (docs/worst-case.md), so it need not be feasible.
    std::vector<double>& x0 = p.worst_case.optimiser.first_start_x;
    x0 = p.space.lower;
    for (size_t i = 0; i < x0.size(); ++i) {
      const std::string& n = p.space.names[i];
      const bool zeroed = n.rfind("torque.amplitude_", 0) == 0 || n.rfind("torque.knot_", 0) == 0;
      if (zeroed && !(p.space.lower[i] <= 0.0 && p.space.upper[i] >= 0.0))
        throw Error(fmt::format("{}: first_start = \"static\" starts variable '{}' at 0, outside its bounds {} … {}", wc.origin, n,
                                p.space.lower[i], p.space.upper[i]));
      if (zeroed) x0[i] = 0.0;
      if (p.parameter_index[i] >= 0) x0[i] = p.model.parameters[p.parameter_index[i]].value;
    }
  }
  if (torque) {
    if (wc.engine == "spatial")
      throw Error(wc.origin + ": [solver] engine = \"spatial\": a torque-driven search (SPEC §14.1) runs the coupled arm and infant, "
                  "on the planar chain engine or Simbody only (use chain, simbody or auto)");
    bool has_frequency = false;
    for (const auto& n : p.space.names) has_frequency = has_frequency || n == "torque.frequency_hz";
    if (!has_frequency) throw Error(wc.origin + ": a torque-driven search needs the variable torque.frequency_hz");
    for (size_t i = 0; i < p.space.names.size(); ++i)
      if (p.space.names[i] == "torque.frequency_hz" && !(p.space.lower[i] > 0))
        throw Error(wc.origin + ": variable 'torque.frequency_hz': lower must be positive");
    shaker::make_arm_drive(p.arm, {}, wc.strength_factor);  // checks the arm has what (b) needs
    if (wc.range_constraint)
      for (int j = 0; j < 3; ++j)
        if (!(range_tolerance_rad(p, j) > 0))
          throw Error(fmt::format("{}: the range-of-motion constraint needs a positive tolerance; shaker '{}' gives {} a transition "
                                  "width of {} rad: give [torque] range_tolerance_rad",
                                  wc.origin, p.arm.name, kShakerJoints[j], (*p.arm.ranges)[j].transition_rad));
    // The chain engine takes the coupled arm + infant (3 + 8 coordinates) 26× cheaper than
    // Simbody; auto picks it when the model is a planar chain. Its agreement with Simbody
    // depends on accuracy and duration (the open-loop arm is unstable): docs/worst-case.md.
    EngineChoice e = choose_engine(wc.engine, p.model, wc.solver.integrator, wc.origin + ": [solver] engine =");
    p.engine = std::move(e.engine);
    p.engine_note = e.note + "; torque-driven (SPEC §14.1): the coupled arm and infant";
  } else {
    for (size_t i = 0; i < p.space.names.size(); ++i)
      if (p.space.names[i] == "shake.frequency_hz" && !(p.space.lower[i] > 0))
        throw Error(wc.origin + ": variable 'shake.frequency_hz': lower must be positive");
    EngineChoice e = choose_engine(wc.engine, p.model, wc.solver.integrator, wc.origin + ": [solver] engine =");
    p.engine = std::move(e.engine);
    p.engine_note = e.note;
  }
  p.protocol = Protocol::for_model(p.model, wc.duration_s);
  // Peaks only, unless the neck-load kinetics or the range-of-motion constraint (the arm's
  // angles) need the 1-kHz grid.
  p.protocol.output_step_s = (!torque && wc.neck_load) || (torque && wc.range_constraint) ? 1e-3 : wc.duration_s;
  const std::optional<double> brain = wc.brain_mass_kg ? wc.brain_mass_kg : injury::brain_mass_for_age(wc.age);
  if (!brain) throw Error(wc.origin + ": age \"" + wc.age + "\" is not newborn, 4.5mo or 12mo; give one, or brain_mass_kg");
  p.thresholds = injury::scale_thresholds(*brain);
  return p;
}

shaker::ShakeSinusoids shake_of(const PreparedWorstCase& p, const std::vector<double>& x) {
  shaker::ShakeSinusoids s = p.arm.arc_shake;
  for (size_t i = 0; i < p.space.names.size(); ++i)
    if (double* f = shake_field(s, p.space.names[i])) *f = x[i];
  return s;
}

double range_tolerance_rad(const PreparedWorstCase& p, int joint) {
  if (p.worst_case.range_tolerance_rad) return *p.worst_case.range_tolerance_rad;
  if (!p.arm.ranges) return 0.0;
  const ArmRange& r = (*p.arm.ranges)[joint];
  return p.worst_case.range_tolerance_passive_margin && r.passive_margin_rad ? *r.passive_margin_rad : r.transition_rad;
}

std::string range_tolerance_source(const PreparedWorstCase& p, int joint) {
  if (p.worst_case.range_tolerance_rad) return "worst-case file";
  if (p.worst_case.range_tolerance_passive_margin && p.arm.ranges && (*p.arm.ranges)[joint].passive_margin_rad)
    return "passive margin (shaker file)";
  return "transition width (shaker file)";
}

ArmTorqueProfile torque_profile_of(const PreparedWorstCase& p, const std::vector<double>& x) {
  const TorqueSearchProfile t = torque_search_profile_of(p, x);
  const WorstCase& wc = p.worst_case;
  ArmTorqueProfile profile;
  profile.ramp_s = wc.torque_ramp_s;
  profile.add_static_torque = true;
  if (wc.torque_profile == TorqueProfileKind::kSpline) {
    profile.source = fmt::format("worst-case search {} (a cubic spline of {} knots per cycle per joint, SPEC §14.1)", wc.origin,
                                 wc.knots_per_cycle);
    const std::vector<double> times = spline_knot_times(t.frequency_hz, wc.knots_per_cycle, wc.duration_s);
    for (int j = 0; j < 3; ++j) {
      profile.joints[j].knot_time_s = times;
      for (size_t k = 0; k < times.size(); ++k) profile.joints[j].knot_torque_Nm.push_back(t.knot_Nm[j][k % wc.knots_per_cycle]);
    }
  } else {
    profile.source = "worst-case search " + wc.origin + " (one harmonic per joint, SPEC §14.1)";
    for (int j = 0; j < 3; ++j) profile.joints[j].harmonics = {{t.frequency_hz, t.amplitude_Nm[j], t.phase_rad[j]}};
  }
  return profile;
}

std::vector<std::pair<std::string, double>> parameter_values_of(const PreparedWorstCase& p, const std::vector<double>& x) {
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < p.space.names.size(); ++i)
    if (p.parameter_index[i] >= 0) out.emplace_back(p.space.names[i], x[i]);
  return out;
}

WorstCaseEvaluation evaluate_worst_case(const PreparedWorstCase& p, const std::vector<double>& x) {
  return evaluate_worst_case_on(p, x, *p.engine, p.worst_case.solver);
}

WorstCaseEvaluation evaluate_worst_case_on(const PreparedWorstCase& p, const std::vector<double>& x, const Engine& engine,
                                           const SolverOptions& solver, RunResult* run_out) {
  WorstCaseEvaluation r;
  const WorstCase& wc = p.worst_case;
  Model model = p.model;
  try {
    if (x.size() != p.space.names.size())
      throw Error(fmt::format("worst case: {} values for {} variables", x.size(), p.space.names.size()));
    std::vector<std::pair<int, double>> assignments;
    for (size_t i = 0; i < x.size(); ++i) {
      for (int pos : p.field_positions[i]) assignments.emplace_back(pos, x[i]);
      if (p.parameter_index[i] >= 0) model.parameters[p.parameter_index[i]].value = x[i];
    }
    set_fields(model, assignments);
    validate(model, "worst-case evaluation");
  } catch (const Error& e) {
    r.ok = false;
    r.reason = e.what();
    return r;
  }
  RunResult run;
  const bool torque = wc.kind == WorstCaseKind::kTorqueDriven;
  const shaker::ShakeSinusoids shake = shake_of(p, x);
  std::optional<ArmDrive> drive;
  try {
    if (torque) {
      drive = shaker::make_arm_drive(p.arm, torque_profile_of(p, x), wc.strength_factor);
      run = engine.name() == "chain" ? ChainEngine().run_arm_driven(model, *drive, p.protocol, solver)
                                     : SimbodyEngine().run_arm_driven(model, *drive, p.protocol, solver);
    } else {
      run = engine.run(model, shaker::ShakerArmMotion(p.arm, shake), p.protocol, solver);
    }
  } catch (const std::exception& e) {
    run.ok = false;
    run.failure = e.what();
  }
  if (run_out) *run_out = run;
  if (!run.ok) {
    r.ok = false;
    r.reason = run.failure;
    return r;
  }
  r.peak_angular_velocity_rad_per_s = run.peaks[PeakId::kAngularVelocity].value;
  r.peak_angular_acceleration_rad_per_s2 = run.peaks[PeakId::kAngularAcceleration].value;
  r.steps = run.stats.steps_taken;
  r.objective = worst_case_objective(wc.objective, r.peak_angular_velocity_rad_per_s, r.peak_angular_acceleration_rad_per_s2,
                                     p.thresholds);
  if (torque) {
    // The demanded torque τ^static + r(t) P_j(t) (SPEC §14.1); the engine clamps the applied
    // torque to the limits, the constraint keeps the demand itself within them (so no clamp
    // acts on the worst case). A harmonic with 0 ≤ r ≤ 1 spans τ^static ± |A|; a spline,
    // which may overshoot its knots, is sampled every millisecond of the run.
    const ArmDriveOutcome& a = *run.arm_drive;
    std::array<double, 3> high = a.static_torque_Nm, low = a.static_torque_Nm;
    if (wc.torque_profile == TorqueProfileKind::kSpline) {
      const ArmTorqueEvaluator demand(drive->profile);
      const long samples = static_cast<long>(std::ceil(wc.duration_s / 1e-3));
      for (long k = 0; k <= samples; ++k) {
        const std::array<double, 3> rp = demand.at(std::min(wc.duration_s, static_cast<double>(k) * 1e-3));
        for (int j = 0; j < 3; ++j) {
          high[j] = std::max(high[j], a.static_torque_Nm[j] + rp[j]);
          low[j] = std::min(low[j], a.static_torque_Nm[j] + rp[j]);
        }
      }
    } else {
      const TorqueSearchProfile t = torque_search_profile_of(p, x);
      for (int j = 0; j < 3; ++j) {
        high[j] = a.static_torque_Nm[j] + std::abs(t.amplitude_Nm[j]);
        low[j] = a.static_torque_Nm[j] - std::abs(t.amplitude_Nm[j]);
      }
    }
    for (int j = 0; j < 3; ++j) {
      r.peak_positive_torque_Nm[j] = std::max(0.0, high[j]);
      r.peak_negative_torque_Nm[j] = std::max(0.0, -low[j]);
      r.positive_ratio[j] = r.peak_positive_torque_Nm[j] / a.limit_positive_Nm[j];
      r.negative_ratio[j] = r.peak_negative_torque_Nm[j] / a.limit_negative_Nm[j];
    }
  } else {
    // SPEC §5.3 at strength 1; the ratios below apply the strength factor.
    const shaker::KineticsSummary k =
        wc.neck_load ? shaker::summarise_kinetics_with_base_load(p.arm, shake, shaker::base_rigid_load(model),
                                                                 shaker::base_load_samples(run.series), 1.0)
                     : shaker::summarise_kinetics(p.arm, shake, shaker::infant_rigid_load(model), wc.duration_s, 1e-3, 1.0);
    for (int j = 0; j < 3; ++j) {
      r.peak_positive_torque_Nm[j] = k.peak_positive_Nm[j];
      r.peak_negative_torque_Nm[j] = k.peak_negative_Nm[j];
      r.positive_ratio[j] = k.peak_positive_Nm[j] / (p.arm.torque_limits[j].positive_Nm * wc.strength_factor);
      r.negative_ratio[j] = k.peak_negative_Nm[j] / (p.arm.torque_limits[j].negative_Nm * wc.strength_factor);
    }
  }
  double worst = 0.0;
  for (int j = 0; j < 3; ++j) worst = std::max({worst, r.positive_ratio[j], r.negative_ratio[j]});
  if (torque) {
    // The range of motion as a second part of the one constraint, scaled to its tolerance so
    // that both parts are ratios to an allowance: feasible iff every torque and every
    // excursion is within its own (docs/worst-case.md).
    for (int j = 0; j < 3; ++j) {
      const ArmRange& range = drive->ranges[j];
      const int k = run.series.find(fmt::format("arm_{}_angle", kShakerJoints[j]));
      if (k >= 0)
        for (double angle : run.series.columns[k].values)
          r.range_excursion_rad[j] = std::max({r.range_excursion_rad[j], angle - range.upper_rad, range.lower_rad - angle});
      if (wc.range_constraint) r.range_ratio[j] = r.range_excursion_rad[j] / range_tolerance_rad(p, j);
      worst = std::max(worst, r.range_ratio[j]);
    }
  }
  r.constraint = worst - 1.0;
  return r;
}

}  // namespace ahtsim::study
