#include "ahtsim/io/osim/osim_reader.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <map>
#include <set>

#include <Eigen/Geometry>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/osim/osim_annotation.h"
#include "ahtsim/io/osim/osim_parts.h"
#include "ahtsim/model/validate.h"

namespace ahtsim::io {
namespace osim {
namespace {

Eigen::Matrix3d rotation(const Vec3& xyz) {  // body-fixed X-Y-Z
  return (Eigen::AngleAxisd(xyz[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(xyz[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(xyz[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Vec3 xyz_angles(const Eigen::Matrix3d& R) {
  const double b = std::asin(std::max(-1.0, std::min(1.0, R(0, 2))));
  return {std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0))};
}

std::string strip_relative(std::string p) {
  while (p.rfind("../", 0) == 0) p = p.substr(3);
  if (p == "..") p.clear();
  return p;
}

}  // namespace

FrameOffset compose(const FrameOffset& outer, const FrameOffset& inner) {
  if (outer.position_m == Vec3{0, 0, 0} && outer.orientation_rad == Vec3{0, 0, 0}) return inner;  // exact
  if (inner.orientation_rad == Vec3{0, 0, 0} && outer.orientation_rad == Vec3{0, 0, 0})
    return {{outer.position_m[0] + inner.position_m[0], outer.position_m[1] + inner.position_m[1],
             outer.position_m[2] + inner.position_m[2]},
            {0, 0, 0}};
  const Eigen::Matrix3d Ro = rotation(outer.orientation_rad);
  const Eigen::Vector3d p = Eigen::Vector3d(outer.position_m[0], outer.position_m[1], outer.position_m[2]) +
                            Ro * Eigen::Vector3d(inner.position_m[0], inner.position_m[1], inner.position_m[2]);
  if (inner.orientation_rad == Vec3{0, 0, 0}) return {{p[0], p[1], p[2]}, outer.orientation_rad};
  return {{p[0], p[1], p[2]}, xyz_angles(Ro * rotation(inner.orientation_rad))};
}

FrameRef Context::resolve(const pugi::xml_node& at, const std::string& path,
                          const std::map<std::string, FrameRef>* local) const {
  if (local) {
    auto it = local->find(path);
    if (it != local->end()) return it->second;
  }
  for (const std::string& key : {path, "/" + strip_relative(path), strip_relative(path)}) {
    auto it = frames.find(key);
    if (it != frames.end()) return it->second;
  }
  doc.fail(at, "\"" + path + "\" names no body or frame of this model");
}

FrameRef Context::offset_frame(const pugi::xml_node& f, const std::string& owner_path,
                               const std::map<std::string, FrameRef>* local) const {
  const std::string parent = doc.text(f, "socket_parent");
  FrameRef ref;
  if (parent.empty() || parent == "..") {
    ref = resolve(f, owner_path, local);
  } else {
    ref = resolve(f.child("socket_parent"), parent, local);
  }
  ref.offset = compose(ref.offset, {doc.vec3(f, "translation"), doc.vec3(f, "orientation")});
  return ref;
}

Coordinate read_coordinate(const XmlDocument& doc, const pugi::xml_node& node);

namespace {

// OpenSim's numerical thresholds, from Simbody's own definitions: SimTK::SignificantReal =
// ε^(7/8) (NTraits<double>::getSignificant) and the slop of SimTK::Inertia's validity check,
// max(Ixx + Iyy + Izz, 1)·√ε (MassProperties.h, Inertia_::errChk), ε the double epsilon.
const double kSignificantReal = std::pow(std::numeric_limits<double>::epsilon(), 0.875);

// What SimTK::Inertia's constructor accepts (Inertia_::errChk): moments not below
// −SignificantReal, the triangle inequality and |2·product| ≤ the opposite moment, each
// within the slop above. OpenSim's Body::getInertia resets what it refuses.
bool simbody_accepts_inertia(const std::array<double, 6>& I) {
  const double xx = I[0], yy = I[1], zz = I[2], xy = I[3], xz = I[4], yz = I[5];
  for (double v : I)
    if (!std::isfinite(v)) return false;
  if (xx < -kSignificantReal || yy < -kSignificantReal || zz < -kSignificantReal) return false;
  const double slop = std::max(xx + yy + zz, 1.0) * std::sqrt(std::numeric_limits<double>::epsilon());
  return xx + yy + slop >= zz && xx + zz + slop >= yy && yy + zz + slop >= xx && xx + slop >= std::abs(2 * yz) &&
         yy + slop >= std::abs(2 * xz) && zz + slop >= std::abs(2 * xy);
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string inertia_text(const std::array<double, 6>& I) {
  std::string s;
  for (int i = 0; i < 6; ++i) s += (i ? " " : "") + short_number(I[i]);
  return s;
}

// A body's mass properties as OpenSim 4.1 builds them from the file (Body::getInertia and
// Body::getMassProperties), measured with OpenSim 4.1 on the example collection:
// - a negative mass is an error ("has unspecified or negative mass");
// - a massless body (|mass| ≤ SignificantReal) with a non-zero inertia gets zero inertia
//   (OpenSim: "massless but nonzero inertia provided. Inertia reset to zero");
// - an inertia SimTK::Inertia refuses (e.g. moments violating the triangle inequality, as
//   the toes of OpenSim's gait models ship) is reset to a sphere whose three moments are
//   |(Ixx, Iyy, Izz)|/√3, products zero (OpenSim: "has invalid inertia ... reset to").
// Each change is returned as a note for the import warning, naming the body, the inertia as
// shipped and its replacement.
std::optional<std::string> apply_opensim_mass_treatment(const XmlDocument& doc, const pugi::xml_node& node, Body& b) {
  if (!(b.mass_kg >= 0)) doc.fail(node, "body " + b.name + " has a negative mass (" + short_number(b.mass_kg) + " kg)");
  auto& I = b.inertia_kgm2;
  const std::array<double, 6> shipped = I;
  double norm6 = 0, norm3 = 0;
  for (int i = 0; i < 6; ++i) norm6 += I[i] * I[i];
  for (int i = 0; i < 3; ++i) norm3 += I[i] * I[i];
  if (std::abs(b.mass_kg) <= kSignificantReal) {
    if (!(std::sqrt(norm6) > kSignificantReal)) return std::nullopt;
    I = {0, 0, 0, 0, 0, 0};
    return "body " + b.name + " is massless: its inertia (" + inertia_text(shipped) +
           ") reset to zero as OpenSim 4.1 does";
  }
  if (simbody_accepts_inertia(I)) return std::nullopt;
  const double moment = std::sqrt(norm3) / std::sqrt(3.0);
  if (!std::isfinite(moment)) doc.fail(node, "body " + b.name + " has a non-finite inertia (" + inertia_text(shipped) + ")");
  I = {moment, moment, moment, 0, 0, 0};
  return "body " + b.name + " has an invalid inertia (" + inertia_text(shipped) +
         ": no rigid body has it) reset to a sphere with Ixx = Iyy = Izz = |(Ixx Iyy Izz)|/√3 = " +
         short_number(moment) + " kg·m² as OpenSim 4.1 does";
}

// `legacy_inertia`: a document older than OpenSim's version 30500 with inertia_xx … inertia_yz
// elements, where OpenSim's Body::updateFromXMLNode starts from (1, 1, 1, 0, 0, 0) for the
// elements a file leaves out.
Body read_body(Context& c, const pugi::xml_node& node, bool legacy_inertia) {
  const XmlDocument& doc = c.doc;
  Body b;
  b.name = node.attribute("name").value();
  if (b.name.empty()) doc.fail(node, "a body needs a name");
  b.mass_kg = doc.required_number(node, "mass");
  b.com_m = doc.vec3(node, "mass_center");
  if (node.child("inertia")) {
    const auto I = doc.numbers(node, "inertia");
    if (I.size() != 6) doc.fail(node.child("inertia"), "<inertia> must hold six numbers (Ixx Iyy Izz Ixy Ixz Iyz)");
    for (int i = 0; i < 6; ++i) b.inertia_kgm2[i] = I[i];
  } else {  // 3.3
    static const char* kKeys[6] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
    for (int i = 0; i < 6; ++i) b.inertia_kgm2[i] = doc.number(node, kKeys[i], legacy_inertia && i < 3 ? 1.0 : 0.0);
  }
  if (auto note = apply_opensim_mass_treatment(doc, node, b)) c.approximations.push_back(*note);
  return b;
}

// What a skipped element is called in the warning: "Type name".
std::string label(const pugi::xml_node& n) {
  std::string s = n.name();
  if (const char* name = n.attribute("name").value(); *name) s += std::string(" ") + name;
  return s;
}

void count_display_geometry(const pugi::xml_node& root, std::map<std::string, int>& counts) {
  for (pugi::xml_node n = root.first_child(); n; n = n.next_sibling()) {
    if (n.type() != pugi::node_element) continue;
    const std::string name = n.name();
    if (name == "attached_geometry" || name == "geometry") {
      for (pugi::xml_node g = n.first_child(); g; g = g.next_sibling())
        if (g.type() == pugi::node_element) ++counts[g.name()];
      continue;
    }
    if (name == "VisibleObject") {  // 3.3 and 30501: the DisplayGeometry of its GeometrySet
      if (pugi::xml_node set = n.child("GeometrySet"))
        for (const auto& g : set_objects(set)) ++counts[g.name()];
      continue;
    }
    if (name == "WrapObjectSet")
      for (const auto& w : set_objects(n)) ++counts["!wrap object " + std::string(w.name())];
    count_display_geometry(n, counts);
  }
}

void skip_set(Context& c, const pugi::xml_node& model, const char* set) {
  if (pugi::xml_node s = model.child(set))
    for (const auto& o : set_objects(s)) c.skipped.push_back(label(o));
}

void read_bodies(Context& c, const pugi::xml_node& model, bool legacy_inertia, bool& nested_layout) {
  const pugi::xml_node bodyset = model.child("BodySet");
  if (!bodyset) c.doc.fail(model, "the model has no <BodySet>");
  std::vector<std::pair<pugi::xml_node, std::string>> nested;
  for (const auto& node : set_objects(bodyset)) {
    if (std::string(node.name()) != "Body") c.doc.fail(node, std::string("unsupported body type ") + node.name());
    const std::string name = node.attribute("name").value();
    if (name == kGroundBodyName && !node.child("Joint").first_child()) continue;  // 3.3: ground is a Body
    c.model.bodies.push_back(read_body(c, node, legacy_inertia));
    FrameRef self{name, {}};
    c.frames["/bodyset/" + name] = self;
    c.frames[name] = self;
    if (pugi::xml_node j = node.child("Joint"))
      for (pugi::xml_node jn = j.first_child(); jn; jn = jn.next_sibling())
        if (jn.type() == pugi::node_element) nested.emplace_back(jn, name);
  }
  // Offset frames owned by bodies (4.x <components>), possibly chained.
  for (const auto& node : set_objects(bodyset))
    if (pugi::xml_node comps = node.child("components"))
      for (pugi::xml_node f = comps.child("PhysicalOffsetFrame"); f; f = f.next_sibling("PhysicalOffsetFrame")) {
        const std::string owner = std::string("/bodyset/") + node.attribute("name").value();
        c.frames[owner + "/" + f.attribute("name").value()] = c.offset_frame(f, owner);
      }
  nested_layout = !nested.empty();
  for (const auto& [jn, child] : nested) read_nested_joint(c, jn, child);
}

void read_markers(Context& c, const pugi::xml_node& model) {
  const pugi::xml_node set = model.child("MarkerSet");
  if (!set) return;
  for (const auto& node : set_objects(set)) {
    Marker k;
    k.name = node.attribute("name").value();
    const std::string frame = node.child("socket_parent_frame") ? c.doc.text(node, "socket_parent_frame") : c.doc.text(node, "body");
    if (frame.empty()) c.doc.fail(node, "a marker needs <socket_parent_frame> (or <body> in OpenSim 3.3)");
    const FrameRef ref = c.resolve(node, frame);
    k.body = ref.body;
    const FrameOffset at = compose(ref.offset, {c.doc.vec3(node, "location"), {0, 0, 0}});
    k.position_m = at.position_m;
    c.model.markers.push_back(std::move(k));
  }
}

// Makes `base` the prescribed base: its one joint to ground is dropped (the base motion
// replaces it). Returns a note for the warning.
void take_base_joint(Context& c, const std::string& base, const pugi::xml_node& model, bool note) {
  auto& joints = c.model.joints;
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].child == base) {
      if (joints[i].parent != kGroundBodyName)
        c.doc.fail(model, "base body \"" + base + "\" is not attached to ground (its parent is \"" + joints[i].parent + "\")");
      if (note)  // not for ahtsim's own exported base joint: that is its documented form
        c.approximations.push_back("joint " + joints[i].name + " of base body " + base +
                                   " replaced by ahtsim's prescribed base motion");
      joints.erase(joints.begin() + static_cast<long>(i));
      return;
    }
  c.doc.fail(model, "base body \"" + base + "\" has no joint");
}

}  // namespace
}  // namespace osim

std::string OsimImport::warning() const {
  if (skipped.empty() && approximations.empty()) return "";
  std::string w;
  if (!skipped.empty()) {
    w = "skipped " + std::to_string(skipped.size()) + " OpenSim component(s) ahtsim does not simulate: ";
    for (size_t i = 0; i < skipped.size(); ++i) w += (i ? ", " : "") + skipped[i];
  }
  if (!approximations.empty()) {
    w += std::string(w.empty() ? "" : "; ") + "changed: ";
    for (size_t i = 0; i < approximations.size(); ++i) w += (i ? ", " : "") + approximations[i];
  }
  return w;
}

OsimImport parse_osim(const std::string& text, const std::string& origin, const OsimImportOptions& options) {
  using namespace osim;
  const XmlDocument doc(text, origin);
  const pugi::xml_node root = doc.doc().child("OpenSimDocument");
  const pugi::xml_node model = root ? root.child("Model") : doc.doc().child("Model");
  if (!model) {
    const pugi::xml_node first = doc.doc().first_child();
    if (first) doc.fail(first, "not an OpenSim model file (expected <OpenSimDocument><Model>)");
    throw Error(origin + ":1: not an OpenSim model file (empty document)");
  }
  OsimImport out;
  Model& m = out.model;
  Context c{doc, m, options.recognise_ahtsim_laws, {}, {}, {}};
  m.name = model.attribute("name").value();
  if (m.name.empty()) m.name = "osim-model";
  m.gravity_mps2 = doc.vec3(model, "gravity", {0.0, -9.80665, 0.0});
  const Annotation note = read_annotation(model);
  m.description = note.description.empty() ? "imported from " + origin : note.description;
  m.initial_state.settle_duration_s = note.settle_duration_s;
  // Ground: a placeholder base body (prescribed, so its mass properties are never used).
  Body ground;
  ground.name = kGroundBodyName;
  ground.mass_kg = 1.0;
  ground.inertia_kgm2 = {1.0, 1.0, 1.0, 0, 0, 0};
  m.bodies.push_back(ground);
  c.frames["/ground"] = c.frames[kGroundBodyName] = {kGroundBodyName, {}};
  if (pugi::xml_node g = model.child("Ground"))
    if (pugi::xml_node comps = g.child("components"))
      for (pugi::xml_node f = comps.child("PhysicalOffsetFrame"); f; f = f.next_sibling("PhysicalOffsetFrame"))
        c.frames[std::string("/ground/") + f.attribute("name").value()] = c.offset_frame(f, "/ground");
  bool nested = false;
  // OpenSim's document version (OpenSimDocument Version="40000"; 0 when absent).
  const int version = root ? root.attribute("Version").as_int(0) : 0;
  read_bodies(c, model, version > 0 && version < 30500, nested);
  if (pugi::xml_node js = model.child("JointSet")) read_joints(c, js);
  read_markers(c, model);
  read_forces(c, model);
  for (const char* set : {"ControllerSet", "ConstraintSet", "ProbeSet"}) skip_set(c, model, set);
  if (pugi::xml_node comps = model.child("ComponentSet")) skip_set(c, model, "ComponentSet");
  std::map<std::string, int> display;
  count_display_geometry(model, display);
  for (const auto& [type, n] : display)
    c.skipped.push_back(std::to_string(n) + (type[0] == '!' ? " " + type.substr(1) : " display " + type));

  const std::string base = !options.base_body.empty() ? options.base_body : note.base_body;
  if (!base.empty() && base != kGroundBodyName) {
    if (m.find_body(base) < 0) doc.fail(model, "base body \"" + base + "\" is not a body of this model");
    take_base_joint(c, base, model, !options.base_body.empty());
    m.bodies.erase(m.bodies.begin());  // no ground body: nothing else may hang from ground
    for (const auto& j : m.joints)
      if (j.parent == kGroundBodyName)
        doc.fail(model, "joint " + j.name + " hangs from ground, but the base body is \"" + base + "\"");
    m.base_body = base;
  } else {
    m.base_body = kGroundBodyName;
  }
  m.head_body = !options.head_body.empty() ? options.head_body
                : !note.head_body.empty()  ? note.head_body
                                           : m.bodies.back().name;
  apply_annotation_extras(note, m);
  out.skipped = c.skipped;
  out.approximations = c.approximations;
  validate(m, origin);
  return out;
}

OsimImport read_osim_file(const std::string& path, const OsimImportOptions& options) {
  return parse_osim(read_text_file(path), path, options);
}

}  // namespace ahtsim::io
