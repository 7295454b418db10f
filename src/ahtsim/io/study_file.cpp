#include "ahtsim/io/study_file.h"

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <filesystem>

#include <fmt/format.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/injury/thresholds.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/relative_path.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/io/toml_table.h"

namespace ahtsim::io {
namespace {

study::RandomVariable random_variable(TomlTable& t) {
  study::RandomVariable v;
  v.name = t.required_string("name");
  const std::string kind = t.required_string("distribution");
  study::Distribution& d = v.distribution;
  d.kind = study::distribution_kind_from_string(kind, t.where("distribution"));
  d.mean = std::nan("");  // "from the model" unless given
  d.sd = std::nan("");
  switch (d.kind) {
    case study::DistributionKind::kNormal:
    case study::DistributionKind::kLogNormal:
      if (auto m = t.number("mean")) d.mean = *m;
      if (auto s = t.number("sd")) d.sd = *s;
      break;
    case study::DistributionKind::kUniform:
      d.lower = t.required_number("lower");
      d.upper = t.required_number("upper");
      d.mean = d.sd = 0.0;
      break;
    case study::DistributionKind::kDeterministic:
      if (auto m = t.number("value")) d.mean = *m;
      d.sd = 0.0;
      break;
  }
  t.string("source");
  t.string("description");
  t.reject_unknown_keys();
  // Parameters given in the file are checked now; defaults from the model when prepared.
  if (std::isfinite(d.mean) && std::isfinite(d.sd)) d.validate(t.where("name") + " (" + v.name + ")");
  return v;
}

// One entry of `[method_options] design_point_start`, resolved against [[random]] once it is read.
struct StartEntry {
  std::string name;
  double value;
  std::string where;
};

// `method` with `[event]` and optional `[method_options]` (study/rare_event_study.h).
study::RareEventSetup rare_event_setup(TomlTable& root, const std::string& method, std::vector<StartEntry>& start) {
  study::RareEventSetup r;
  r.options.method = study::rare_event_method_from_string(method, root.where("method"));
  auto ev = root.table("event");
  if (!ev) root.fail("method", "\"" + method + "\" needs an [event] table (output with threshold, or region)");
  study::EventDefinition& e = r.event;
  e.output = ev->string("output").value_or("");
  e.region = ev->string("region").value_or("");
  if (e.region.empty() == e.output.empty()) ev->fail(e.region.empty() ? "output" : "region", "give exactly one of output (with threshold) and region");
  if (!e.region.empty()) {
    if (e.region != "sdh" && e.region != "concussion") ev->fail("region", "\"" + e.region + "\" is not sdh or concussion");
    if (ev->has("threshold")) ev->fail("threshold", "is not used with region");
  } else {
    const toml::node* t = ev->node("threshold");
    if (!t) ev->fail("threshold", "is required with output (sdh, concussion or a number in the output's unit)");
    if (t->is_string()) {
      e.threshold_name = ev->required_string("threshold");
      if (e.threshold_name != "sdh" && e.threshold_name != "concussion")
        ev->fail("threshold", "\"" + e.threshold_name + "\" is not sdh, concussion or a number");
    } else {
      const double v = ev->required_number("threshold");
      if (!(v > 0) || !std::isfinite(v)) ev->fail("threshold", "must be a positive number, not " + toml_number(v));
      e.threshold_value = v;
    }
  }
  e.filter = ev->boolean("filter").value_or(false);
  ev->reject_unknown_keys();
  if (auto mo = root.table("method_options")) {
    study::RareEventOptions& o = r.options;
    if (auto b = mo->number("batch_size")) {
      if (!(*b >= 1) || *b != std::floor(*b) || *b > 1e6) mo->fail("batch_size", "must be a whole number in [1, 1e6], not " + toml_number(*b));
      o.batch_size = static_cast<long>(*b);
    }
    o.gradient_step_sd = mo->number("gradient_step_sd").value_or(o.gradient_step_sd);
    if (!(o.gradient_step_sd > 0 && o.gradient_step_sd <= 1)) mo->fail("gradient_step_sd", "must lie in (0, 1], not " + toml_number(o.gradient_step_sd));
    o.level_probability = mo->number("level_probability").value_or(o.level_probability);
    if (!(o.level_probability > 0 && o.level_probability < 1)) mo->fail("level_probability", "must lie in (0, 1), not " + toml_number(o.level_probability));
    if (auto n = mo->number("max_levels")) {
      if (!(*n >= 2) || *n != std::floor(*n) || *n > 100) mo->fail("max_levels", "must be a whole number in [2, 100], not " + toml_number(*n));
      o.max_levels = static_cast<long>(*n);
    }
    if (auto w = mo->number("proposal_range")) {
      if (o.method != study::RareEventMethod::kSubset) mo->fail("proposal_range", "is used by subset only, not \"" + method + "\"");
      if (!(*w > 0 && *w <= 10)) mo->fail("proposal_range", "must lie in (0, 10], not " + toml_number(*w));
      o.proposal_range = *w;
    }
    if (auto n = mo->number("max_design_point_evaluations")) {
      if (!(*n >= 1) || *n != std::floor(*n) || *n > 1e7) mo->fail("max_design_point_evaluations", "must be a whole number in [1, 1e7], not " + toml_number(*n));
      o.max_design_point_evaluations = static_cast<long>(*n);
    }
    if (auto d = mo->string("design_point_search")) {
      if (*d != "abdo-rackwitz" && *d != "cobyla") mo->fail("design_point_search", "\"" + *d + "\" is not abdo-rackwitz or cobyla");
      o.design_point_search_cobyla = *d == "cobyla";
    }
    // The design-point search's start, by variable name (unnamed variables start at their mean).
    if (auto st = mo->table("design_point_start")) {
      if (o.method != study::RareEventMethod::kForm && o.method != study::RareEventMethod::kSorm &&
          o.method != study::RareEventMethod::kImportance)
        mo->fail("design_point_start", "is used by form, sorm and importance only, not \"" + method + "\"");
      for (const std::string& key : st->keys()) start.push_back({key, st->required_number(key), st->where(key)});
      if (start.empty()) mo->fail("design_point_start", "names no variable");
      st->reject_unknown_keys();
    }
    mo->reject_unknown_keys();
  }
  return r;
}

// One `--set FIELD=VALUE` applied to the parsed file. The value's node carries "--set
// FIELD=VALUE" as its source, so that TomlTable's messages name the option instead of a line.
// Returns the value it replaced as TOML text, or "absent (the default)".
std::string apply_override(toml::table& doc, const std::string& field, const std::string& value, const std::string& label) {
  std::vector<std::string> keys;
  for (size_t a = 0;;) {
    const size_t b = field.find('.', a);
    keys.push_back(field.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (keys.back().empty()) throw Error(label + ": expected FIELD=VALUE with FIELD a key path such as model or solver.accuracy");
    if (b == std::string::npos) break;
    a = b + 1;
  }
  if (field == "trials") throw Error(label + ": trials: give the number of trials with --trials (a store grows to it)");
  toml::table* t = &doc;
  std::string path;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    path += (i ? "." : "") + keys[i];
    if (!t->contains(keys[i])) t->insert(keys[i], toml::table{});
    toml::node* n = t->get(keys[i]);
    if (n->is_array_of_tables())
      throw Error(label + ": " + path + ": the entries of [[" + path + "]] are set in the study file, not by --set");
    if (!n->is_table()) throw Error(label + ": " + path + ": is a value, not a table");
    t = n->as_table();
  }
  const std::string& key = keys.back();
  const toml::node* old = t->get(key);
  if (old && old->is_array_of_tables())
    throw Error(label + ": " + field + ": the entries of [[" + field + "]] are set in the study file, not by --set");
  if (old && old->is_table()) throw Error(label + ": " + field + ": is a table; set its keys (" + field + ".KEY=VALUE)");
  std::string replaced = "absent (the default)";
  if (old) {
    std::ostringstream text_of_old;
    old->visit([&](const auto& node) { text_of_old << node; });
    replaced = text_of_old.str();
  }
  std::string text = value;
  if ((key == "model" || key == "shaker") && keys.size() == 1 &&
      (value.find('/') != std::string::npos || value.find(".toml") != std::string::npos))
    text = std::filesystem::absolute(value).lexically_normal().string();  // relative to where the command runs
  auto parse_value = [&](const std::string& toml_text) -> std::optional<toml::table> {
    try {
      toml::table v = toml::parse("value = " + toml_text, label);
      if (v.size() == 1 && v.contains("value")) return v;
    } catch (const toml::parse_error&) {
    }
    return std::nullopt;
  };
  std::optional<toml::table> v = text == value ? parse_value(text) : std::nullopt;
  if (!v || (old && old->is_string() && !v->get("value")->is_string())) v = parse_value(toml_string(text));
  v->get("value")->visit([&](auto& node) { t->insert_or_assign(key, std::move(node)); });
  return replaced;
}

// The overrides applied in field order, each field once; returns them as given ("FIELD=VALUE")
// and sets `replaced` to the file's value each one replaced ("FIELD=OLD").
std::vector<std::string> apply_overrides(toml::table& doc, const std::vector<std::string>& sets, std::vector<std::string>& replaced) {
  std::map<std::string, std::string> by_field;
  for (const std::string& set : sets) {
    const std::string label = "--set " + set;
    const size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) throw Error(label + ": expected FIELD=VALUE (e.g. --set model=infant-4.5mo-calibrated)");
    const std::string field = set.substr(0, eq);
    if (by_field.count(field)) throw Error(label + ": " + field + " is set twice (--set " + by_field[field] + ")");
    by_field[field] = set;
  }
  std::vector<std::string> applied;
  for (const auto& [field, set] : by_field) {
    replaced.push_back(field + "=" + apply_override(doc, field, set.substr(field.size() + 1), "--set " + set));
    applied.push_back(set);
  }
  return applied;
}

}  // namespace

study::Study parse_study(const std::string& text, const std::string& origin, const std::vector<std::string>& sets) {
  toml::table doc = parse_toml(text, origin);
  std::vector<std::string> replaced;
  const std::vector<std::string> overrides = apply_overrides(doc, sets, replaced);
  TomlTable root(doc, origin, "");
  root.expect_format("ahtsim-study/1");
  study::Study s;
  s.origin = origin;
  s.text = text;
  s.overrides = overrides;
  s.overrides_replaced = replaced;
  s.name = root.required_string("name");
  s.description = root.string("description").value_or("");
  s.model = resolve_model_reference(root.string("model").value_or(s.model), origin);
  s.shaker = resolve_model_reference(root.string("shaker").value_or(s.shaker), origin);
  const double trials = root.required_number("trials");
  if (!(trials >= 1) || trials != std::floor(trials) || trials > 1e9)
    root.fail("trials", "must be a whole number ≥ 1, not " + toml_number(trials));
  s.trials = static_cast<long>(trials);
  const double seed = root.required_number("seed");
  if (!(seed >= 0) || seed != std::floor(seed) || seed > 9.007e15) root.fail("seed", "must be a whole number ≥ 0");
  s.seed = static_cast<uint64_t>(seed);
  s.age = root.string("age").value_or("");
  if (auto m = root.number("brain_mass_kg")) {
    if (!(*m > 0)) root.fail("brain_mass_kg", "must be positive");
    s.brain_mass_kg = *m;
  }
  if (s.age.empty() && !s.brain_mass_kg) root.fail("age", "is required (newborn, 4.5mo, 12mo) unless brain_mass_kg is given");
  // The age fixes the thresholds' brain mass (SPEC §7): checked here, before a store is made
  // or any trial runs, rather than by the summary after the trials.
  if (!s.age.empty() && !s.brain_mass_kg && !injury::brain_mass_for_age(s.age)) {
    std::string known;
    for (const auto& a : injury::ThresholdReference{}.ages) known += (known.empty() ? "" : ", ") + a.age;
    root.fail("age", "\"" + s.age + "\" is not a known age (" + known + "); give one of them, or brain_mass_kg");
  }
  if (auto sv = root.table("solver")) {
    s.engine = sv->string("engine").value_or(s.engine);
    if (!is_engine_name(s.engine))
      sv->fail("engine", "\"" + s.engine + "\" is not " + kEngineNames);
    s.solver.accuracy = sv->number("accuracy").value_or(s.solver.accuracy);
    if (!(s.solver.accuracy > 0 && s.solver.accuracy < 0.1)) sv->fail("accuracy", "must lie in (0, 0.1)");
    if (auto integ = sv->string("integrator")) {
      if (*integ == "rkm") s.solver.integrator = IntegratorKind::kRungeKuttaMerson;
      else if (*integ != "cpodes") sv->fail("integrator", "\"" + *integ + "\" is not cpodes or rkm");
    }
    s.duration_s = sv->number("duration_s").value_or(s.duration_s);
    if (!(s.duration_s > 0) || !(s.duration_s <= kMaxRunDuration_s))
      sv->fail("duration_s", fmt::format("must be positive and at most {:g} s, not {}", kMaxRunDuration_s, toml_number(s.duration_s)));
    sv->reject_unknown_keys();
  }
  if (auto sh = root.table("shake")) s.shake = read_shake(*sh);
  if (auto kf = root.table("kinetic_filter")) {
    s.kinetic_filter.enabled = kf->boolean("enabled").value_or(true);
    s.kinetic_filter.strength_factor = kf->number("strength_factor").value_or(1.0);
    if (!(s.kinetic_filter.strength_factor > 0)) kf->fail("strength_factor", "must be positive");
    const std::string load = kf->string("load").value_or("rigid");
    if (load != "rigid" && load != "neck") kf->fail("load", "\"" + load + "\" is not rigid (the thesis's method) or neck");
    s.kinetic_filter.neck_load = load == "neck";
    kf->reject_unknown_keys();
  }
  if (auto td = root.table("torque_drive")) {  // a torque-driven shaker's strength (SPEC §14.1)
    const double f = td->number("strength_factor").value_or(1.0);
    if (!(f > 0) || !std::isfinite(f)) td->fail("strength_factor", "must be a positive factor, not " + toml_number(f));
    s.torque_strength_factor = f;
    td->reject_unknown_keys();
  }
  if (auto ex = root.table("extremes")) {
    s.extremes_fraction = ex->number("fraction").value_or(s.extremes_fraction);
    const double min = ex->number("min").value_or(s.extremes_min);
    // Whole and within int before the conversion (NaN or a larger double converted to int is undefined).
    if (!(min >= 0) || min != std::floor(min) || min > std::numeric_limits<int>::max())
      ex->fail("min", "must be a whole number ≥ 0, not " + toml_number(min));
    s.extremes_min = static_cast<int>(min);
    if (!(s.extremes_fraction >= 0 && s.extremes_fraction <= 1)) ex->fail("fraction", "must lie in [0, 1]");
    ex->reject_unknown_keys();
  }
  std::vector<StartEntry> start;
  if (auto m = root.string("method")) s.rare_event = rare_event_setup(root, *m, start);
  else if (root.has("event")) root.fail("event", "needs method (crude, lhs, sobol-sequence, subset, form, sorm, importance, nais)");
  else if (root.has("method_options")) root.fail("method_options", "needs method");
  if (auto so = root.table("sobol")) {
    if (s.rare_event) so->fail("estimator", "[sobol] and method are two kinds of study: give one of them");
    study::SobolOptions o;
    o.estimator = study::sobol_estimator_from_string(so->string("estimator").value_or("saltelli"), so->where("estimator"));
    auto whole = [&](const char* key, long& value, double max) {
      if (auto v = so->number(key)) {
        if (!(*v >= 2) || *v != std::floor(*v) || *v > max) so->fail(key, fmt::format("must be a whole number in [2, {:g}], not {}", max, toml_number(*v)));
        value = static_cast<long>(*v);
      }
    };
    whole("base_size", o.base_size, 1e7);
    whole("bootstrap_size", o.bootstrap_size, 1e5);
    whole("batch_size", o.batch_size, 1e6);
    so->reject_unknown_keys();
    s.sobol = o;
  }
  for (auto& t : root.tables("random")) s.random.push_back(random_variable(t));
  for (size_t i = 0; i < s.random.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (s.random[i].name == s.random[j].name) throw Error(origin + ": random variable '" + s.random[i].name + "' is declared twice");
  if (!start.empty()) {
    std::vector<double>& x = s.rare_event->options.design_point_start;
    x.assign(s.random.size(), std::numeric_limits<double>::quiet_NaN());  // NaN: the variable's mean
    for (const StartEntry& e : start) {
      size_t i = 0;
      while (i < s.random.size() && s.random[i].name != e.name) ++i;
      if (i == s.random.size()) throw Error(e.where + ": no [[random]] variable is named '" + e.name + "'");
      const study::Distribution& d = s.random[i].distribution;
      const bool inside = std::isfinite(e.value) &&
                          (d.kind == study::DistributionKind::kUniform ? e.value >= d.lower && e.value <= d.upper
                           : d.kind == study::DistributionKind::kLogNormal ? e.value > 0
                                                                           : true);
      if (!inside)
        throw Error(e.where + ": " + toml_number(e.value) + " lies outside the support of '" + e.name + "' (" +
                    study::to_string(d.kind) + ")");
      x[i] = e.value;
    }
  }
  // OpenTURNS's NAIS (1.20) refuses a bounded marginal once it has run its first level; say so
  // before any trial (docs/rare-events.md).
  if (s.rare_event && s.rare_event->options.method == study::RareEventMethod::kNais)
    for (const auto& v : s.random)
      if (v.distribution.kind == study::DistributionKind::kUniform || v.distribution.kind == study::DistributionKind::kLogNormal)
        root.fail("method", "\"nais\" takes only unbounded (normal) random variables (OpenTURNS's NAIS), but '" + v.name + "' is " +
                                study::to_string(v.distribution.kind) + ": use subset or importance");
  root.reject_unknown_keys();
  return s;
}

study::Study read_study_file(const std::string& path, const std::vector<std::string>& sets) {
  return parse_study(read_text_file(path), path, sets);
}

study::PreparedStudy prepare_study(const study::Study& study) {
  return study::prepare_study(study, load_model(study.model), load_shaker(study.shaker));
}

}  // namespace ahtsim::io
