#include "ahtsim/io/calibration_file.h"

#include <cmath>

#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/io/relative_path.h"
#include "ahtsim/io/toml_table.h"

namespace ahtsim::io {
namespace {

using identify::Calibration;

// A shipped name (no '/' and no .toml) stays a name; a path resolves against the file.
std::string resolve_shaker_reference(const std::string& ref, const std::string& origin) {
  const bool path = ref.find('/') != std::string::npos || (ref.size() > 5 && ref.substr(ref.size() - 5) == ".toml");
  return path ? resolve_against_file(ref, origin) : ref;
}

void read_solver(TomlTable& t, Calibration& c) {
  c.engine = t.string("engine").value_or(c.engine);
  if (!is_engine_name(c.engine))
    t.fail("engine", "\"" + c.engine + "\" is not " + kEngineNames);
  c.accuracy = t.number("accuracy").value_or(c.accuracy);
  if (!(c.accuracy > 0 && c.accuracy < 0.1)) t.fail("accuracy", "must lie in (0, 0.1), not " + toml_number(c.accuracy));
  c.duration_s = t.number("duration_s").value_or(c.duration_s);
  if (!(c.duration_s > 0 && c.duration_s <= 1e4)) t.fail("duration_s", "must lie in (0, 1e4] s, not " + toml_number(c.duration_s));
  t.reject_unknown_keys();
}

identify::CalibrationTarget read_target(TomlTable& t) {
  identify::CalibrationTarget g;
  const std::string protocol = t.required_string("protocol");
  if (protocol == "arc") g.protocol = identify::CalibrationProtocol::kArcShake;
  else if (protocol == "linear") g.protocol = identify::CalibrationProtocol::kLinearShake;
  else t.fail("protocol", "\"" + protocol + "\" is not arc or linear (the shaker's reference shakes, SPEC §5.2)");
  const std::string quantity = t.required_string("quantity");
  bool found = false;
  std::string names;
  for (const PeakQuantity& q : peak_quantities()) {
    names += std::string(names.empty() ? "" : ", ") + q.name;
    if (quantity == q.name) g.quantity = q.id, found = true;
  }
  if (!found) t.fail("quantity", "\"" + quantity + "\" is not a peak quantity (" + names + ")");
  g.value = t.required_number("value");
  if (!std::isfinite(g.value)) t.fail("value", "must be a finite number");
  g.sigma = t.required_number("sigma");
  if (!(g.sigma > 0) || !std::isfinite(g.sigma)) t.fail("sigma", "must be a positive finite number, not " + toml_number(g.sigma));
  g.source = t.required_string("source");
  if (g.source.empty()) t.fail("source", "must say where the value is published and how sigma was read");
  t.reject_unknown_keys();
  return g;
}

}  // namespace

Calibration parse_calibration(const std::string& text, const std::string& origin) {
  toml::table doc = parse_toml(text, origin);
  TomlTable root(doc, origin, "");
  root.expect_format("ahtsim-calibrate/1");
  Calibration c;
  c.origin = origin;
  c.name = root.required_string("name");
  root.string("description");
  c.model = resolve_model_reference(root.required_string("model"), origin);
  if (auto s = root.string("shaker")) c.shaker = resolve_shaker_reference(*s, origin);
  if (auto sub = root.table("set"))
    for (const std::string& k : sub->keys()) c.sets.emplace_back(k, sub->required_number(k));
  if (auto t = root.table("solver")) read_solver(*t, c);
  for (TomlTable& t : root.tables("targets")) {
    c.targets.push_back(read_target(t));
    for (size_t i = 0; i + 1 < c.targets.size(); ++i)
      if (c.targets[i].protocol == c.targets.back().protocol && c.targets[i].quantity == c.targets.back().quantity)
        t.fail("quantity", "the same protocol and quantity are targets twice");
  }
  if (c.targets.empty()) root.fail("targets", "at least one [[targets]] (a published result) is required");
  for (TomlTable& t : root.tables("parameters")) {
    c.parameters.push_back(read_free_parameter(t));
    for (size_t j = 0; j + 1 < c.parameters.size(); ++j)
      if (c.parameters[j].name == c.parameters.back().name) t.fail("name", "parameter '" + c.parameters.back().name + "' is listed twice");
  }
  if (c.parameters.empty()) root.fail("parameters", "at least one [[parameters]] to fit is required");
  const int starts = c.starts();
  for (size_t i = 0; i < c.parameters.size(); ++i) {
    const size_t n = c.parameters[i].starts.size();
    if (n != 1 && static_cast<int>(n) != starts)
      throw Error(origin + ": parameters[" + std::to_string(i) + "] (" + c.parameters[i].name + "): " + std::to_string(n) +
                  " starts, but another parameter has " + std::to_string(starts) + " (give one value or as many as the others)");
  }
  if (auto t = root.table("fit")) read_fit_section(*t, c.fit);
  root.reject_unknown_keys();
  return c;
}

Calibration read_calibration_file(const std::string& path) { return parse_calibration(read_text_file(path), path); }

}  // namespace ahtsim::io
