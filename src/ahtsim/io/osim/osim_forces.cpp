// Forces of an .osim document: HuntCrossleyForce with ContactSphere / ContactHalfSpace,
// ExpressionBasedCoordinateForce, SpringGeneralizedForce (= ahtsim's linear law),
// CoordinateLimitForce, BushingForce. Any other force is listed as skipped.
#include <cmath>
#include <set>

#include "ahtsim/io/osim/osim_neck_law.h"
#include "ahtsim/io/osim/osim_parts.h"
#include "ahtsim/io/osim/osim_text.h"

namespace ahtsim::io::osim {
namespace {

constexpr double kDegree = M_PI / 180.0;

struct Geometry {
  ContactSurface surface;  // material left for the force to fill
  pugi::xml_node node;
};

std::map<std::string, Geometry> read_geometry(Context& c, const pugi::xml_node& model) {
  std::map<std::string, Geometry> out;
  const pugi::xml_node set = model.child("ContactGeometrySet");
  if (!set) return out;
  for (const auto& node : set_objects(set)) {
    const std::string type = node.name();
    Geometry g;
    g.node = node;
    ContactSurface& s = g.surface;
    s.name = node.attribute("name").value();
    if (type == "ContactSphere") {
      s.shape = ShapeKind::kSphere;
      s.radius_m = c.doc.required_number(node, "radius");
    } else if (type == "ContactHalfSpace") {
      s.shape = ShapeKind::kHalfSpace;
    } else {
      continue;  // reported as skipped if a force uses it, else with the unused geometry
    }
    const std::string frame = node.child("socket_frame") ? c.doc.text(node, "socket_frame") : c.doc.text(node, "body_name");
    if (frame.empty()) c.doc.fail(node, "contact geometry needs <socket_frame> (or <body_name> in OpenSim 3.3)");
    const FrameRef ref = c.resolve(node, frame);
    s.body = ref.body;
    s.frame = compose(ref.offset, {c.doc.vec3(node, "location"), c.doc.vec3(node, "orientation")});
    if (s.shape == ShapeKind::kSphere) s.frame.orientation_rad = {0, 0, 0};  // a sphere's orientation is irrelevant
    out[s.name] = g;
  }
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  size_t p = 0;
  while ((p = s.find_first_not_of(" \t\r\n", p)) != std::string::npos) {
    const size_t e = s.find_first_of(" \t\r\n", p);
    out.push_back(s.substr(p, e == std::string::npos ? std::string::npos : e - p));
    p = e;
  }
  return out;
}

bool same_material(const ContactSurface& a, const ContactSurface& b) {
  return a.stiffness_Pa == b.stiffness_Pa && a.dissipation_s_per_m == b.dissipation_s_per_m &&
         a.static_friction == b.static_friction && a.dynamic_friction == b.dynamic_friction &&
         a.viscous_friction_s_per_m == b.viscous_friction_s_per_m;
}

// The model's surface for geometry `g` with this material: reused when one exists with the
// same geometry and material, else added (named after the geometry, suffixed if taken).
std::string surface_for(Model& m, const ContactSurface& wanted) {
  for (const auto& s : m.surfaces)
    if (s.name.rfind(wanted.name, 0) == 0 && s.body == wanted.body && s.shape == wanted.shape &&
        s.radius_m == wanted.radius_m && s.frame.position_m == wanted.frame.position_m &&
        s.frame.orientation_rad == wanted.frame.orientation_rad && same_material(s, wanted))
      return s.name;
  ContactSurface s = wanted;
  for (int k = 2; m.find_surface(s.name) >= 0; ++k) s.name = wanted.name + "_" + std::to_string(k);
  m.surfaces.push_back(s);
  return s.name;
}

void hunt_crossley(Context& c, const pugi::xml_node& f, const std::map<std::string, Geometry>& geometry,
                   std::set<std::string>& used) {
  const std::string name = f.attribute("name").value();
  std::vector<ContactSurface> members;
  pugi::xml_node params = f.child("HuntCrossleyForce::ContactParametersSet");
  if (!params) params = f.child("contact_parameters");
  if (!params) c.doc.fail(f, "needs its contact parameters");
  for (const auto& p : set_objects(params)) {
    for (const auto& gname : words(c.doc.text(p, "geometry"))) {
      auto it = geometry.find(gname);
      if (it == geometry.end()) c.doc.fail(p, "geometry \"" + gname + "\" is not a ContactSphere or ContactHalfSpace of the model");
      used.insert(gname);
      ContactSurface s = it->second.surface;
      s.stiffness_Pa = c.doc.number(p, "stiffness", 0.0);
      s.dissipation_s_per_m = c.doc.number(p, "dissipation", 0.0);
      s.static_friction = c.doc.number(p, "static_friction", 0.0);
      s.dynamic_friction = c.doc.number(p, "dynamic_friction", 0.0);
      s.viscous_friction_s_per_m = c.doc.number(p, "viscous_friction", 0.0);
      members.push_back(s);
    }
  }
  const double vt = c.doc.number(f, "transition_velocity", 0.01);
  if (vt != 0.01)
    c.approximations.push_back("HuntCrossleyForce " + name + ": transition_velocity " + number_text(vt) +
                               " m/s taken as Simbody's default 0.01 m/s");
  // Every two of its surfaces on different bodies may touch (Simbody's contact set).
  int pairs = 0;
  for (size_t i = 0; i < members.size(); ++i)
    for (size_t k = i + 1; k < members.size(); ++k) {
      if (members[i].body == members[k].body) continue;
      if (members[i].shape == ShapeKind::kHalfSpace && members[k].shape == ShapeKind::kHalfSpace) continue;
      ContactPair pr;
      pr.name = members.size() == 2 ? name : name + "_" + std::to_string(++pairs);
      pr.surface1 = surface_for(c.model, members[i]);
      pr.surface2 = surface_for(c.model, members[k]);
      c.model.pairs.push_back(pr);
    }
}

Joint* joint_of(Model& m, const std::string& coordinate, size_t& qi) {
  for (auto& j : m.joints)
    for (qi = 0; qi < j.coordinates.size(); ++qi)
      if (j.coordinates[qi].name == coordinate) return &j;
  return nullptr;
}

void coordinate_force(Context& c, const pugi::xml_node& f) {
  const std::string type = f.name(), name = f.attribute("name").value();
  const std::string coordinate = c.doc.text(f, "coordinate");
  size_t qi = 0;
  const Joint* j = joint_of(c.model, coordinate, qi);
  if (!j) c.doc.fail(f, "coordinate \"" + coordinate + "\" is not a coordinate of the model's joints");
  if (type == "ExpressionBasedCoordinateForce") {
    const std::string expression = c.doc.text(f, "expression");
    if (expression.empty()) c.doc.fail(f, "<expression> is empty");
    if (c.recognise_ahtsim_laws)
      if (auto law = recognise_exponential_law(expression)) {
        c.model.laws.push_back({name, coordinate, *law, -1, -1});
        return;
      }
    c.model.expression_forces.push_back({name, coordinate, expression, -1, -1});
  } else if (type == "SpringGeneralizedForce") {
    LinearLaw lin;
    lin.stiffness_Nm_per_rad = c.doc.number(f, "stiffness", 0.0);
    lin.zero_angle_rad = c.doc.number(f, "rest_length", 0.0);
    lin.damping_Nms_per_rad = c.doc.number(f, "viscosity", 0.0);
    c.model.laws.push_back({name, coordinate, lin, -1, -1});
  } else {  // CoordinateLimitForce: OpenSim gives rotational quantities per degree
    const double w = coordinate_is_rotation(*j, qi) ? kDegree : 1.0;
    CoordinateLimitForce l;
    l.name = name, l.coordinate = coordinate;
    l.upper_stiffness = c.doc.number(f, "upper_stiffness", 1.0) / w;
    l.upper_limit = c.doc.number(f, "upper_limit", 0.0) * w;
    l.lower_stiffness = c.doc.number(f, "lower_stiffness", 1.0) / w;
    l.lower_limit = c.doc.number(f, "lower_limit", 0.0) * w;
    l.damping = c.doc.number(f, "damping", 0.001) / w;
    l.transition = c.doc.number(f, "transition", 0.1) * w;
    c.model.limit_forces.push_back(l);
  }
}

void bushing(Context& c, const pugi::xml_node& f) {
  Bushing b;
  b.name = f.attribute("name").value();
  const std::string path = "/forceset/" + b.name;
  std::map<std::string, FrameRef> local;
  if (pugi::xml_node frames = f.child("frames"))
    for (pugi::xml_node fr = frames.child("PhysicalOffsetFrame"); fr; fr = fr.next_sibling("PhysicalOffsetFrame"))
      local[fr.attribute("name").value()] = c.offset_frame(fr, path, &local);
  if (f.child("socket_frame1")) {
    const FrameRef f1 = c.resolve(f.child("socket_frame1"), c.doc.text(f, "socket_frame1"), &local);
    const FrameRef f2 = c.resolve(f.child("socket_frame2"), c.doc.text(f, "socket_frame2"), &local);
    b.body1 = f1.body, b.frame1 = f1.offset, b.body2 = f2.body, b.frame2 = f2.offset;
  } else {  // 3.3
    b.body1 = c.resolve(f, c.doc.text(f, "body_1")).body;
    b.body2 = c.resolve(f, c.doc.text(f, "body_2")).body;
    b.frame1 = {c.doc.vec3(f, "location_body_1"), c.doc.vec3(f, "orientation_body_1")};
    b.frame2 = {c.doc.vec3(f, "location_body_2"), c.doc.vec3(f, "orientation_body_2")};
  }
  b.rotational_stiffness_Nm_per_rad = c.doc.vec3(f, "rotational_stiffness");
  b.translational_stiffness_N_per_m = c.doc.vec3(f, "translational_stiffness");
  b.rotational_damping_Nms_per_rad = c.doc.vec3(f, "rotational_damping");
  b.translational_damping_Ns_per_m = c.doc.vec3(f, "translational_damping");
  c.model.bushings.push_back(b);
}

}  // namespace

void read_forces(Context& c, const pugi::xml_node& model) {
  const auto geometry = read_geometry(c, model);
  std::set<std::string> used;
  if (pugi::xml_node set = model.child("ForceSet"))
    for (const auto& f : set_objects(set)) {
      const std::string type = f.name();
      if (!c.doc.boolean(f, "appliesForce", true) || c.doc.boolean(f, "isDisabled", false)) {
        c.skipped.push_back(type + " " + f.attribute("name").value() + " (disabled)");
        continue;
      }
      if (type == "HuntCrossleyForce") hunt_crossley(c, f, geometry, used);
      else if (type == "ExpressionBasedCoordinateForce" || type == "SpringGeneralizedForce" || type == "CoordinateLimitForce")
        coordinate_force(c, f);
      else if (type == "BushingForce") bushing(c, f);
      else c.skipped.push_back(type + " " + f.attribute("name").value());
    }
  if (pugi::xml_node set = model.child("ContactGeometrySet"))
    for (const auto& g : set_objects(set))
      if (!used.count(g.attribute("name").value()))
        c.skipped.push_back(std::string(g.name()) + " " + g.attribute("name").value() + " (no supported force uses it)");
}

}  // namespace ahtsim::io::osim
