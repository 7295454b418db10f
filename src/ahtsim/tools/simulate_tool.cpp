#include "ahtsim/tools/simulate_tool.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ahtsim/engine/injury_criteria.h"
#include "ahtsim/engine/head_frame_outputs.h"
#include "ahtsim/error.h"
#include "ahtsim/injury/metric_thresholds.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/base_motion_csv.h"
#include "ahtsim/io/base_motion_storage.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/osim/osim_writer.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/shaker/arm_motion.h"
#include "ahtsim/shaker/torque_drive.h"
#include "ahtsim/analysis/peak_explanation.h"
#include "ahtsim/version.h"

namespace ahtsim::tools {
namespace {

// FNV-1a, 64 bit: a content fingerprint of the model text (not a security hash).
std::string fingerprint(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A shaker file with [torque_drive]: the coupled arm–infant system (SPEC §14.1). `--engine
// chain` runs it on the chain engine (checked against Simbody in
// tests/engine/chain/chain_torque_drive_test.cpp); auto keeps Simbody, the general engine.
// The worst-case search's printed simulate lines name their engine, so they reproduce its
// evaluations exactly whichever engine ran them.
SimulateRun run_torque_driven(const SimulateOptions& st, shaker::ShakerArm arm, SimulateRun run) {
  const std::string shaker = "--shaker " + st.shaker;
  if (st.frequency_hz || st.amplitudes_rad || st.phase_rad)
    throw Error(shaker + ": a torque-driven shaker has no sinusoids to override; --frequency, --amplitudes and --phase do not apply");
  if (st.shake != ShakeKind::kArc)
    throw Error(shaker + ": a torque-driven shaker is driven by its [torque_drive] torques; --shake does not apply");
  if (st.kinetics_with_neck_load)
    throw Error(shaker + ": a torque-driven run reports the torques it applied; --kinetics neck-load does not apply");
  const ArmTorqueProfile& profile = *arm.torque_drive;
  const char* names[3] = {"shoulder", "elbow", "wrist"};
  for (int j = 0; j < 3; ++j) {
    const auto& t = profile.joints[j].knot_time_s;
    if (!t.empty() && t.back() < run.protocol.duration_s * (1 - 1e-12))
      throw Error(fmt::format("{}: torque_drive.{}.knots_time_s ends at {:g} s but the run shakes to {:g} s; give --duration {:g} or less",
                              shaker, names[j], t.back(), run.protocol.duration_s, t.back()));
  }
  if (st.engine == "spatial")
    throw Error("--engine spatial: " + shaker + " is torque-driven ([torque_drive], SPEC §14.1), and the coupled arm and infant "
                "run on the planar chain engine or Simbody only (use --engine chain, simbody or auto)");
  run.arm_drive = shaker::make_arm_drive(arm, profile, st.strength_factor);
  run.arm = std::move(arm);
  const EngineChoice engine = choose_engine(st.engine == "auto" ? "simbody" : st.engine, run.model, run.solver.integrator);
  run.engine_note = st.engine == "auto" ? "auto: simbody for a torque-driven shaker (--engine chain runs it on the chain engine)"
                                        : engine.note;
  if (engine.engine->name() == "chain")
    run.result = ChainEngine().run_arm_driven(run.model, *run.arm_drive, run.protocol, run.solver);
  else
    run.result = SimbodyEngine().run_arm_driven(run.model, *run.arm_drive, run.protocol, run.solver);
  return run;
}

}  // namespace

SimulateRun run_simulate(const SimulateOptions& st) {
  SimulateRun run;
  io::ModelLoadOptions load;
  load.base_body = st.base_body;
  load.head_body = st.head_body;
  run.model = io::load_model(st.model, load);
  run.model_origin = st.model;
  for (const auto& [name, value] : st.sets) run.overrides.push_back(override_value(run.model, name, value, "--set"));
  if (!st.sets.empty()) validate(run.model, "--set");
  run.solver = st.solver;
  run.solver.validate();
  run.protocol = Protocol::for_model(run.model, st.duration_s.value_or(5.0));
  run.protocol.output_step_s = st.output_step_s;
  run.protocol.validate();
  run.strength_factor = st.strength_factor;
  if (st.base_csv.empty() && st.base_motion.empty() && !st.still_base) {
    shaker::ShakerArm arm = io::load_shaker(st.shaker);
    if (arm.torque_drive) return run_torque_driven(st, std::move(arm), std::move(run));
  }
  EngineChoice engine = choose_engine(st.engine, run.model, run.solver.integrator);
  run.engine_note = engine.note;
  std::unique_ptr<BaseMotion> base;
  if (st.hold_base_after_end && st.base_csv.empty() && st.base_motion.empty())
    throw Error("--base-extend hold: applies to a measured base motion (--base-csv or --base-motion) only");
  if (!st.base_csv.empty() && !st.base_motion.empty())
    throw Error("--base-csv and --base-motion: give one measured base motion, not both");
  if (st.still_base && (!st.base_csv.empty() || !st.base_motion.empty()))
    throw Error("--still and --base-csv / --base-motion exclude each other");
  if (st.still_base) {
    base = std::make_unique<FixedBaseMotion>();
  } else if (!st.base_csv.empty() || !st.base_motion.empty()) {
    const bool csv = !st.base_csv.empty();
    const std::string& file = csv ? st.base_csv : st.base_motion;
    if ((st.spatial_base_motion || st.spatial_base_columns) && (csv || st.base_columns))
      throw Error("--base-spatial: applies to a --base-motion .mot/.sto file, with six --base-columns or none");
    std::unique_ptr<SplineBaseMotion> spline =
        csv ? io::read_base_motion_csv(file, st.base_cutoff_hz)
        : (st.spatial_base_motion || st.spatial_base_columns)
            ? io::read_spatial_base_motion(file, st.base_cutoff_hz, st.spatial_base_columns)
            : io::read_base_motion(file, st.base_cutoff_hz, st.base_columns);
    // Beyond its samples a spline only extrapolates (SPEC §5.1 fits the data, nothing after):
    // the run's shaking time must lie within them unless the user chose to hold the last pose.
    const double end_s = spline->end_time_s(), run_s = run.protocol.duration_s;
    if (run_s > end_s * (1 + 1e-9) && !st.hold_base_after_end)
      throw Error(fmt::format("{} {}: the base motion covers shaking time 0 to {:g} s (file times {:g} to {:g} s), "
                              "but the run shakes from 0 to {:g} s; give --duration {:g} or less, or --base-extend hold "
                              "to hold the last pose after the data end",
                              csv ? "--base-csv" : "--base-motion", file, end_s, spline->start_time_s(),
                              spline->start_time_s() + end_s, run_s, end_s));
    if (st.hold_base_after_end) spline->hold_last_pose();
    base = std::move(spline);
  } else {
    run.arm = io::load_shaker(st.shaker);
    shaker::ShakeSinusoids s = st.shake == ShakeKind::kArc ? run.arm->arc_shake : run.arm->linear_shake;
    // Each option replaces a value of the shaker file's reference shake: recorded as an override.
    const std::string shake_name = st.shake == ShakeKind::kArc ? "arc" : "linear";
    const std::string shake_source = "shaker " + run.arm->name + " [shakes." + shake_name + "]";
    auto record = [&](const std::string& field, double value, double replaced, const std::string& option) {
      if (value != replaced) run.overrides.push_back({field, value, replaced, shake_source, option});
    };
    if (st.frequency_hz) {
      record("shake.frequency_hz", *st.frequency_hz, s.frequency_hz, "--frequency");
      s.frequency_hz = *st.frequency_hz;
    }
    if (st.amplitudes_rad) {
      static const char* kJoint[3] = {"shoulder", "elbow", "wrist"};
      for (int i = 0; i < 3; ++i)
        record(std::string("shake.amplitudes_rad.") + kJoint[i], (*st.amplitudes_rad)[i], s.amplitude_rad[i], "--amplitudes");
      s.amplitude_rad = *st.amplitudes_rad;
    }
    if (st.phase_rad) {
      record("shake.phase_rad", *st.phase_rad, s.phase_rad, "--phase");
      s.phase_rad = *st.phase_rad;
    }
    if (!(s.frequency_hz > 0) || !std::isfinite(s.frequency_hz))
      throw Error("--frequency " + std::to_string(s.frequency_hz) + ": must be a positive number of Hz");
    for (double a : s.amplitude_rad)
      if (!std::isfinite(a)) throw Error("--amplitudes: must be finite numbers (rad)");
    run.shake = s;
    base = std::make_unique<shaker::ShakerArmMotion>(*run.arm, s);
  }
  if (base->is_spatial()) {  // the planar chain engine moves its base in the plane only
    engine = choose_engine(st.engine, run.model, run.solver.integrator, true);
    run.engine_note = engine.note;
  }
  run.result = engine.engine->run(run.model, *base, run.protocol, run.solver);
  if (run.shake && run.result.ok) {
    if (st.kinetics_with_neck_load)
      run.kinetics = shaker::summarise_kinetics_with_base_load(*run.arm, *run.shake, shaker::base_rigid_load(run.model),
                                                               shaker::base_load_samples(run.result.series), st.strength_factor);
    else
      run.kinetics = shaker::summarise_kinetics(*run.arm, *run.shake, shaker::infant_rigid_load(run.model), run.protocol.duration_s,
                                                1e-3, st.strength_factor);
    run.kinetics_method = st.kinetics_with_neck_load
                              ? "torso rigid plus the actual load of the neck and head on it (impacts included), on the output grid"
                              : "inverse dynamics of the arm, infant as one rigid load in the neutral pose, half per arm, impacts excluded (SPEC §5.3)";
    if (run.shake->is_off_axis()) run.kinetics_scope = shaker::kOffAxisKineticsScope;
  }
  return run;
}


std::string format_summary_json(const SimulateRun& run) {
  using nlohmann::json;
  const RunResult& r = run.result;
  json j;
  j["ahtsim_version"] = kVersion;
  j["status"] = r.ok ? "ok" : "failed";
  if (!r.ok) j["failure"] = r.failure;
  j["engine"] = r.engine;
  j["engine_note"] = run.engine_note;
  auto context = [&](const PeakContext& c) {
    const analysis::PeakExplanation e = analysis::explain_peak(run.model, c);
    json forces = json::object(), angles = json::object();
    for (const auto& [pair, f] : e.contacts_N) forces[pair] = f;
    size_t k = 0;
    for (const auto& jt : run.model.joints)
      for (const auto& q : jt.coordinates)
        if (k < c.coordinates.size()) angles[q.name] = c.coordinates[k++] * 180.0 / M_PI;
    return json{{"head_angle_rel_torso_deg", e.head_angle_rel_torso_rad * 180.0 / M_PI},
                {"contact_forces_N", forces}, {"joint_angles_deg", angles},
                {"limiting_joint", e.limiting_joint}, {"explanation", describe(e)}};
  };
  // One key per peak quantity (engine/outputs.h), its time, and for an explained one the
  // state at the peak: "at_" + its name.
  for (const PeakQuantity& q : peak_quantities()) {
    const PeakRecord& p = r.peaks[q.id];
    j[q.name] = p.value;
    j[q.time_name] = p.time_s;
    if (q.explained) j[std::string("at_") + q.name] = context(p.at);
  }
  if (r.head_frame_peaks) {
    // Components about the head's anatomical axes (SPEC §14.2, §14.3; engine/run_result.h).
    json hf = json::object();
    for (const HeadFrameQuantity q : kHeadFrameQuantities)
      for (int k = 0; k < 3; ++k) {
        hf[head_frame_peak_name(q, k)] = head_frame_peak(*r.head_frame_peaks, q, k).value;
        hf[head_frame_peak_time_name(q, k)] = head_frame_peak(*r.head_frame_peaks, q, k).time_s;
      }
    j["head_frame_peaks"] = hf;
  }
  {
    // What the injury criteria of SPEC §14.2 mean: their constants, sources and thresholds.
    const InjuryCriteriaReference& ic = injury_criteria_reference();
    json thresholds = json::object();
    for (const PeakQuantity& q : peak_quantities())
      if (const auto thr = injury::metric_threshold_of(q.id))
        thresholds[q.name] = {{"value", thr->value}, {"what", thr->what}, {"source", thr->source}};
    j["injury_criteria"] = {
        {"gravity_mps2", ic.gravity_mps2}, {"exponent", ic.exponent},
        {"hic15_window_s", ic.hic15_window_s}, {"hic36_window_s", ic.hic36_window_s}, {"ric36_window_s", ic.ric36_window_s},
        {"bric_critical_rad_per_s", ic.bric_critical_rad_per_s},
        {"delta_angular_velocity_interval_s", ic.delta_angular_velocity_interval_s},
        {"sources", "SPEC §14.2: HIC NHTSA; BrIC critical values Takhounts et al. 2013, Stapp Car Crash J 57:243-266; "
                    "RIC Kimpara & Iwamoto 2012; the change of |omega| over an [assumption] interval"},
        {"integration", "|a|/g and |alpha| piecewise linear (trapezoid) between the integrator's steps and output times"},
        {"times", "each *_time_s is the end of the window that sets the criterion (BrIC: when a component last rose)"},
        {"thresholds", thresholds},
        {"caveat", injury::metric_caveat()}};
  }
  j["accuracy"] = r.stats.accuracy;
  j["steps"] = r.stats.steps_taken;
  j["solver"] = {{"integrator", r.stats.integrator}, {"accuracy", r.stats.accuracy},
                 {"steps_taken", r.stats.steps_taken}, {"steps_attempted", r.stats.steps_attempted},
                 {"realizations", r.stats.realizations}, {"jacobian_evaluations", r.stats.jacobian_evaluations},
                 {"error_test_failures", r.stats.error_test_failures},
                 {"convergence_failures", r.stats.convergence_failures}, {"wall_time_s", r.stats.wall_time_s},
                 {"note", "counts include the settling phase"}};
  json events = json::array();
  for (const auto& e : r.contact_events)
    events.push_back({{"pair", e.pair}, {"start_s", e.start_s}, {"end_s", e.end_s},
                      {"peak_force_N", e.peak_force_N}, {"peak_time_s", e.peak_time_s}});
  j["contact_events"] = events;
  j["settled_head_angle_deg"] = r.settled_head_angle_rad * 180.0 / M_PI;
  j["protocol"] = {{"settle_duration_s", run.protocol.settle_duration_s}, {"duration_s", run.protocol.duration_s},
                   {"output_step_s", run.protocol.output_step_s},
                   {"window_s", {run.protocol.window_start_s, run.protocol.window_end_s}},
                   {"peaks_sampled_at", "every integrator step and output time"}};
  j["base_motion"] = r.base_motion;
  if (run.shake)
    j["shake"] = {{"shaker", run.arm->name}, {"frequency_hz", run.shake->frequency_hz},
                  {"amplitudes_rad", run.shake->amplitude_rad}, {"phase_rad", run.shake->phase_rad}};
  if (r.arm_drive) {
    const ArmDriveOutcome& a = *r.arm_drive;
    json joints = json::object();
    const char* names[3] = {"shoulder", "elbow", "wrist"};
    bool bound = false;
    for (int i = 0; i < 3; ++i) {
      joints[names[i]] = {{"static_torque_Nm", a.static_torque_Nm[i]},
                          {"peak_positive_Nm", a.peak_positive_Nm[i]}, {"peak_negative_Nm", a.peak_negative_Nm[i]},
                          {"limit_positive_Nm", a.limit_positive_Nm[i]}, {"limit_negative_Nm", a.limit_negative_Nm[i]},
                          {"limit_bound", a.limit_bound[i]}};
      if (a.limit_bound[i]) joints[names[i]]["first_bound_time_s"] = a.first_bound_time_s[i];
      bound = bound || a.limit_bound[i];
    }
    j["torque_drive"] = {{"shaker", run.arm->name}, {"arms_modelled_as_one", a.arms},
                         {"strength_factor", run.strength_factor},
                         {"profile_source", run.arm_drive->profile.source},
                         {"torques", "per arm; applied = ramp × profile (+ static), clamped to the limits"},
                         {"limits", "isometric, thesis Table 6.7, times the strength factor, per arm"},
                         {"any_limit_bound", bound}, {"joints", joints}};
  }
  if (run.kinetics) {
    const auto& k = *run.kinetics;
    const auto& lim = run.arm->torque_limits;
    json joints = json::object();
    const char* names[3] = {"shoulder", "elbow", "wrist"};
    for (int i = 0; i < 3; ++i)
      joints[names[i]] = {{"peak_positive_Nm", k.peak_positive_Nm[i]}, {"peak_negative_Nm", k.peak_negative_Nm[i]},
                          {"limit_positive_Nm", lim[i].positive_Nm}, {"limit_negative_Nm", lim[i].negative_Nm},
                          {"worst_ratio", k.worst_ratio[i]}};
    j["shaker_kinetics"] = {{"method", run.kinetics_method},
                            {"scope", run.kinetics_scope.empty() ? "every load of the check (a sagittal shake)" : run.kinetics_scope},
                            {"joints", joints}, {"within_limits", k.within_limits},
                            {"limits", "isometric, thesis Table 6.7, times the strength factor"}};
  }
  json overrides = json::array();
  for (const Override& o : run.overrides)
    overrides.push_back({{"field", o.field}, {"value", o.value}, {"replaced_value", o.replaced_value},
                         {"replaced_source", o.replaced_source}, {"origin", o.origin}});
  j["provenance"] = {{"overrides", overrides},
                     {"note", "values given in place of the model's or shaker's; the model text marks each overridden source"}};
  // The model as run: ahtsim's TOML where it can hold the model, else OpenSim XML.
  const bool toml = !io::toml_cannot_hold(run.model);
  const std::string model_text = toml ? io::format_model(run.model) : io::format_osim(run.model);
  json params = json::object();
  for (const auto& p : run.model.parameters) params[p.name] = p.value;
  j["model"] = {{"name", run.model.name}, {"requested", run.model_origin},
                {"fingerprint_fnv1a64", fingerprint(model_text)}, {"parameters", params},
                {"model_file", model_text}, {"model_file_format", toml ? "ahtsim-model/1" : "osim"}};
  return j.dump(2) + "\n";
}

std::vector<std::string> write_simulate_outputs(const SimulateRun& run, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory (" + ec.message() + ")");
  const std::string csv = dir + "/timeseries.csv", sto = dir + "/timeseries.sto", js = dir + "/summary.json";
  io::write_csv(run.result.series, csv);
  io::write_sto(run.result.series, sto, run.model.name + " simulated by ahtsim " + kVersion, false);
  io::write_file_atomically(js, format_summary_json(run));
  return {csv, sto, js};
}

std::string simulate_failure_message(const SimulateRun& run, const std::vector<std::string>& set_texts) {
  // A failure at the first right-hand side means the model's equations are not finite at
  // the start: an input is out of any sensible range. Name the values the user changed.
  std::string hint;
  if (run.result.failure.find("FIRST_RHSFUNC") != std::string::npos) {
    hint = "; the model's equations are not finite at the start of the run: check the model's values for extremes";
    for (size_t i = 0; i < set_texts.size(); ++i) hint += (i == 0 ? " (--set " : ", --set ") + set_texts[i];
    if (!set_texts.empty()) hint += ")";
  }
  return "the integrator failed: " + run.result.failure + hint + " (no outputs written)";
}

}  // namespace ahtsim::tools
