#include "ahtsim/io/model_file.h"

#include <functional>
#include <iostream>
#include <sstream>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/embedded_files.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/io/toml_table.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"

namespace ahtsim::io {
namespace {

constexpr const char* kFormat = "ahtsim-model/1";

// ---------------------------------------------------------------- reading
struct Reader {
  Model& m;
  // Field path -> parameter name, resolved into Parameter::targets at the end.
  std::vector<std::pair<std::string, std::string>> refs;
  std::vector<std::pair<std::string, std::string>> ref_where;  // path -> "file:line: key"

  void note_source(TomlTable& t, const std::string& path) {
    if (auto s = t.string("source")) m.sources[path] = *s;
  }

  // An element of the array of tables `section`: reads its name and source; returns its path
  // `section.name`.
  std::string named(TomlTable& t, const std::string& section, std::string& name) {
    name = t.required_string("name");
    const std::string path = section + "." + name;
    note_source(t, path);
    return path;
  }

  // One scalar element: number, parameter name, or {value, source}.
  void element(TomlTable& t, const std::string& key, const toml::node& n,
               const std::string& path, double& out) {
    if (n.is_floating_point()) {
      out = n.as_floating_point()->get();
    } else if (n.is_integer()) {
      out = static_cast<double>(n.as_integer()->get());
    } else if (n.is_string()) {
      refs.emplace_back(path, n.as_string()->get());
      ref_where.emplace_back(path, t.where(key));
    } else if (n.is_table()) {
      TomlTable sub(*n.as_table(), t.origin(), t.path() + "." + key);
      const toml::node* v = sub.node("value");
      if (!v) sub.fail("value", "is required in a {value, source} table");
      element(sub, "value", *v, path, out);
      note_source(sub, path);
      sub.reject_unknown_keys();
    } else {
      t.fail(key, "must be a number, a parameter name, or { value = ..., source = \"...\" }");
    }
  }

  void scalar(TomlTable& t, const std::string& key, const std::string& path, double& out) {
    if (const toml::node* n = t.node(key)) element(t, key, *n, path, out);
  }

  // The scalar `key` of table t, whose field path is `prefix.key` (the usual case).
  void field(TomlTable& t, const std::string& prefix, const char* key, double& out) {
    scalar(t, key, prefix + "." + key, out);
  }

  void vec(TomlTable& t, const std::string& key, const std::string& path, Vec3& out) {
    const toml::node* n = t.node(key);
    if (!n) return;
    if (n->is_table()) {
      TomlTable sub(*n->as_table(), t.origin(), t.path() + "." + key);
      note_source(sub, path);
      const toml::node* v = sub.node("value");
      if (!v) sub.fail("value", "is required in a {value, source} table");
      vec_array(sub, "value", *v, path, out);
      sub.reject_unknown_keys();
    } else {
      vec_array(t, key, *n, path, out);
    }
  }

  void vec_array(TomlTable& t, const std::string& key, const toml::node& n,
                 const std::string& path, Vec3& out) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) t.fail(key, "must be an array of three numbers");
    for (int i = 0; i < 3; ++i)
      element(t, key, (*a)[i], path + "[" + std::to_string(i) + "]", out[i]);
  }

  void frame(TomlTable& t, const std::string& key, const std::string& path, FrameOffset& f) {
    auto sub = t.table(key);
    if (!sub) return;
    note_source(*sub, path);
    vec(*sub, "position_m", path + ".position_m", f.position_m);
    vec(*sub, "orientation_rad", path + ".orientation_rad", f.orientation_rad);
    sub->reject_unknown_keys();
  }

  void parameters(TomlTable& root) {
    auto ps = root.table("parameters");
    if (!ps) return;
    for (const auto& key : ps->keys()) {
      auto t = ps->table(key);
      Parameter p;
      p.name = key;
      p.value = t->required_number("value");
      p.unit = t->string("unit").value_or("");
      p.source = t->string("source").value_or("");
      p.description = t->string("description").value_or("");
      if (auto sd = t->number("sd")) p.standard_deviation = *sd;
      t->reject_unknown_keys();
      m.parameters.push_back(std::move(p));
    }
  }

  void bodies(TomlTable& root) {
    for (auto& t : root.tables("bodies")) {
      Body b;
      const std::string p = named(t, "bodies", b.name);
      if (!t.has("mass_kg")) t.fail("mass_kg", "is required");
      field(t, p, "mass_kg", b.mass_kg);
      vec(t, "com_m", p + ".com_m", b.com_m);
      auto in = t.table("inertia_kgm2");
      if (!in) t.fail("inertia_kgm2", "is required: { Ixx = ..., Iyy = ..., Izz = ... }");
      note_source(*in, p + ".inertia_kgm2");
      static const char* kKeys[6] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
      for (int i = 0; i < 6; ++i) {
        if (i < 3 && !in->has(kKeys[i])) in->fail(kKeys[i], "is required");
        scalar(*in, kKeys[i], p + ".inertia_kgm2." + kKeys[i], b.inertia_kgm2[i]);
      }
      in->reject_unknown_keys();
      t.reject_unknown_keys();
      m.bodies.push_back(std::move(b));
    }
  }

  void joints(TomlTable& root) {
    for (auto& t : root.tables("joints")) {
      Joint j;
      const std::string p = named(t, "joints", j.name);
      j.parent = t.required_string("parent");
      j.child = t.required_string("child");
      frame(t, "frame_in_parent", p + ".frame_in_parent", j.frame_in_parent);
      frame(t, "frame_in_child", p + ".frame_in_child", j.frame_in_child);
      for (auto& c : t.tables("coordinates")) {
        Coordinate q;
        q.name = c.required_string("name");
        const std::string a = c.required_string("axis");
        auto axis = axis_from_string(a);
        if (!axis)
          c.fail("axis", "\"" + a + "\" is not one of rotation_x, rotation_y, rotation_z, "
                          "translation_x, translation_y, translation_z");
        q.axis = *axis;
        const std::string qp = p + ".coordinates." + q.name;
        note_source(c, qp);
        field(c, qp, "default_value", q.default_value);
        field(c, qp, "default_speed", q.default_speed);
        field(c, qp, "range_min", q.range_min);
        field(c, qp, "range_max", q.range_max);
        c.reject_unknown_keys();
        j.coordinates.push_back(std::move(q));
      }
      t.reject_unknown_keys();
      m.joints.push_back(std::move(j));
    }
  }

  void laws(TomlTable& root) {
    for (auto& t : root.tables("laws")) {
      JointLaw l;
      const std::string p = named(t, "laws", l.name);
      l.coordinate = t.required_string("coordinate");
      const std::string type = t.required_string("type");
      if (type == "exponential") {
        ExponentialLaw e;
        const char* req[] = {"k_extension_Nm", "B_extension_per_rad", "k_flexion_Nm", "B_flexion_per_rad"};
        for (const char* k : req)
          if (!t.has(k)) t.fail(k, "is required for an exponential law");
        field(t, p, "k_extension_Nm", e.k_extension_Nm);
        field(t, p, "B_extension_per_rad", e.B_extension_per_rad);
        field(t, p, "k_flexion_Nm", e.k_flexion_Nm);
        field(t, p, "B_flexion_per_rad", e.B_flexion_per_rad);
        field(t, p, "zero_angle_rad", e.zero_angle_rad);
        field(t, p, "blend_half_width_rad", e.blend_half_width_rad);
        field(t, p, "damping_Nms_per_rad", e.damping_Nms_per_rad);
        l.law = e;
      } else if (type == "linear") {
        LinearLaw lin;
        if (!t.has("stiffness_Nm_per_rad")) t.fail("stiffness_Nm_per_rad", "is required for a linear law");
        field(t, p, "stiffness_Nm_per_rad", lin.stiffness_Nm_per_rad);
        field(t, p, "zero_angle_rad", lin.zero_angle_rad);
        field(t, p, "damping_Nms_per_rad", lin.damping_Nms_per_rad);
        l.law = lin;
      } else {
        t.fail("type", "\"" + type + "\" is not a joint law (exponential, linear)");
      }
      t.reject_unknown_keys();
      m.laws.push_back(std::move(l));
    }
  }

  void surfaces(TomlTable& root) {
    for (auto& t : root.tables("surfaces")) {
      ContactSurface s;
      const std::string p = named(t, "surfaces", s.name);
      s.body = t.required_string("body");
      const std::string shape = t.required_string("shape");
      if (shape == "sphere") {
        s.shape = ShapeKind::kSphere;
        if (!t.has("radius_m")) t.fail("radius_m", "is required for a sphere");
      } else if (shape == "half_space") {
        s.shape = ShapeKind::kHalfSpace;
      } else {
        t.fail("shape", "\"" + shape + "\" is not a contact shape (sphere, half_space)");
      }
      field(t, p, "radius_m", s.radius_m);
      frame(t, "frame", p + ".frame", s.frame);
      if (!t.has("stiffness_Pa")) t.fail("stiffness_Pa", "is required");
      field(t, p, "stiffness_Pa", s.stiffness_Pa);
      field(t, p, "dissipation_s_per_m", s.dissipation_s_per_m);
      field(t, p, "static_friction", s.static_friction);
      field(t, p, "dynamic_friction", s.dynamic_friction);
      field(t, p, "viscous_friction_s_per_m", s.viscous_friction_s_per_m);
      t.reject_unknown_keys();
      m.surfaces.push_back(std::move(s));
    }
  }

  void pairs(TomlTable& root) {
    for (auto& t : root.tables("pairs")) {
      ContactPair pr;
      named(t, "pairs", pr.name);
      auto s = t.strings("surfaces");
      if (!s || s->size() != 2) t.fail("surfaces", "must name exactly two contact surfaces");
      pr.surface1 = (*s)[0];
      pr.surface2 = (*s)[1];
      t.reject_unknown_keys();
      m.pairs.push_back(std::move(pr));
    }
  }

  void sensors(TomlTable& root) {
    for (auto& t : root.tables("imus")) {
      Imu s;
      const std::string p = named(t, "imus", s.name);
      s.body = t.required_string("body");
      frame(t, "frame", p + ".frame", s.frame);
      field(t, p, "accelerometer_range_mps2", s.accelerometer_range_mps2);
      t.reject_unknown_keys();
      m.imus.push_back(std::move(s));
    }
    for (auto& t : root.tables("markers")) {
      Marker k;
      const std::string p = named(t, "markers", k.name);
      k.body = t.required_string("body");
      vec(t, "position_m", p + ".position_m", k.position_m);
      t.reject_unknown_keys();
      m.markers.push_back(std::move(k));
    }
  }

  void resolve_refs() {
    for (size_t i = 0; i < refs.size(); ++i) {
      Parameter* p = nullptr;
      for (auto& q : m.parameters)
        if (q.name == refs[i].second) p = &q;
      if (!p)
        throw Error(ref_where[i].second + ": \"" + refs[i].second +
                    "\" is not a parameter of this model (see [parameters])");
      p->targets.push_back(refs[i].first);
    }
    apply_parameters(m);
  }
};

// ---------------------------------------------------------------- writing
struct Writer {
  const Model& m;
  std::ostringstream out;

  std::string element(const std::string& path, double v) const {
    if (const Parameter* p = binding_of(m, path)) return toml_string(p->name);
    return toml_number(v);
  }
  std::string with_source(const std::string& path, const std::string& value) const {
    auto it = m.sources.find(path);
    if (it == m.sources.end()) return value;
    return "{ value = " + value + ", source = " + toml_string(it->second) + " }";
  }
  std::string scalar(const std::string& path, double v) const {
    return with_source(path, element(path, v));
  }
  std::string vec(const std::string& path, const Vec3& v) const {
    std::string s = "[";
    for (int i = 0; i < 3; ++i)
      s += (i ? ", " : "") + element(path + "[" + std::to_string(i) + "]", v[i]);
    return with_source(path, s + "]");
  }
  bool is_plain(const std::string& path) const {
    return !binding_of(m, path) && !m.sources.count(path);
  }
  void line(const std::string& key, const std::string& value) { out << key << " = " << value << "\n"; }
  // The line `key = value` of the field at path `prefix.key`; opt_field leaves it out when it
  // holds its default, unbound and without a source.
  void field_line(const std::string& prefix, const std::string& key, double v) {
    line(key, scalar(prefix + "." + key, v));
  }
  void opt_field(const std::string& prefix, const std::string& key, double v, double dflt) {
    const std::string path = prefix + "." + key;
    if (v != dflt || !is_plain(path)) line(key, scalar(path, v));
  }
  void source_of(const std::string& path) {
    auto it = m.sources.find(path);
    if (it != m.sources.end()) line("source", toml_string(it->second));
  }
  std::string frame(const std::string& path, const FrameOffset& f) const {
    std::string s = "{ position_m = " + vec(path + ".position_m", f.position_m);
    bool zero = f.orientation_rad == Vec3{0, 0, 0};
    bool plain = true;
    for (int i = 0; i < 3; ++i) plain = plain && is_plain(path + ".orientation_rad[" + std::to_string(i) + "]");
    plain = plain && is_plain(path + ".orientation_rad");
    if (!zero || !plain) s += ", orientation_rad = " + vec(path + ".orientation_rad", f.orientation_rad);
    auto it = m.sources.find(path);
    if (it != m.sources.end()) s += ", source = " + toml_string(it->second);
    return s + " }";
  }

  std::string run() {
    out << "# ahtsim model file (format " << kFormat << "); see docs/model-format.md\n";
    line("format", toml_string(kFormat));
    line("name", toml_string(m.name));
    if (!m.description.empty()) line("description", toml_string(m.description));
    line("base_body", toml_string(m.base_body));
    line("head_body", toml_string(m.head_body));
    line("gravity_mps2", vec("gravity_mps2", m.gravity_mps2));
    source_of("");
    out << "\n[initial_state]\n";
    line("settle_duration_s", scalar("initial_state.settle_duration_s", m.initial_state.settle_duration_s));
    for (const auto& p : m.parameters) {
      out << "\n[parameters." << p.name << "]\n";
      line("value", toml_number(p.value));
      if (p.standard_deviation) line("sd", toml_number(*p.standard_deviation));
      if (!p.unit.empty()) line("unit", toml_string(p.unit));
      if (!p.source.empty()) line("source", toml_string(p.source));
      if (!p.description.empty()) line("description", toml_string(p.description));
    }
    for (const auto& b : m.bodies) {
      const std::string p = "bodies." + b.name;
      out << "\n[[bodies]]\n";
      line("name", toml_string(b.name));
      source_of(p);
      field_line(p, "mass_kg", b.mass_kg);
      line("com_m", vec(p + ".com_m", b.com_m));
      static const char* kKeys[6] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
      std::string in = "{ ";
      for (int i = 0; i < 6; ++i) {
        const std::string ip = p + ".inertia_kgm2." + kKeys[i];
        if (i < 3 || b.inertia_kgm2[i] != 0 || !is_plain(ip))
          in += std::string(i ? ", " : "") + kKeys[i] + " = " + scalar(ip, b.inertia_kgm2[i]);
      }
      auto it = m.sources.find(p + ".inertia_kgm2");
      if (it != m.sources.end()) in += ", source = " + toml_string(it->second);
      line("inertia_kgm2", in + " }");
    }
    for (const auto& j : m.joints) {
      const std::string p = "joints." + j.name;
      out << "\n[[joints]]\n";
      line("name", toml_string(j.name));
      source_of(p);
      line("parent", toml_string(j.parent));
      line("child", toml_string(j.child));
      line("frame_in_parent", frame(p + ".frame_in_parent", j.frame_in_parent));
      line("frame_in_child", frame(p + ".frame_in_child", j.frame_in_child));
      for (const auto& c : j.coordinates) {
        const std::string q = p + ".coordinates." + c.name;
        out << "[[joints.coordinates]]\n";
        line("name", toml_string(c.name));
        line("axis", toml_string(to_string(c.axis)));
        source_of(q);
        opt_field(q, "default_value", c.default_value, 0.0);
        opt_field(q, "default_speed", c.default_speed, 0.0);
        opt_field(q, "range_min", c.range_min, Coordinate{}.range_min);
        opt_field(q, "range_max", c.range_max, Coordinate{}.range_max);
      }
    }
    for (const auto& l : m.laws) {
      const std::string p = "laws." + l.name;
      out << "\n[[laws]]\n";
      line("name", toml_string(l.name));
      source_of(p);
      line("coordinate", toml_string(l.coordinate));
      if (auto* e = std::get_if<ExponentialLaw>(&l.law)) {
        line("type", toml_string("exponential"));
        field_line(p, "k_extension_Nm", e->k_extension_Nm);
        field_line(p, "B_extension_per_rad", e->B_extension_per_rad);
        field_line(p, "k_flexion_Nm", e->k_flexion_Nm);
        field_line(p, "B_flexion_per_rad", e->B_flexion_per_rad);
        field_line(p, "zero_angle_rad", e->zero_angle_rad);
        field_line(p, "blend_half_width_rad", e->blend_half_width_rad);
        field_line(p, "damping_Nms_per_rad", e->damping_Nms_per_rad);
      } else {
        const auto& lin = std::get<LinearLaw>(l.law);
        line("type", toml_string("linear"));
        field_line(p, "stiffness_Nm_per_rad", lin.stiffness_Nm_per_rad);
        field_line(p, "zero_angle_rad", lin.zero_angle_rad);
        field_line(p, "damping_Nms_per_rad", lin.damping_Nms_per_rad);
      }
    }
    for (const auto& s : m.surfaces) {
      const std::string p = "surfaces." + s.name;
      out << "\n[[surfaces]]\n";
      line("name", toml_string(s.name));
      source_of(p);
      line("body", toml_string(s.body));
      line("shape", toml_string(s.shape == ShapeKind::kSphere ? "sphere" : "half_space"));
      if (s.shape == ShapeKind::kSphere) field_line(p, "radius_m", s.radius_m);
      line("frame", frame(p + ".frame", s.frame));
      field_line(p, "stiffness_Pa", s.stiffness_Pa);
      field_line(p, "dissipation_s_per_m", s.dissipation_s_per_m);
      opt_field(p, "static_friction", s.static_friction, 0.0);
      opt_field(p, "dynamic_friction", s.dynamic_friction, 0.0);
      opt_field(p, "viscous_friction_s_per_m", s.viscous_friction_s_per_m, 0.0);
    }
    for (const auto& pr : m.pairs) {
      out << "\n[[pairs]]\n";
      line("name", toml_string(pr.name));
      source_of("pairs." + pr.name);
      line("surfaces", "[" + toml_string(pr.surface1) + ", " + toml_string(pr.surface2) + "]");
    }
    for (const auto& s : m.imus) {
      const std::string p = "imus." + s.name;
      out << "\n[[imus]]\n";
      line("name", toml_string(s.name));
      source_of(p);
      line("body", toml_string(s.body));
      line("frame", frame(p + ".frame", s.frame));
      opt_field(p, "accelerometer_range_mps2", s.accelerometer_range_mps2, 0.0);
    }
    for (const auto& k : m.markers) {
      const std::string p = "markers." + k.name;
      out << "\n[[markers]]\n";
      line("name", toml_string(k.name));
      source_of(p);
      line("body", toml_string(k.body));
      line("position_m", vec(p + ".position_m", k.position_m));
    }
    return out.str();
  }
};

}  // namespace

Model parse_model(const std::string& text, const std::string& origin) {
  return parse_model_table(parse_toml(text, origin), origin);
}

Model parse_model_table(const toml::table& doc, const std::string& origin) {
  TomlTable root(doc, origin, "");
  root.expect_format(kFormat);
  Model m;
  Reader r{m, {}, {}};
  m.name = root.required_string("name");
  m.description = root.string("description").value_or("");
  m.base_body = root.required_string("base_body");
  m.head_body = root.required_string("head_body");
  r.note_source(root, "");
  r.vec(root, "gravity_mps2", "gravity_mps2", m.gravity_mps2);
  if (auto is = root.table("initial_state")) {
    r.scalar(*is, "settle_duration_s", "initial_state.settle_duration_s", m.initial_state.settle_duration_s);
    is->reject_unknown_keys();
  }
  r.parameters(root);
  r.bodies(root);
  r.joints(root);
  r.laws(root);
  r.surfaces(root);
  r.pairs(root);
  r.sensors(root);
  root.reject_unknown_keys();
  r.resolve_refs();
  validate(m, origin);
  return m;
}

Model read_model_file(const std::string& path) { return parse_model(read_text_file(path), path); }

std::optional<std::string> toml_cannot_hold(const Model& m) {
  if (!m.expression_forces.empty()) return "expression-based coordinate forces";
  if (!m.limit_forces.empty()) return "coordinate limit forces";
  if (!m.bushings.empty()) return "bushing forces";
  for (const auto& j : m.joints) {
    if (!j.spatial_transform.empty()) return "the general (custom) joint " + j.name;
    for (const auto& q : j.coordinates)
      if (q.locked || q.prescribed || q.clamped) return "the locked, prescribed or clamped coordinate " + q.name;
  }
  return std::nullopt;
}

std::string format_model(const Model& model) {
  if (auto what = toml_cannot_hold(model))
    throw Error("model '" + model.name + "': the ahtsim model format cannot hold " + *what +
                " (yet); write it as an OpenSim model (--format osim)");
  return Writer{model, {}}.run();
}

void write_model_file(const Model& model, const std::string& path) {
  write_file_atomically(path, format_model(model));
}

Model load_model(const std::string& name_or_path) { return load_model(name_or_path, ModelLoadOptions{}); }

bool is_osim_path(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".osim") == 0;
}

Model load_model(const std::string& name_or_path, const ModelLoadOptions& options) {
  if (is_osim_path(name_or_path)) {
    OsimImportOptions o;
    o.base_body = options.base_body;
    o.head_body = options.head_body;
    OsimImport imported = read_osim_file(name_or_path, o);
    if (const std::string w = imported.warning(); !w.empty())
      (options.warnings ? *options.warnings : std::cerr) << name_or_path << ": warning: " << w << "\n";
    return imported.model;
  }
  if (!options.base_body.empty())
    throw Error("--base " + options.base_body + ": only an OpenSim (.osim) model takes a base body option");
  NamedText f = read_shipped_or_file("models", name_or_path, "--model");
  Model m = parse_model(f.text, f.origin);
  if (!options.head_body.empty()) {
    m.head_body = options.head_body;
    validate(m, "--head");
  }
  return m;
}

}  // namespace ahtsim::io
