#include "ahtsim/io/identification_file.h"

#include <cmath>
#include <limits>

#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/base_motion_storage.h"
#include "ahtsim/io/imu_data_section.h"
#include "ahtsim/io/relative_path.h"
#include "ahtsim/io/toml_table.h"

namespace ahtsim::io {
namespace {

using identify::Identification;

double positive(TomlTable& t, const std::string& key, double fallback) {
  const double v = t.number(key).value_or(fallback);
  if (!(v > 0) || !std::isfinite(v)) t.fail(key, "must be a positive number, not " + toml_number(v));
  return v;
}

// `{ name = value, ... }` in file order.
std::vector<std::pair<std::string, double>> assignments(TomlTable& t, const std::string& key) {
  std::vector<std::pair<std::string, double>> out;
  auto sub = t.table(key);
  if (!sub) return out;
  for (const std::string& k : sub->keys()) out.emplace_back(k, sub->required_number(k));
  return out;
}

void read_solver(TomlTable& t, Identification& id) {
  id.engine = t.string("engine").value_or(id.engine);
  if (!is_engine_name(id.engine))
    t.fail("engine", "\"" + id.engine + "\" is not " + kEngineNames);
  id.accuracy = t.number("accuracy").value_or(id.accuracy);
  if (!(id.accuracy > 0 && id.accuracy < 0.1)) t.fail("accuracy", "must lie in (0, 0.1)");
  id.output_step_s = positive(t, "output_step_s", id.output_step_s);
  t.reject_unknown_keys();
}

void read_base_motion(TomlTable& t, Identification& id) {
  id.base_motion_file = resolve_against_file(t.required_string("file"), id.origin);
  id.base_format = t.string("format").value_or("");
  BaseMotionFormat format = parse_base_motion_format(id.base_format, t.where("format"));
  try {
    format = resolve_base_motion_format(id.base_motion_file, format);
  } catch (const Error& e) {
    t.fail("file", e.what());
  }
  if (t.has("columns")) {
    if (format == BaseMotionFormat::kCsv)
      t.fail("columns", "applies to .mot/.sto files only (a CSV base pose names time, x, y, pitch in its header)");
    if (!t.node("columns")->is_table())
      t.fail("columns", "must be a table { x = \"…\", y = \"…\", pitch = \"…\" } of the file's column names");
    TomlTable c = *t.table("columns");
    id.base_columns = std::array<std::string, 3>{c.required_string("x"), c.required_string("y"), c.required_string("pitch")};
    c.reject_unknown_keys();
  }
  if (t.has("cutoff_hz")) id.base_cutoff_hz = positive(t, "cutoff_hz", 0);
  if (t.has("smoothing_lambda")) {
    const double l = t.required_number("smoothing_lambda");
    if (!(l >= 0) || !std::isfinite(l)) t.fail("smoothing_lambda", "must be ≥ 0");
    id.base_smoothing_lambda = l;
  }
  if (id.base_cutoff_hz && id.base_smoothing_lambda) t.fail("smoothing_lambda", "give cutoff_hz or smoothing_lambda, not both");
  if (!id.base_cutoff_hz && !id.base_smoothing_lambda) t.fail("cutoff_hz", "is required (or smoothing_lambda): the smoothing of SPEC §5.1");
  t.reject_unknown_keys();
}

void read_data(TomlTable& t, Identification& id) {
  std::vector<std::pair<std::string, double>> compared;  // per channel: simulated output, σ
  const ImuDataSection d = read_imu_data_section(t, id.origin, [&](TomlTable& c, size_t) {
    compared.emplace_back(c.required_string("simulated"), positive(c, "sigma", 1.0));
  });
  id.data_file = d.file;
  id.time_column = d.mapping.time_column;
  id.time_unit = d.mapping.time_unit;
  id.resample_hz = d.resample_hz;
  for (size_t i = 0; i < d.mapping.columns.size(); ++i) {
    const ImuColumn& col = d.mapping.columns[i];
    identify::Channel ch;
    ch.name = col.channel;
    ch.file_column = col.file_column;
    ch.unit = col.unit;
    ch.negate = col.negate;
    ch.simulated = compared[i].first;
    ch.sigma = compared[i].second;
    id.channels.push_back(ch);
  }
  t.reject_unknown_keys();
}

void read_objective(TomlTable& t, Identification& id) {
  const std::string type = t.string("type").value_or("weighted");
  if (type == "weighted") id.objective = identify::ObjectiveKind::kWeightedChannels;
  else if (type == "acceleration_magnitude") id.objective = identify::ObjectiveKind::kAccelerationMagnitude;
  else if (type == "markers") id.objective = identify::ObjectiveKind::kMarkerDistance;
  else t.fail("type", "\"" + type + "\" is not weighted (Eq. 3.2), acceleration_magnitude (Eq. 5.2) or markers (Eq. 4.8)");
  if (t.has("shake_frequency_hz")) id.shake_frequency_hz = positive(t, "shake_frequency_hz", 0);
  t.reject_unknown_keys();
}

// Three finite numbers at `key`; `missing` says what is expected.
std::array<double, 3> three_numbers(TomlTable& t, const std::string& key, const std::string& missing) {
  const std::vector<double> p = t.numbers(key).value_or(std::vector<double>{});
  if (p.size() != 3) t.fail(key, missing);
  for (double v : p)
    if (!std::isfinite(v)) t.fail(key, "must be finite");
  return {p[0], p[1], p[2]};
}

// The quasi-static marker objective (Eq. 4.8): [markers], [head_load], [fixed_base].
// One channel per mapped marker and axis (σ = 1 m: the objective is Σ d² in m²).
void read_markers(TomlTable& t, Identification& id) {
  identify::QuasiStaticInputs& q = id.quasi_static;
  q.marker_file = resolve_against_file(t.required_string("file"), id.origin);
  q.axes = t.string("axes").value_or(q.axes);
  if (q.axes != "xyz" && q.axes != "xy") t.fail("axes", "\"" + q.axes + "\" is not xyz (3-D distances, Eq. 4.8) or xy (sagittal)");
  for (TomlTable& m : t.tables("marker")) {
    identify::QuasiStaticInputs::MeasuredMarker mk;
    mk.name = m.required_string("name");
    mk.trc = m.string("trc").value_or(mk.name);
    mk.body = m.string("body").value_or("");
    if (!mk.body.empty() || m.has("position_m")) {
      if (mk.body.empty()) m.fail("body", "is required with position_m (the body the marker is fixed on)");
      mk.position_m = three_numbers(m, "position_m", "is required with body: [x, y, z] in the body frame (m)");
    }
    m.reject_unknown_keys();
    for (const auto& other : q.markers)
      if (other.name == mk.name) m.fail("name", "marker '" + mk.name + "' is listed twice");
    q.markers.push_back(mk);
  }
  if (q.markers.empty()) t.fail("marker", "at least one [[markers.marker]] is required");
  t.reject_unknown_keys();
  for (const auto& mk : q.markers)
    for (size_t a = 0; a < q.axes.size(); ++a) {
      identify::Channel c;
      c.name = mk.name + "_" + q.axes[a];
      c.simulated = "marker " + mk.name + " " + q.axes[a];
      c.file_column = mk.trc;
      c.unit = "m";
      c.marker = mk.name;
      c.marker_axis = static_cast<int>(a);
      id.channels.push_back(c);
    }
}

void read_head_load(TomlTable& t, Identification& id) {
  identify::QuasiStaticInputs& q = id.quasi_static;
  q.load_file = resolve_against_file(t.required_string("file"), id.origin);
  q.load_time_column = t.string("time_column").value_or(q.load_time_column);
  q.force_x_column = t.string("force_x").value_or(q.force_x_column);
  q.force_y_column = t.string("force_y").value_or(q.force_y_column);
  q.torque_z_column = t.string("torque_z").value_or(q.torque_z_column);
  q.force_unit = t.string("force_unit").value_or("");
  if (!q.force_unit.empty() && q.force_unit != "N") t.fail("force_unit", "\"" + q.force_unit + "\" is not N");
  q.torque_unit = t.string("torque_unit").value_or("");
  if (!q.torque_unit.empty() && q.torque_unit != "N*m" && q.torque_unit != "N*mm")
    t.fail("torque_unit", "\"" + q.torque_unit + "\" is not N*m or N*mm");
  if (!t.has("frame")) t.fail("frame", "is required: \"head\" (components in the head body frame, a load cell on the skull) or \"ground\"");
  q.load_frame = t.required_string("frame");
  if (q.load_frame != "head" && q.load_frame != "ground") t.fail("frame", "\"" + q.load_frame + "\" is not head or ground");
  q.load_point_m = three_numbers(t, "point_m", "is required: [x, y, z] of the point of application in the head body frame (m)");
  t.reject_unknown_keys();
}

void read_fixed_base(TomlTable& t, Identification& id) {
  id.quasi_static.fixed_base_pose = three_numbers(t, "pose", "is required: [x (m), y (m), pitch (rad)] of the torso in the marker (lab) frame");
  t.reject_unknown_keys();
}

void read_quasi_static(TomlTable& root, Identification& id) {
  auto markers = root.table("markers");
  if (!markers) root.fail("markers", "is required by objective type = \"markers\" (the measured head markers, a TRC file)");
  read_markers(*markers, id);
  auto load = root.table("head_load");
  if (!load) root.fail("head_load", "is required by objective type = \"markers\" (the measured head load)");
  read_head_load(*load, id);
  if (auto fixed = root.table("fixed_base")) {
    if (!id.base_motion_file.empty()) fixed->fail("pose", "give [base_motion] or [fixed_base], not both");
    read_fixed_base(*fixed, id);
  } else if (id.base_motion_file.empty()) {
    root.fail("fixed_base", "is required by objective type = \"markers\" without [base_motion]: the torso's pose in the marker frame");
  }
  if (root.has("data")) root.fail("data", "objective type = \"markers\" compares markers ([markers]), not IMU channels");
}

identify::FreeParameter read_parameter(TomlTable& t) {
  identify::FreeParameter p;
  p.name = t.required_string("name");
  p.lower = t.required_number("lower");
  p.upper = t.required_number("upper");
  if (!std::isfinite(p.lower) || !std::isfinite(p.upper) || !(p.lower < p.upper))
    t.fail("upper", "lower (" + toml_number(p.lower) + ") must be below upper (" + toml_number(p.upper) + ")");
  p.starts = t.numbers("starts").value_or(std::vector<double>{});
  if (p.starts.empty()) t.fail("starts", "is required: one or more starting values");
  for (double s : p.starts)
    if (!(s >= p.lower && s <= p.upper))
      t.fail("starts", "start " + toml_number(s) + " lies outside the bounds [" + toml_number(p.lower) + ", " +
                           toml_number(p.upper) + "]");
  if (t.has("sd")) p.sd = positive(t, "sd", 0);
  t.reject_unknown_keys();
  return p;
}

void read_fit(TomlTable& t, Identification& id) {
  identify::FitOptions& f = id.fit;
  const double max_iterations = positive(t, "max_iterations", f.max_iterations);
  // Whole and within int before the conversion (a larger double converted to int is undefined).
  if (max_iterations != std::floor(max_iterations) || max_iterations > std::numeric_limits<int>::max())
    t.fail("max_iterations", "must be a whole number from 1 to " + std::to_string(std::numeric_limits<int>::max()) +
                                 ", not " + toml_number(max_iterations));
  f.max_iterations = static_cast<int>(max_iterations);
  f.function_tolerance = positive(t, "function_tolerance", f.function_tolerance);
  f.parameter_tolerance = positive(t, "parameter_tolerance", f.parameter_tolerance);
  f.gradient_tolerance = positive(t, "gradient_tolerance", f.gradient_tolerance);
  f.central_differences = t.boolean("central_differences").value_or(f.central_differences);
  f.relative_step = positive(t, "relative_step", f.relative_step);
  const double threads = t.number("threads").value_or(0);
  if (!(threads >= 0) || threads != std::floor(threads) || threads > std::numeric_limits<int>::max())
    t.fail("threads", "must be a whole number ≥ 0 (0 = every core), not " + toml_number(threads));
  f.threads = static_cast<int>(threads);
  t.reject_unknown_keys();
}

void read_sensitivity(TomlTable& t, Identification& id) {
  identify::SensitivityOptions& s = id.sensitivity;
  const std::string kind = t.string("kind").value_or("standard_score");
  if (kind == "standard_score") s.kind = identify::SweepKind::kStandardScore;
  else if (kind == "percent") s.kind = identify::SweepKind::kPercent, s.steps = {-20, -10, 0, 10, 20};
  else t.fail("kind", "\"" + kind + "\" is not standard_score (μ ± 2σ) or percent (±10 %, ±20 %)");
  if (auto st = t.numbers("steps")) s.steps = *st;
  if (s.steps.empty()) t.fail("steps", "must not be empty");
  s.parameters = t.strings("parameters").value_or(std::vector<std::string>{});
  t.reject_unknown_keys();
}

// A number of the synthetic recipe: required, as every one is the file's own [assumption]
// (identify/identification.h); `positive` or ≥ 0, finite.
double recipe_number(TomlTable& t, const std::string& key, bool positive) {
  const std::optional<double> v = t.number(key);
  if (!v) t.fail(key, "is required: the [synthetic] recipe states every number it uses (docs/identification.md)");
  if (!std::isfinite(*v) || (positive ? !(*v > 0) : !(*v >= 0)))
    t.fail(key, std::string("must be a ") + (positive ? "positive" : "non-negative") + " number, not " + toml_number(*v));
  return *v;
}

// A phase or signed factor of the recipe: required, finite.
double recipe_real(TomlTable& t, const std::string& key) {
  const std::optional<double> v = t.number(key);
  if (!v) t.fail(key, "is required: the [synthetic] recipe states every number it uses (docs/identification.md)");
  if (!std::isfinite(*v)) t.fail(key, "must be a finite number, not " + toml_number(*v));
  return *v;
}

void read_synthetic(TomlTable& t, Identification& id) {
  identify::SyntheticRecipe& r = id.synthetic;
  r.present = true;
  r.truth = assignments(t, "truth");
  r.rate_hz = recipe_number(t, "rate_hz", true);
  const double seed = recipe_number(t, "seed", false);
  if (seed != std::floor(seed) || seed > 9.007e15) t.fail("seed", "must be a whole number ≥ 0");
  r.seed = static_cast<unsigned long long>(seed);
  r.noise_sd = t.numbers("noise_sd").value_or(std::vector<double>{});
  for (double s : r.noise_sd)
    if (!(s >= 0)) t.fail("noise_sd", "must be ≥ 0");
  if (!r.noise_sd.empty() && r.noise_sd.size() != id.channels.size())
    t.fail("noise_sd", "needs one value per channel (" + std::to_string(id.channels.size()) + ")");
  r.duration_s = recipe_number(t, "duration_s", true);
  if (id.objective != identify::ObjectiveKind::kMarkerDistance) {  // the base-motion shake
    r.frequency_hz = recipe_number(t, "frequency_hz", true);
    r.amplitude_m = recipe_number(t, "amplitude_m", true);
    r.second_harmonic = recipe_real(t, "second_harmonic");
    r.second_harmonic_phase_rad = recipe_real(t, "second_harmonic_phase_rad");
    r.y_amplitude_ratio = recipe_real(t, "y_amplitude_ratio");
    r.pitch_amplitude_rad = recipe_real(t, "pitch_amplitude_rad");
    r.pitch_phase_rad = recipe_real(t, "pitch_phase_rad");
    r.ramp_s = recipe_number(t, "ramp_s", true);
    r.base_noise_m = recipe_number(t, "base_noise_m", false);
  } else {
    r.marker_noise_m = recipe_number(t, "marker_noise_m", false);
  }
  r.load_time_s = t.numbers("load_time_s").value_or(std::vector<double>{});
  for (auto [key, list] : {std::pair{"load_force_x_N", &r.load_force_x_N}, std::pair{"load_force_y_N", &r.load_force_y_N},
                           std::pair{"load_torque_z_Nm", &r.load_torque_z_Nm}}) {
    *list = t.numbers(key).value_or(std::vector<double>{});
    if (list->empty()) list->assign(r.load_time_s.size(), 0.0);
    if (list->size() != r.load_time_s.size()) t.fail(key, "needs one value per load_time_s entry");
  }
  t.string("note");
  t.reject_unknown_keys();
}

}  // namespace

Identification parse_identification(const std::string& text, const std::string& origin) {
  toml::table doc = parse_toml(text, origin);
  TomlTable root(doc, origin, "");
  root.expect_format("ahtsim-identify/1");
  Identification id;
  id.origin = origin;
  id.name = root.required_string("name");
  root.string("description");
  id.model = resolve_model_reference(root.required_string("model"), origin);
  id.sets = assignments(root, "set");
  if (auto t = root.table("solver")) read_solver(*t, id);
  if (auto t = root.table("objective")) read_objective(*t, id);
  const bool markers = id.objective == identify::ObjectiveKind::kMarkerDistance;
  auto base = root.table("base_motion");
  if (!base && !markers) root.fail("base_motion", "is required: the measured torso motion that drives the simulation");
  if (base) read_base_motion(*base, id);
  if (markers) {
    read_quasi_static(root, id);
  } else {
    auto data = root.table("data");
    if (!data) root.fail("data", "is required: the measured sensor channels");
    read_data(*data, id);
  }
  auto window = root.table("window");
  if (!window) root.fail("window", "is required ([window] start_s, end_s)");
  id.window_start_s = window->required_number("start_s");
  id.window_end_s = window->required_number("end_s");
  if (!(id.window_end_s > id.window_start_s)) window->fail("end_s", "must be after start_s");
  window->reject_unknown_keys();
  for (TomlTable& t : root.tables("parameters")) {
    id.parameters.push_back(read_parameter(t));
    for (size_t j = 0; j + 1 < id.parameters.size(); ++j)
      if (id.parameters[j].name == id.parameters.back().name) t.fail("name", "parameter '" + id.parameters.back().name + "' is listed twice");
  }
  if (id.parameters.empty()) root.fail("parameters", "at least one [[parameters]] to fit is required");
  const int starts = id.starts();
  for (size_t i = 0; i < id.parameters.size(); ++i) {
    const size_t n = id.parameters[i].starts.size();
    if (n != 1 && static_cast<int>(n) != starts)
      throw Error(origin + ": parameters[" + std::to_string(i) + "] (" + id.parameters[i].name + "): " + std::to_string(n) +
                  " starts, but another parameter has " + std::to_string(starts) + " (give one value or as many as the others)");
  }
  if (auto t = root.table("fit")) read_fit(*t, id);
  if (auto t = root.table("sensitivity")) read_sensitivity(*t, id);
  if (auto t = root.table("synthetic")) read_synthetic(*t, id);
  root.reject_unknown_keys();
  return id;
}

identify::FreeParameter read_free_parameter(TomlTable& t) { return read_parameter(t); }

void read_fit_section(TomlTable& t, identify::FitOptions& fit) {
  Identification id;
  id.fit = fit;
  read_fit(t, id);
  fit = id.fit;
}

Identification read_identification_file(const std::string& path) {
  return parse_identification(read_text_file(path), path);
}

}  // namespace ahtsim::io
