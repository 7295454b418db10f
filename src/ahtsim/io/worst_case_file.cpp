#include "ahtsim/io/worst_case_file.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/injury/thresholds.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/relative_path.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/io/toml_table.h"
#include "ahtsim/study/trial.h"

namespace ahtsim::io {
namespace {

long whole(TomlTable& t, const std::string& key, double value, double min, double max) {
  if (!(value >= min) || !(value <= max) || value != std::floor(value))
    t.fail(key, fmt::format("must be a whole number in {:g} … {:g}, not {}", min, max, toml_number(value)));
  return static_cast<long>(value);
}

study::WorstCaseVariable variable(TomlTable& t) {
  study::WorstCaseVariable v;
  v.name = t.required_string("name");
  if (auto k = t.number("sigmas")) {
    if (!(*k > 0) || !std::isfinite(*k)) t.fail("sigmas", "must be a positive number (k of ±kσ), not " + toml_number(*k));
    if (t.has("lower") || t.has("upper")) t.fail("sigmas", "and lower / upper exclude each other: give one of them");
    v.sigmas = *k;
  } else {
    v.lower = t.required_number("lower");
    v.upper = t.required_number("upper");
    if (!std::isfinite(v.lower)) t.fail("lower", "must be finite, not " + toml_number(v.lower));
    if (!std::isfinite(v.upper)) t.fail("upper", "must be finite, not " + toml_number(v.upper));
    if (!(v.lower < v.upper)) t.fail("upper", fmt::format("= {} must exceed lower = {}", toml_number(v.upper), toml_number(v.lower)));
  }
  t.string("source");
  t.string("description");
  t.reject_unknown_keys();
  return v;
}

}  // namespace

study::WorstCase parse_worst_case(const std::string& text, const std::string& origin) {
  toml::table doc = parse_toml(text, origin);
  TomlTable root(doc, origin, "");
  root.expect_format("ahtsim-worst-case/1");
  study::WorstCase w;
  w.origin = origin;
  w.text = text;
  w.name = root.required_string("name");
  w.description = root.string("description").value_or("");
  w.model = resolve_model_reference(root.string("model").value_or(w.model), origin);
  w.shaker = resolve_model_reference(root.string("shaker").value_or(w.shaker), origin);
  w.age = root.string("age").value_or("");
  if (auto m = root.number("brain_mass_kg")) {
    if (!(*m > 0) || !std::isfinite(*m)) root.fail("brain_mass_kg", "must be a positive number, not " + toml_number(*m));
    w.brain_mass_kg = *m;
  }
  if (w.age.empty() && !w.brain_mass_kg) root.fail("age", "is required (newborn, 4.5mo, 12mo) unless brain_mass_kg is given");
  if (!w.age.empty() && !w.brain_mass_kg && !injury::brain_mass_for_age(w.age))
    root.fail("age", "\"" + w.age + "\" is not a known age (newborn, 4.5mo, 12mo); give one of them, or brain_mass_kg");
  w.strength_factor = root.number("strength_factor").value_or(1.0);
  if (!(w.strength_factor > 0) || !std::isfinite(w.strength_factor))
    root.fail("strength_factor", "must be a positive number, not " + toml_number(w.strength_factor));
  const std::string objective = root.required_string("objective");
  const auto o = study::objective_from_string(objective);
  if (!o)
    root.fail("objective", "\"" + objective + "\" is not peak_angular_velocity_rad_per_s, peak_angular_acceleration_rad_per_s2, "
                                              "concussion_margin or sdh_margin");
  w.objective = *o;
  const std::string search = root.required_string("search");
  if (search == "prescribed") w.kind = study::WorstCaseKind::kPrescribed;
  else if (search == "torque-driven") w.kind = study::WorstCaseKind::kTorqueDriven;
  else root.fail("search", "\"" + search + "\" is not prescribed (shakes of SPEC §5.2) or torque-driven (SPEC §14.1)");
  if (auto c = root.string("constraint")) {
    if (w.kind == study::WorstCaseKind::kTorqueDriven)
      root.fail("constraint", "applies to prescribed searches only (a torque-driven search bounds the torques themselves)");
    if (*c != "rigid-load" && *c != "neck-load") root.fail("constraint", "\"" + *c + "\" is not rigid-load or neck-load (SPEC §5.3)");
    w.neck_load = *c == "neck-load";
  } else if (w.kind == study::WorstCaseKind::kPrescribed) {
    root.fail("constraint", "is required for a prescribed search: rigid-load or neck-load (SPEC §5.3)");
  }
  if (auto sv = root.table("solver")) {
    w.engine = sv->string("engine").value_or(w.engine);
    if (!is_engine_name(w.engine))
      sv->fail("engine", "\"" + w.engine + "\" is not " + kEngineNames);
    w.solver.accuracy = sv->number("accuracy").value_or(w.solver.accuracy);
    if (!(w.solver.accuracy > 0 && w.solver.accuracy < 0.1)) sv->fail("accuracy", "must lie in (0, 0.1), not " + toml_number(w.solver.accuracy));
    w.duration_s = sv->number("duration_s").value_or(w.duration_s);
    if (!(w.duration_s > 0) || !(w.duration_s <= kMaxRunDuration_s))
      sv->fail("duration_s", fmt::format("must be positive and at most {:g} s, not {}", kMaxRunDuration_s, toml_number(w.duration_s)));
    sv->reject_unknown_keys();
  }
  if (auto tq = root.table("torque")) {
    if (w.kind != study::WorstCaseKind::kTorqueDriven) tq->fail("ramp_s", "[torque] applies to torque-driven searches only");
    w.torque_ramp_s = tq->number("ramp_s").value_or(w.torque_ramp_s);
    if (!(w.torque_ramp_s >= 0) || !std::isfinite(w.torque_ramp_s))
      tq->fail("ramp_s", "must be a finite number ≥ 0 (s), not " + toml_number(w.torque_ramp_s));
    const std::string profile = tq->string("profile").value_or("harmonic");
    if (profile == "spline") w.torque_profile = study::TorqueProfileKind::kSpline;
    else if (profile != "harmonic")
      tq->fail("profile", "\"" + profile + "\" is not harmonic (one per joint) or spline (knot values per cycle, SPEC §14.1)");
    if (auto k = tq->number("knots_per_cycle")) {
      if (w.torque_profile != study::TorqueProfileKind::kSpline) tq->fail("knots_per_cycle", "applies to profile = \"spline\" only");
      w.knots_per_cycle = static_cast<int>(whole(*tq, "knots_per_cycle", *k, 2, 64));
    } else if (w.torque_profile == study::TorqueProfileKind::kSpline) {
      tq->fail("knots_per_cycle", "is required with profile = \"spline\" (knots per cycle of torque.frequency_hz, 2 … 64)");
    }
    // The range-of-motion constraint (docs/worst-case.md): on unless "free".
    const std::string rom = tq->string("range_of_motion").value_or("constraint");
    if (rom == "free") w.range_constraint = false;
    else if (rom != "constraint")
      tq->fail("range_of_motion", "\"" + rom + "\" is not constraint (every arm joint within its range, up to range_tolerance_rad) "
                                                "or free (the torque limits only)");
    if (auto tol = tq->number("range_tolerance_rad")) {
      if (!w.range_constraint) tq->fail("range_tolerance_rad", "applies to range_of_motion = \"constraint\" only");
      if (!(*tol > 0) || !std::isfinite(*tol)) tq->fail("range_tolerance_rad", "must be a positive number (rad), not " + toml_number(*tol));
      w.range_tolerance_rad = *tol;
    }
    if (auto from = tq->string("range_tolerance")) {
      if (*from == "passive-margin") w.range_tolerance_passive_margin = true;
      else if (*from != "transition-width")
        tq->fail("range_tolerance", "\"" + *from + "\" is not transition-width (each joint's limit-force transition_rad, the default) "
                                    "or passive-margin (each joint's passive_margin_rad from the shaker file)");
      if (!w.range_constraint) tq->fail("range_tolerance", "applies to range_of_motion = \"constraint\" only");
      if (w.range_tolerance_rad) tq->fail("range_tolerance", "and range_tolerance_rad exclude each other: give one of them");
    }
    tq->string("source");
    tq->reject_unknown_keys();
  }
  auto op = root.table("optimiser");
  if (!op) root.fail("optimiser", "[optimiser] is required (algorithm, starts, evaluations_per_start, seed)");
  study::SearchOptions& so = w.optimiser;
  so.algorithm = op->string("algorithm").value_or(so.algorithm);
  if (so.algorithm != "LN_COBYLA" && so.algorithm != "GN_ISRES" && so.algorithm != "AUGLAG_COBYLA")
    op->fail("algorithm", "\"" + so.algorithm + "\" is not LN_COBYLA, GN_ISRES or AUGLAG_COBYLA");
  so.starts = static_cast<int>(whole(*op, "starts", op->required_number("starts"), 1, 10000));
  so.evaluations_per_start = whole(*op, "evaluations_per_start", op->required_number("evaluations_per_start"), 2, 1e7);
  so.seed = static_cast<uint64_t>(whole(*op, "seed", op->required_number("seed"), 0, 9.007e15));
  so.x_tolerance_rel = op->number("x_tolerance_rel").value_or(so.x_tolerance_rel);
  if (!(so.x_tolerance_rel >= 0) || !std::isfinite(so.x_tolerance_rel))
    op->fail("x_tolerance_rel", "must be a finite number ≥ 0, not " + toml_number(so.x_tolerance_rel));
  so.initial_step_fraction = op->number("initial_step_fraction").value_or(so.initial_step_fraction);
  if (!(so.initial_step_fraction > 0 && so.initial_step_fraction <= 1))
    op->fail("initial_step_fraction", "must lie in (0, 1], not " + toml_number(so.initial_step_fraction));
  if (auto first = op->string("first_start")) {
    if (*first == "lower") so.first_start_at_lower_corner = true;
    else if (*first == "static" && w.kind == study::WorstCaseKind::kTorqueDriven) w.first_start_static = true;
    else if (*first == "static")
      op->fail("first_start", "\"static\" (start 0 with every torque amplitude and knot 0) applies to torque-driven searches only");
    else if (*first != "random")
      op->fail("first_start", "\"" + *first + "\" is not random (every start drawn from the seed), lower (start 0 at the lower "
                              "bounds) or static (torque-driven: start 0 with every torque amplitude and knot 0)");
  }
  op->reject_unknown_keys();
  for (auto& t : root.tables("variable")) w.variables.push_back(variable(t));
  if (w.variables.empty()) root.fail("variable", "at least one [[variable]] is required (the search space)");
  for (size_t i = 0; i < w.variables.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (w.variables[i].name == w.variables[j].name) throw Error(origin + ": variable '" + w.variables[i].name + "' is declared twice");
  root.reject_unknown_keys();
  return w;
}

study::WorstCase read_worst_case_file(const std::string& path) { return parse_worst_case(read_text_file(path), path); }

study::PreparedWorstCase prepare_worst_case(const study::WorstCase& w) {
  return study::prepare_worst_case(w, load_model(w.model), load_shaker(w.shaker));
}

std::string evaluation_identity(const study::PreparedWorstCase& p) {
  const study::WorstCase& w = p.worst_case;
  std::string s = fmt::format(
      "search {}\nobjective {}\nconstraint {}\nstrength_factor {}\nshaker {}\nengine {}\naccuracy {}\nintegrator {}\n"
      "duration_s {}\ntorque_ramp_s {}\n",
      w.kind == study::WorstCaseKind::kPrescribed ? "prescribed" : "torque-driven", study::to_string(w.objective),
      w.kind == study::WorstCaseKind::kTorqueDriven ? "torque limits" : (w.neck_load ? "neck-load" : "rigid-load"),
      toml_number(w.strength_factor), p.arm.name, p.engine_note, toml_number(w.solver.accuracy),
      static_cast<int>(w.solver.integrator), toml_number(w.duration_s), toml_number(w.torque_ramp_s));
  if (w.torque_profile == study::TorqueProfileKind::kSpline)
    s += fmt::format("torque_profile spline, {} knots per cycle\n", w.knots_per_cycle);
  if (w.kind == study::WorstCaseKind::kTorqueDriven && w.range_constraint)
    s += fmt::format("range_of_motion constraint, tolerance {}, {}, {} rad\n", toml_number(study::range_tolerance_rad(p, 0)),
                     toml_number(study::range_tolerance_rad(p, 1)), toml_number(study::range_tolerance_rad(p, 2)));
  if (w.brain_mass_kg) s += "brain_mass_kg " + toml_number(*w.brain_mass_kg) + "\n";
  else s += "age " + w.age + "\n";
  for (const auto& n : p.space.names) s += "variable " + n + "\n";
  return s + "model\n" + format_model(p.model);
}

std::string format_torque_shaker(const study::PreparedWorstCase& p, const std::vector<double>& x, const std::string& shaker_reference) {
  const ArmTorqueProfile profile = study::torque_profile_of(p, x);
  std::string s = "# ahtsim shaker: the worst case of a torque-driven search (SPEC §14.1), written by `ahtsim worst-case`.\n";
  s += "format = \"ahtsim-shaker/1\"\n";
  s += "name = " + toml_string("worst-case " + p.worst_case.name) + "\n";
  s += "description = \"The worst case found by the search\"\n";
  s += "source = " + toml_string("ahtsim worst-case " + p.worst_case.origin) + "\n";
  s += "arm = " + toml_string(shaker_reference) + "\n\n[torque_drive]\n";
  s += "source = " + toml_string(profile.source) + "\n";
  s += "ramp_s = " + toml_number(profile.ramp_s) + "\n";
  s += "add_static_torque = true\n";
  auto array = [](const std::vector<double>& v) {
    std::string a = "[";
    for (size_t k = 0; k < v.size(); ++k) a += (k ? ", " : "") + toml_number(v[k]);
    return a + "]";
  };
  for (int j = 0; j < 3; ++j) {
    const JointTorqueProfile& joint = profile.joints[j];
    if (joint.harmonics.empty()) {
      s += fmt::format("\n[torque_drive.{}]\nknots_time_s = {}\nknots_Nm = {}\n", study::kShakerJoints[j], array(joint.knot_time_s),
                       array(joint.knot_torque_Nm));
      continue;
    }
    const TorqueHarmonic& h = joint.harmonics.at(0);
    s += fmt::format("\n[torque_drive.{}]\nharmonics = [{{ frequency_hz = {}, amplitude_Nm = {}, phase_rad = {} }}]\n",
                     study::kShakerJoints[j], toml_number(h.frequency_hz), toml_number(h.amplitude_Nm), toml_number(h.phase_rad));
  }
  return s;
}

}  // namespace ahtsim::io
