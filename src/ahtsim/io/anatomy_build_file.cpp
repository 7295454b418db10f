#include "ahtsim/io/anatomy_build_file.h"

#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/anatomy/registration.h"
#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/mesh_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/toml_table.h"

namespace ahtsim::io {
namespace {

constexpr const char* kFormat = "ahtsim-anatomy-build/1";
namespace fs = std::filesystem;
using anatomy::Landmarks;

Eigen::Vector3d vector3(TomlTable& t, const std::string& key, const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) t.fail(key, "must be an array of three numbers");
  Eigen::Vector3d v;
  for (size_t i = 0; i < 3; ++i) {
    const auto x = (*a)[i].value<double>();
    if (!x) t.fail(key, "must be an array of three numbers");
    v[static_cast<int>(i)] = *x;
  }
  return v;
}

/// A number, or { value = number, source = "…" } (the source is returned through `source`).
std::optional<double> sourced_number(TomlTable& t, const std::string& key, std::string& source) {
  const toml::node* n = t.node(key);
  if (!n) return std::nullopt;
  if (const toml::table* tab = n->as_table()) {
    TomlTable sub(*tab, t.origin(), t.path() + "." + key);
    source = sub.string("source").value_or("");
    const double v = sub.required_number("value");
    sub.reject_unknown_keys();
    return v;
  }
  if (auto v = n->value<double>()) return *v;
  t.fail(key, "must be a number or { value = …, source = \"…\" }");
}

anatomy::RigidTransform placement(TomlTable& bone) {
  auto p = bone.table("placement");
  if (!p) return anatomy::RigidTransform::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), angles = Eigen::Vector3d::Zero();
  if (const toml::node* n = p->node("position_m")) position = vector3(*p, "position_m", *n);
  if (const toml::node* n = p->node("orientation_rad")) angles = vector3(*p, "orientation_rad", *n);
  p->reject_unknown_keys();
  return anatomy::placement_from_translation_euler(position, angles);
}

/// Landmarks in mesh units → × scale → placed in the common frame.
Landmarks landmarks(TomlTable& bone, const std::optional<anatomy::TriangleMesh>& mesh_in_file_frame,
                    double scale, const anatomy::RigidTransform& place, std::string& description) {
  Landmarks out;
  auto t = bone.table("landmarks");
  if (!t) bone.fail("landmarks", "is required (named points or mesh vertices)");
  std::ostringstream d;
  for (const std::string& name : t->keys()) {
    const toml::node* n = t->node(name);
    Eigen::Vector3d x;
    if (const toml::table* tab = n->as_table()) {
      TomlTable v(*tab, t->origin(), t->path() + "." + name);
      std::vector<int64_t> idx;
      if (auto i = tab->get_as<int64_t>("vertex")) idx.push_back(i->get());
      if (const toml::node* arr = v.node("vertices")) {
        const toml::array* a = arr->as_array();
        if (!a || a->empty()) v.fail("vertices", "must be a non-empty array of vertex indices");
        for (const auto& e : *a) {
          auto i = e.value<int64_t>();
          if (!i) v.fail("vertices", "must be integers (0-based vertex indices)");
          idx.push_back(*i);
        }
      }
      v.node("vertex");
      v.reject_unknown_keys();
      if (idx.empty()) t->fail(name, "needs `vertex = N` or `vertices = [...]`");
      if (!mesh_in_file_frame) t->fail(name, "refers to mesh vertices, but the bone has no mesh");
      x.setZero();
      for (int64_t i : idx) {
        if (i < 0 || i >= mesh_in_file_frame->vertex_count())
          t->fail(name, fmt::format("vertex {} is out of range (the mesh has {} vertices, 0-based)", i,
                                    mesh_in_file_frame->vertex_count()));
        x += mesh_in_file_frame->vertices_m.col(i);  // already × scale
      }
      x /= static_cast<double>(idx.size());
      d << name << " = mean of vertices";
      for (int64_t i : idx) d << " " << i;
      d << "; ";
    } else {
      x = scale * vector3(*t, name, *n);
      d << name << " = point; ";
    }
    out[name] = place * x;
  }
  description = d.str();
  return out;
}

BoneInput read_bone(TomlTable& b, const fs::path& dir) {
  BoneInput in;
  anatomy::BoneSpec& s = in.spec;
  s.name = b.required_string("name");
  const double scale = b.number("mesh_scale").value_or(1.0);
  const anatomy::RigidTransform place = placement(b);
  std::optional<anatomy::TriangleMesh> raw;
  if (auto mesh = b.string("mesh")) {
    const fs::path p = fs::path(*mesh).is_absolute() ? fs::path(*mesh) : dir / *mesh;
    in.mesh_path = p.lexically_normal().string();
    check_mesh_scale(in.mesh_path, scale);
    std::error_code ec;  // a path the system cannot look up (too long, say) is not found, not an exception
    if (!fs::exists(p, ec) || ec)
      b.fail("mesh", fmt::format("file '{}' not found (resolved to '{}')", *mesh, in.mesh_path));
    raw = read_mesh(in.mesh_path, scale);
    s.mesh = anatomy::transformed(*raw, place);
  }
  const std::string rule = b.string("frame").value_or("vertebra");
  const auto r = anatomy::frame_rule_from_string(rule);
  if (!r) b.fail("frame", "'" + rule + "' is unknown (vertebra, atlas, atlas_infant, skull, skull_infant)");
  s.frame_rule = *r;
  const std::string method = b.string("inertia").value_or("mesh_volume");
  const auto m = anatomy::inertia_method_from_string(method);
  if (!m) b.fail("inertia", "'" + method + "' is unknown (mesh_volume, point_cloud, elliptic_cylinder, cylinder, box)");
  s.inertia = *m;
  std::string density_source, mass_source;
  s.density_kg_per_m3 = sourced_number(b, "density_kg_per_m3", density_source).value_or(0.0);
  s.mass_kg = sourced_number(b, "mass_kg", mass_source).value_or(0.0);
  if (!(s.density_kg_per_m3 > 0) && !(s.mass_kg > 0))
    b.fail("mass_kg", "give a positive mass_kg or density_kg_per_m3");
  in.mass_source = s.mass_kg > 0 ? mass_source : density_source;
  if (const toml::node* n = b.node("shape_m")) s.shape_m = vector3(b, "shape_m", *n);
  s.allow_open_mesh = b.boolean("allow_open_mesh").value_or(false);
  s.landmarks = landmarks(b, raw, scale, place, in.landmark_source);
  if (!in.mesh_path.empty())
    in.landmark_source = "on " + fs::path(in.mesh_path).filename().string() + ": " + in.landmark_source;
  b.string("source");
  b.reject_unknown_keys();
  return in;
}

std::optional<anatomy::ScalingInput> read_scaling(TomlTable& root) {
  auto t = root.table("scaling");
  if (!t) return std::nullopt;
  anatomy::ScalingInput in;
  in.equal_stretch = t->boolean("equal_stretch").value_or(true);
  if (auto m = t->table("measured")) {
    for (const std::string& bone : m->keys()) {
      auto bt = m->table(bone);
      for (const std::string& name : bt->keys()) in.measured[bone][name] = vector3(*bt, name, *bt->node(name));
      bt->reject_unknown_keys();
    }
    m->reject_unknown_keys();
  }
  t->reject_unknown_keys();
  return in;
}

toml::array vec_array(const Eigen::Vector3d& v) { return toml::array{v.x(), v.y(), v.z()}; }
toml::array vec_array(const Vec3& v) { return toml::array{v[0], v[1], v[2]}; }

std::string mass_source_text(const BoneInput& in, const anatomy::BuiltBone& b) {
  std::string s = b.mass.source + ", in the ISB " + anatomy::to_string(in.spec.frame_rule) + " frame";
  if (!in.mass_source.empty())
    s += (in.spec.mass_kg > 0 ? "; mass: " : "; density: ") + in.mass_source;
  return s;
}

toml::table body_table(const BoneInput& in, const anatomy::BuiltBone& b) {
  const std::string src = mass_source_text(in, b);
  const Eigen::Matrix3d& I = b.mass.inertia_kgm2;
  toml::table t{{"name", b.name},
                {"source", "built by ahtsim anatomy build from " + (in.mesh_path.empty() ? std::string("primitives") : in.mesh_path)},
                {"mass_kg", toml::table{{"value", b.mass.mass_kg}, {"source", src}}},
                {"com_m", toml::table{{"value", vec_array(b.mass.com_m)}, {"source", src}}},
                {"inertia_kgm2", toml::table{{"Ixx", I(0, 0)}, {"Iyy", I(1, 1)}, {"Izz", I(2, 2)},
                                             {"Ixy", I(0, 1)}, {"Ixz", I(0, 2)}, {"Iyz", I(1, 2)},
                                             {"source", src}}}};
  return t;
}

toml::table joint_table(const anatomy::BuiltJoint& j, const BoneInput& parent, const BoneInput& child,
                        bool projected, std::optional<double> stretch) {
  std::ostringstream s;
  s << "FSU " << j.parent << "-" << j.child << " from landmarks (" << parent.spec.name << ": "
    << parent.landmark_source << child.spec.name << ": " << child.landmark_source
    << "ISB frames, SPEC §10); child in parent t = [" << j.fsu.translation_m.transpose()
    << "] m, X-Y-Z angles [" << j.fsu.euler_xyz_rad.transpose() << "] rad; centre halfway between origins";
  if (projected) s << "; sagittal projection (dropped t_z and the x, y rotations)";
  if (stretch) s << "; axial stretch " << *stretch << " m (least squares, SPEC §10)";
  const Joint& J = j.joint;
  toml::table coord{{"name", J.coordinates.at(0).name}, {"axis", "rotation_z"}};
  return toml::table{
      {"name", J.name},
      {"source", s.str()},
      {"parent", J.parent},
      {"child", J.child},
      {"frame_in_parent", toml::table{{"position_m", vec_array(J.frame_in_parent.position_m)},
                                      {"orientation_rad", vec_array(J.frame_in_parent.orientation_rad)}}},
      {"frame_in_child", toml::table{{"position_m", vec_array(J.frame_in_child.position_m)},
                                     {"orientation_rad", vec_array(J.frame_in_child.orientation_rad)}}},
      {"coordinates", toml::array{coord}}};
}

void prepend(toml::table& doc, const std::string& key, std::vector<toml::table> items, const std::string& origin) {
  toml::node* n = doc.get(key);
  if (!n) {
    doc.insert(key, toml::array{});
    n = doc.get(key);
  }
  toml::array* a = n->as_array();
  if (!a) throw Error(origin + ": '" + key + "' must be an array of tables ([[" + key + "]])");
  for (size_t i = 0; i < items.size(); ++i) a->insert(a->begin() + static_cast<long>(i), std::move(items[i]));
}

}  // namespace

AnatomyBuildInput read_anatomy_build_input(const std::string& path) {
  const toml::table doc = parse_toml(read_text_file(path), path);
  TomlTable root(doc, path, "");
  root.expect_format(kFormat);
  AnatomyBuildInput in;
  in.origin = path;
  in.options.sagittal_projection = root.boolean("sagittal_projection").value_or(true);
  const fs::path dir = fs::path(path).parent_path();
  for (TomlTable& b : root.tables("bones")) in.bones.push_back(read_bone(b, dir));
  if (in.bones.size() < 2) root.fail("bones", "needs at least two [[bones]] (from the base up)");
  in.scaling = read_scaling(root);
  return in;
}

AnatomyBuildResult build_model_from_file(const std::string& path) {
  const AnatomyBuildInput in = read_anatomy_build_input(path);
  std::vector<anatomy::BoneSpec> specs;
  for (const BoneInput& b : in.bones) specs.push_back(b.spec);
  AnatomyBuildResult out;
  out.build = anatomy::build_anatomy(specs, in.options);
  if (in.scaling)
    out.scaling = anatomy::fit_axial_stretch(out.build, in.bones.front().spec.frame_rule, *in.scaling);

  toml::table doc = parse_toml(read_text_file(path), path);
  for (const char* key : {"bones", "scaling", "sagittal_projection"}) doc.erase(key);
  doc.insert_or_assign("format", "ahtsim-model/1");
  std::vector<toml::table> bodies, joints;
  for (size_t i = 0; i < in.bones.size(); ++i) bodies.push_back(body_table(in.bones[i], out.build.bones[i]));
  for (size_t i = 0; i < out.build.joints.size(); ++i)
    joints.push_back(joint_table(out.build.joints[i], in.bones[i], in.bones[i + 1], in.options.sagittal_projection,
                                 out.scaling ? std::optional<double>(out.scaling->stretch_m[i]) : std::nullopt));
  prepend(doc, "bodies", std::move(bodies), path);
  prepend(doc, "joints", std::move(joints), path);
  out.model = parse_model_table(doc, path + " (assembled model)");
  return out;
}

}  // namespace ahtsim::io
