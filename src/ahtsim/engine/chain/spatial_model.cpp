#include "ahtsim/engine/chain/spatial_model.h"

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "ahtsim/error.h"
#include "ahtsim/laws/joint_law.h"
#include "ahtsim/numerics/euler_xyz.h"

namespace ahtsim::chain {
namespace {

Vec3d v3(const Vec3& a) { return Vec3d(a[0], a[1], a[2]); }

// A frame's orientation: body-fixed X-Y-Z angles (SPEC §1), the library's one convention.
Mat3d rotation_of(const FrameOffset& f) { return numerics::rotation_from_xyz_body_fixed(v3(f.orientation_rad)); }

Mat3d rotation_about(const Vec3d& unit_axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, unit_axis).toRotationMatrix();
}

// One elementary motion of a joint's transform, in the order applied (SPEC §1: translations
// in the parent joint frame, then the rotations as a body-fixed sequence).
struct Elementary {
  bool rotation = true;
  Vec3d axis = Vec3d::UnitZ();  ///< unit
  int coordinate = -1;          ///< index within the joint, or −1 for a constant
  double constant = 0.0;        ///< value of a constant axis (rad or m)
};

bool is_identity_function(const ScalarFunction& f) {
  return f.kind == FunctionKind::kLinear && f.coefficients.size() == 2 && f.coefficients[0] == 1.0 && f.coefficients[1] == 0.0;
}

// Whether Simbody 3.7's MobilizedBody::FunctionBased, which the Simbody engine builds for
// every joint but a rotation_z pin (simbody_system.cpp), computes this joint's velocities
// exactly; the spatial chain engine takes only such joints, so that the reference engine
// and it solve the same equations. FunctionBased forms the angular velocity as
// ω = a₀ θ̇₀ + R₁ a₁ θ̇₁ + R₂ a₂ θ̇₂ (aᵢ the rotation axes, R₁ = R(θ₀, a₀), R₂ = R₁ R(θ₁, a₁)),
// but (a) its H matrix evaluates Rᵢ with every constant rotation taken as zero (its position
// uses the constant), and (b) its velocity-product term Ḣ takes the frame rates of axes 1
// and 2 from the joint's first mobility and from all but its third, i.e. it assumes that
// the coordinate of rotation 0 is coordinate 0 and that coordinate 2 drives no earlier
// rotation. `rotation_coordinate[r]` is the joint coordinate of rotation r, or −1.
std::optional<std::string> simbody_velocity_mismatch(const Joint& j, const std::array<int, 3>& rotation_coordinate,
                                                     const std::array<double, 3>& rotation_constant) {
  for (int r = 0; r < 3; ++r)
    if (rotation_coordinate[r] < 0 && rotation_constant[r] != 0.0)
      return "joint '" + j.name + "' has a constant non-zero rotation (put it in frame_in_parent or frame_in_child)";
  const int first = j.coordinates.empty() ? -1 : 0, third = j.coordinates.size() > 2 ? 2 : -1;
  auto drives_rotation = [&](int coordinate) {
    return coordinate >= 0 && (rotation_coordinate[0] == coordinate || rotation_coordinate[1] == coordinate ||
                               rotation_coordinate[2] == coordinate);
  };
  const bool a_ok = rotation_coordinate[1] < 0 || rotation_coordinate[0] == first ||
                    (rotation_coordinate[0] < 0 && (!drives_rotation(first) || rotation_coordinate[1] == first));
  const bool b_ok = rotation_coordinate[2] < 0 || third < 0 ||
                    (rotation_coordinate[0] != third && rotation_coordinate[1] != third);
  if (a_ok && b_ok) return std::nullopt;
  return "joint '" + j.name + "': its coordinates drive the rotations out of their order, whose velocity terms Simbody's "
         "FunctionBased joint (the reference engine) does not compute exactly (list the rotation coordinates first, in "
         "the order of the rotations)";
}

// The joint's elementary motions, or why it has none the engine takes.
std::optional<std::string> elementary_motions(const Joint& j, std::vector<Elementary>& out) {
  out.clear();
  std::vector<int> uses(j.coordinates.size(), 0);
  std::array<int, 3> rotation_coordinate{-1, -1, -1};
  std::array<double, 3> rotation_constant{0, 0, 0};
  if (j.spatial_transform.empty()) {
    // Fixed axes: translations along the joint frame's x, y, z, then rotations about x, y, z
    // (body-fixed X-Y-Z), each the identity function of its coordinate (model.h).
    for (bool rotation : {false, true})
      for (int a = 0; a < 3; ++a)
        for (size_t i = 0; i < j.coordinates.size(); ++i) {
          const Axis ax = j.coordinates[i].axis;
          if (is_rotation(ax) != rotation || static_cast<int>(ax) % 3 != a) continue;
          out.push_back({rotation, Vec3d::Unit(a), static_cast<int>(i), 0.0});
          if (rotation) rotation_coordinate[a] = static_cast<int>(i);
          ++uses[i];
        }
  } else {
    for (int a : {3, 4, 5, 0, 1, 2}) {  // translations first, then the rotations in order
      const TransformAxis& t = j.spatial_transform[a];
      Elementary e;
      e.rotation = a < 3;
      const Vec3d axis = v3(t.axis);
      if (!(axis.norm() > 0)) return "joint '" + j.name + "' has a zero axis";
      e.axis = axis.normalized();
      if (t.coordinate_index < 0) {
        e.constant = t.function.coefficients.empty() ? 0.0 : t.function.coefficients[0];
        if (e.rotation) rotation_constant[a] = e.constant;
        if (e.constant == 0.0) continue;
      } else {
        if (!is_identity_function(t.function))
          return "joint '" + j.name + "': coordinate '" + t.coordinate +
                 "' drives its axis through a function other than the identity (slope 1, offset 0)";
        e.coordinate = t.coordinate_index;
        if (e.rotation) rotation_coordinate[a] = t.coordinate_index;
        ++uses[t.coordinate_index];
      }
      out.push_back(e);
    }
  }
  for (size_t i = 0; i < uses.size(); ++i)
    if (uses[i] != 1)
      return "joint '" + j.name + "': coordinate '" + j.coordinates[i].name + "' drives " + std::to_string(uses[i]) +
             " axes (the spatial chain engine takes exactly one)";
  if (j.coordinates.empty()) return "joint '" + j.name + "' has no coordinates (a weld)";
  // A single rotation_z coordinate is Simbody's Pin; every other joint its FunctionBased.
  if (!j.spatial_transform.empty() || j.coordinates.size() != 1 || j.coordinates[0].axis != Axis::kRotationZ)
    return simbody_velocity_mismatch(j, rotation_coordinate, rotation_constant);
  return std::nullopt;
}

// A joint whose child and everything outboard of it are massless has no forward dynamics
// (its articulated-body pivot is zero); Simbody refuses such a model with the reason.
std::optional<std::string> massless_subtree(const Model& m) {
  std::vector<int> parent(m.bodies.size(), -1);
  for (const auto& j : m.joints) parent[j.child_index] = j.parent_index;
  std::vector<double> subtree(m.bodies.size(), 0.0);
  for (size_t i = 0; i < m.bodies.size(); ++i)
    for (int k = static_cast<int>(i); k >= 0; k = parent[k]) subtree[k] += m.bodies[i].mass_kg;
  for (const auto& j : m.joints)
    if (!(subtree[j.child_index] > 0)) return "joint '" + j.name + "' moves only massless bodies";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> spatial_disqualification(const Model& m) {
  if (!m.expression_forces.empty()) return "it has expression-based coordinate forces";
  if (!m.limit_forces.empty()) return "it has coordinate limit forces";
  if (!m.bushings.empty()) return "it has bushing forces";
  int dof = 0;
  std::vector<Elementary> e;
  for (const auto& j : m.joints) {
    for (const auto& q : j.coordinates)
      if (q.locked || q.prescribed) return "coordinate '" + q.name + "' is locked or prescribed";
    if (auto why = elementary_motions(j, e)) return why;
    dof += static_cast<int>(j.coordinates.size());
  }
  if (dof > kMaxSpatialDof)
    return "it has " + std::to_string(dof) + " coordinates (the spatial chain engine takes at most " + std::to_string(kMaxSpatialDof) + ")";
  if (static_cast<int>(m.pairs.size()) > kMaxSpatialPairs)
    return "it has more than " + std::to_string(kMaxSpatialPairs) + " contact pairs";
  if (static_cast<int>(m.imus.size()) > kMaxSpatialImus) return "it has more than " + std::to_string(kMaxSpatialImus) + " IMUs";
  if (static_cast<int>(m.laws.size()) > 2 * kMaxSpatialDof)
    return "it has more than " + std::to_string(2 * kMaxSpatialDof) + " joint laws";
  // The rate-dependent laws' internal states (SPEC §14.4, laws/joint_law.h) are not in this
  // engine's state vector: such a model runs on the planar chain engine or Simbody.
  for (const auto& l : m.laws)
    if (laws::joint_state_count(l.law) > 0)
      return "law '" + l.name + "' is " + schema::law_type(l.law) + ", whose internal states (SPEC §14.4) it does not carry";
  return massless_subtree(m);
}

SpatialModel compile_spatial(const Model& m) {
  if (auto why = spatial_disqualification(m))
    throw Error("model '" + m.name + "' cannot run on the spatial chain engine: " + *why);
  SpatialModel c;
  // Each model body's frame in its spatial body's frame, and which spatial body carries it.
  std::vector<int> spatial_of(m.bodies.size(), -1);
  std::vector<Mat3d> R_SB(m.bodies.size(), Mat3d::Identity());
  std::vector<Vec3d> p_SB(m.bodies.size(), Vec3d::Zero());
  auto fill_body = [&](int mi) {
    const Body& b = m.bodies[mi];
    const auto& I = b.inertia_kgm2;
    Mat3d I_B;
    I_B << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    SpatialBody& s = c.body[spatial_of[mi]];
    s.mass_kg = b.mass_kg;
    s.com_m = R_SB[mi] * v3(b.com_m) + p_SB[mi];
    // An isotropic inertia (equal moments, no products) is the same in every frame: kept
    // exactly, it needs no rotation into ground on each evaluation (spatial_dynamics.cpp).
    s.isotropic_inertia = I[0] == I[1] && I[1] == I[2] && I[3] == 0.0 && I[4] == 0.0 && I[5] == 0.0;
    s.inertia_com_kgm2 = s.isotropic_inertia ? Mat3d(I[0] * Mat3d::Identity()) : Mat3d(R_SB[mi] * I_B * R_SB[mi].transpose());
    s.model_inertia_zz_kgm2 = I[2];
    s.model_index = mi;
  };
  spatial_of[m.base_index] = 0;
  fill_body(m.base_index);
  // Joint coordinates' offsets in model order.
  std::vector<int> first_coordinate(m.joints.size(), 0);
  for (size_t ji = 1; ji < m.joints.size(); ++ji)
    first_coordinate[ji] = first_coordinate[ji - 1] + static_cast<int>(m.joints[ji - 1].coordinates.size());
  std::vector<std::vector<int>> axis_of(m.joints.size());  // per joint, per coordinate: chain axis
  std::vector<bool> placed(m.joints.size(), false);
  std::vector<Elementary> motions;
  for (size_t done = 0; done < m.joints.size();) {
    const size_t before = done;
    for (size_t ji = 0; ji < m.joints.size(); ++ji) {
      const Joint& j = m.joints[ji];
      const int pm = j.parent_index;
      if (placed[ji] || spatial_of[pm] < 0) continue;
      elementary_motions(j, motions);
      axis_of[ji].assign(j.coordinates.size(), -1);
      // The pending fixed frame (orientation, origin) in the current spatial body's frame.
      Mat3d R = R_SB[pm] * rotation_of(j.frame_in_parent);
      Vec3d p = R_SB[pm] * v3(j.frame_in_parent.position_m) + p_SB[pm];
      bool identity = false;
      int parent = spatial_of[pm];
      for (const Elementary& e : motions) {
        if (e.coordinate < 0) {  // a constant axis: a fixed offset or turn
          if (e.rotation) R = R * rotation_about(e.axis, e.constant);
          else p += R * e.axis * e.constant;
          identity = false;
          continue;
        }
        const int k = c.dof++;
        SpatialAxis& a = c.axis[k];
        a.parent = parent;
        a.R_PF = R;
        a.p_PF_m = p;
        a.p_PF_zero = p == Vec3d::Zero();
        a.R_PF_identity = identity || R == Mat3d::Identity();
        a.axis = e.axis;
        a.principal = -1;
        for (int i = 0; i < 3; ++i)
          if (e.axis == Vec3d::Unit(i)) a.principal = i;
        a.rotation = e.rotation;
        c.model_coordinate[k] = first_coordinate[ji] + e.coordinate;
        axis_of[ji][e.coordinate] = k;
        parent = k + 1;
        R = Mat3d::Identity(), p = Vec3d::Zero(), identity = true;
      }
      // The child's model frame B in the last axis's frame: the pending offset, then X_MB.
      const int cm = j.child_index;
      const Mat3d R_BM = rotation_of(j.frame_in_child);
      spatial_of[cm] = parent;
      R_SB[cm] = R * R_BM.transpose();
      p_SB[cm] = p - R_SB[cm] * v3(j.frame_in_child.position_m);
      fill_body(cm);
      placed[ji] = true;
      ++done;
    }
    if (done == before) throw Error("model '" + m.name + "': joints do not form a tree rooted at the base");
  }
  c.bodies = c.dof + 1;
  std::array<int, kMaxSpatialBodies> children{};
  for (int k = 0; k < c.dof; ++k) ++children[c.axis[k].parent];
  for (int b = 0; b < c.bodies; ++b) c.body[b].massless_frame = c.body[b].mass_kg == 0.0 && c.body[b].model_index < 0;
  for (int k = 0; k < c.dof; ++k) {
    const int p = c.axis[k].parent;
    c.axis[k].parent_takes_inertia_in_place = p > 0 && children[p] == 1 && c.body[p].massless_frame;
    if (c.axis[k].parent_takes_inertia_in_place) c.body[p].inertia_in_child_slot = true;
  }
  for (const auto& l : m.laws) c.law[c.laws++] = {axis_of[l.joint_index][l.coordinate_index], l.law, laws::blend_ends(l.law)};
  auto surface = [&](int si) {
    const ContactSurface& s = m.surfaces[si];
    const int mb = s.body_index;
    SpatialSurface cs;
    cs.body = spatial_of[mb];
    cs.position_m = R_SB[mb] * v3(s.frame.position_m) + p_SB[mb];
    cs.half_space = s.shape == ShapeKind::kHalfSpace;
    cs.radius_m = cs.half_space ? 0.0 : s.radius_m;
    cs.outward_normal = -(R_SB[mb] * rotation_of(s.frame)).col(0);  // a half-space occupies x > 0 of its frame
    return cs;
  };
  for (const auto& pr : m.pairs) {
    const PreparedPair pp = prepare_pair(m, pr);
    c.pair[c.pairs++] = {surface(pp.surface1), surface(pp.surface2), pp.parameters};
  }
  for (const auto& s : m.imus) {
    const int mb = s.body_index;
    c.imu[c.imus++] = {spatial_of[mb], R_SB[mb] * v3(s.frame.position_m) + p_SB[mb], R_SB[mb] * rotation_of(s.frame),
                       s.accelerometer_range_mps2};
  }
  c.gravity_mps2 = v3(m.gravity_mps2);
  c.head = spatial_of[m.head_index];
  c.R_head_model = R_SB[m.head_index];
  c.p_head_model_m = p_SB[m.head_index];
  return c;
}

}  // namespace ahtsim::chain
