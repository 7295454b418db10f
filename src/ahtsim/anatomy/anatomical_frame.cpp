#include "ahtsim/anatomy/anatomical_frame.h"

#include <Eigen/Geometry>

#include "ahtsim/anatomy/name_table.h"
#include "ahtsim/error.h"

namespace ahtsim::anatomy {
namespace {

const NameTable<FrameRule>& rule_names() {
  static const NameTable<FrameRule> names{
      {FrameRule::kVertebra, "vertebra"},
      {FrameRule::kAtlas, "atlas"},
      {FrameRule::kAtlasInfant, "atlas_infant"},
      {FrameRule::kSkull, "skull"},
      {FrameRule::kSkullInfant, "skull_infant"}};
  return names;
}

class Points {
 public:
  Points(const Landmarks& l, const std::string& bone, FrameRule rule) : l_(l), bone_(bone), rule_(rule) {}
  Eigen::Vector3d operator[](const std::string& name) const {
    const auto it = l_.find(name);
    if (it == l_.end())
      throw Error("bone '" + bone_ + "': the " + to_string(rule_) + " frame needs landmark '" + name +
                  "'");
    return it->second;
  }
  Eigen::Vector3d unit(const Eigen::Vector3d& v, const std::string& what) const {
    if (!(v.norm() > 1e-9))
      throw Error("bone '" + bone_ + "': degenerate landmarks for the " + to_string(rule_) +
                  " frame (" + what + " has zero length)");
    return v.normalized();
  }

 private:
  const Landmarks& l_;
  const std::string& bone_;
  FrameRule rule_;
};

/// y exact, z' a lateral hint: x = unit(y × z'), z = x × y.
Eigen::Matrix3d axes_from_y(const Points& P, const Eigen::Vector3d& y_raw, const Eigen::Vector3d& z_raw) {
  const Eigen::Vector3d y = P.unit(y_raw, "the superior axis");
  const Eigen::Vector3d x = P.unit(y.cross(z_raw), "y × z (the lateral axis is parallel to y)");
  Eigen::Matrix3d R;
  R << x, y, x.cross(y);
  return R;
}

/// z exact, x' an anterior hint: y = unit(z × x'), x = y × z.
Eigen::Matrix3d axes_from_z(const Points& P, const Eigen::Vector3d& z_raw, const Eigen::Vector3d& x_raw) {
  const Eigen::Vector3d z = P.unit(z_raw, "the lateral axis");
  const Eigen::Vector3d y = P.unit(z.cross(x_raw), "z × x (the anterior axis is parallel to z)");
  Eigen::Matrix3d R;
  R << y.cross(z), y, z;
  return R;
}

}  // namespace

std::string to_string(FrameRule rule) {
  return name_in(rule_names(), rule);
}

std::optional<FrameRule> frame_rule_from_string(const std::string& text) {
  return value_named(rule_names(), text);
}

std::vector<std::string> required_landmarks(FrameRule rule) {
  const std::vector<std::string> sap{"left_superior_articular_process",
                                     "right_superior_articular_process"};
  const std::vector<std::string> condyles{"left_occipital_condyle", "right_occipital_condyle"};
  auto join = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  switch (rule) {
    case FrameRule::kVertebra: return join({"superior_endplate", "inferior_endplate"}, sap);
    case FrameRule::kAtlas: return join({"superior", "inferior"}, sap);
    case FrameRule::kAtlasInfant:
      return join(sap, {"left_posterior_arch_tip", "right_posterior_arch_tip"});
    case FrameRule::kSkull: return join(condyles, {"nose_tip"});
    case FrameRule::kSkullInfant:
      return join(condyles, {"left_orbitale", "right_orbitale", "left_porion", "right_porion"});
  }
  return {};
}

bool needs_mesh_centroid(FrameRule rule) {
  return rule == FrameRule::kAtlas || rule == FrameRule::kAtlasInfant;
}

RigidTransform anatomical_frame(FrameRule rule, const Landmarks& landmarks, const std::string& bone,
                                const std::optional<Eigen::Vector3d>& centroid) {
  const Points P(landmarks, bone, rule);
  if (needs_mesh_centroid(rule) && !centroid)
    throw Error("bone '" + bone + "': the " + to_string(rule) +
                " frame's origin is the mesh centroid, but the bone has no mesh");
  const auto lateral = [&]() -> Eigen::Vector3d {
    return P["right_superior_articular_process"] - P["left_superior_articular_process"];
  };
  RigidTransform X = RigidTransform::Identity();
  switch (rule) {
    case FrameRule::kVertebra:
      X.linear() = axes_from_y(P, P["superior_endplate"] - P["inferior_endplate"], lateral());
      X.translation() = 0.5 * (P["superior_endplate"] + P["inferior_endplate"]);
      break;
    case FrameRule::kAtlas:
      X.linear() = axes_from_y(P, P["superior"] - P["inferior"], lateral());
      X.translation() = *centroid;
      break;
    case FrameRule::kAtlasInfant:
      X.linear() = axes_from_z(
          P, lateral(),
          *centroid - 0.5 * (P["left_posterior_arch_tip"] + P["right_posterior_arch_tip"]));
      X.translation() = *centroid;
      break;
    case FrameRule::kSkull:
    case FrameRule::kSkullInfant: {
      const Eigen::Vector3d mid = 0.5 * (P["left_occipital_condyle"] + P["right_occipital_condyle"]);
      Eigen::Vector3d anterior;
      if (rule == FrameRule::kSkull)  // lamb: nose tip (thesis §4.1.1)
        anterior = P["nose_tip"] - mid;
      else  // infant: parallel to the Frankfort plane (thesis §6.1.1)
        anterior = 0.5 * (P["left_orbitale"] + P["right_orbitale"]) -
                   0.5 * (P["left_porion"] + P["right_porion"]);
      X.linear() = axes_from_z(
          P, P["right_occipital_condyle"] - P["left_occipital_condyle"], anterior);
      X.translation() = mid;
      break;
    }
  }
  return X;
}

}  // namespace ahtsim::anatomy
