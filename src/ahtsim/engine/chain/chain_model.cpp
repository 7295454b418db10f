#include "ahtsim/engine/chain/chain_model.h"

#include <cmath>

#include <Eigen/Geometry>

#include "ahtsim/error.h"
#include "ahtsim/laws/joint_law.h"
#include "ahtsim/numerics/euler_xyz.h"

namespace ahtsim::chain {
namespace {

bool in_plane(const FrameOffset& f) {
  return f.position_m[2] == 0.0 && f.orientation_rad[0] == 0.0 && f.orientation_rad[1] == 0.0;
}

// The IMU frame's orientation: body-fixed X-Y-Z angles, R = Rx·Ry·Rz (SPEC §1), the one
// convention numerics/euler_xyz implements for the whole library.
Eigen::Matrix3d rotation_xyz(const Vec3& a) {
  return numerics::rotation_from_xyz_body_fixed(Eigen::Vector3d(a[0], a[1], a[2]));
}

}  // namespace

std::optional<std::string> chain_disqualification(const Model& m) {
  if (static_cast<int>(m.bodies.size()) > kMaxBodies)
    return "it has " + std::to_string(m.bodies.size()) + " bodies (the chain engine takes at most " + std::to_string(kMaxBodies) + ")";
  if (m.gravity_mps2[2] != 0.0) return "gravity has a z component";
  if (!m.expression_forces.empty()) return "it has expression-based coordinate forces";
  if (!m.limit_forces.empty()) return "it has coordinate limit forces";
  if (!m.bushings.empty()) return "it has bushing forces";
  for (const auto& j : m.joints) {
    if (!j.spatial_transform.empty()) return "joint '" + j.name + "' is a general (custom) joint";
    for (const auto& q : j.coordinates)
      if (q.locked || q.prescribed) return "coordinate '" + q.name + "' is locked or prescribed";
    if (j.coordinates.size() != 1 || j.coordinates[0].axis != Axis::kRotationZ)
      return "joint '" + j.name + "' is not a single rotation_z joint";
    if (!in_plane(j.frame_in_parent) || !in_plane(j.frame_in_child))
      return "joint '" + j.name + "' has frames out of the sagittal plane";
  }
  if (static_cast<int>(m.pairs.size()) > kMaxPairs) return "it has more than " + std::to_string(kMaxPairs) + " contact pairs";
  if (static_cast<int>(m.imus.size()) > kMaxImus) return "it has more than " + std::to_string(kMaxImus) + " IMUs";
  for (const auto& s : m.surfaces)
    if (!in_plane(s.frame)) return "contact surface '" + s.name + "' lies out of the sagittal plane";
  if (static_cast<int>(m.laws.size()) > 2 * kMaxDof) return "it has more than " + std::to_string(2 * kMaxDof) + " passive laws";
  int states = 0;
  for (const auto& l : m.laws) states += laws::joint_state_count(l.law);
  if (states > kMaxLawStates)
    return "its rate-dependent laws have " + std::to_string(states) + " internal states (the chain engine takes at most " +
           std::to_string(kMaxLawStates) + ")";
  return std::nullopt;
}

namespace {

Vec2 rotated(double angle_rad, const Vec2& r) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y());
}

// The arm's three segments and pins on ground (chain joints 0–2, bodies 1–3), and the torso
// frame in the hand: SPEC §5.2's grip at the hand's end, the torso origin base_above_grip_m
// above it and upright at the neutral pose. In the hand's chain frame (turned by −Θ₃ in G)
// the torso is turned by β⁰ = θ_sh⁰ + θ_el⁰ + θ_wr⁰, the hand's absolute angle at neutral,
// so that at neutral it is upright in ground (as simbody_system.cpp's weld: its Rz(−β⁰) in
// the mirrored frame S).
void add_arm(const ArmDrive& d, ChainModel& c) {
  c.arm_joints = 3;
  c.body[0] = {0.0, Vec2::Zero(), 0.0, -1};  // ground
  for (int i = 0; i < 3; ++i) {
    const ArmDriveSegment& s = d.segments[i];
    c.body[i + 1] = {s.mass_kg, Vec2(0.0, -s.com_from_proximal_m), s.inertia_zz_kgm2, -1};
    ChainJoint& j = c.joint[i];
    j.parent = i;
    j.location_in_parent_m = i == 0 ? Vec2::Zero() : Vec2(0.0, -d.segments[i - 1].length_m);
    j.ancestors = (i == 0 ? 0u : c.joint[i - 1].ancestors) | (1u << i);
    c.model_coordinate[i] = -1;
  }
  const double beta0 = d.neutral_pose_rad[0] + d.neutral_pose_rad[1] + d.neutral_pose_rad[2];
  c.base_body = 3;
  c.base_in_body_angle_rad = beta0;
  c.base_in_body_m = Vec2(0.0, -d.segments[2].length_m) + rotated(beta0, Vec2(0.0, d.base_above_grip_m));
  c.first_carried_body = 4;
}

// Merges a rigid body (mass, COM and I_zz about it, in the frame of chain body b) into b.
void merge_into(ChainBody& b, double mass_kg, const Vec2& com_m, double inertia_zz_kgm2) {
  const double m = b.mass_kg + mass_kg;
  const Vec2 com = (b.mass_kg * b.com_m + mass_kg * com_m) / m;
  b.inertia_zz_kgm2 += b.mass_kg * (b.com_m - com).squaredNorm() + inertia_zz_kgm2 + mass_kg * (com_m - com).squaredNorm();
  b.mass_kg = m;
  b.com_m = com;
}

ChainModel compile(const Model& m, const ArmDrive* arm) {
  if (auto why = chain_disqualification(m)) throw Error("model '" + m.name + "' cannot run on the chain engine: " + *why);
  ChainModel c;
  if (arm) add_arm(*arm, c);
  const int first = c.arm_joints;
  c.dof = first + static_cast<int>(m.joints.size());
  c.bodies = c.dof + 1;
  std::vector<int> chain_of_body(m.bodies.size(), -1);
  chain_of_body[m.base_index] = c.base_body;
  // A point and an angle in the model base's frame, in the frame of the chain body carrying it.
  auto from_base = [&](const Vec2& p) -> Vec2 { return c.base_in_body_m + rotated(c.base_in_body_angle_rad, p); };
  auto fill_body = [&](int ci, int mi) {
    const auto& b = m.bodies[mi];
    c.body[ci] = {b.mass_kg, Vec2(b.com_m[0], b.com_m[1]), b.inertia_kgm2[2], mi};
  };
  if (arm) {
    const auto& b = m.bodies[m.base_index];
    merge_into(c.body[3], b.mass_kg, from_base(Vec2(b.com_m[0], b.com_m[1])), b.inertia_kgm2[2]);
  } else {
    fill_body(0, m.base_index);
  }
  // Joints in topological order (parents first); joint k moves chain body k + 1.
  std::vector<bool> placed(m.joints.size(), false);
  std::vector<int> model_coordinate_of_joint(m.joints.size());
  for (size_t ji = 0, k = 0; ji < m.joints.size(); ++ji) model_coordinate_of_joint[ji] = static_cast<int>(k++);
  for (int k = first; k < c.dof;) {
    const int before = k;
    for (size_t ji = 0; ji < m.joints.size(); ++ji) {
      const Joint& j = m.joints[ji];
      if (placed[ji] || chain_of_body[j.parent_index] < 0) continue;
      ChainJoint& cj = c.joint[k];
      cj.parent = chain_of_body[j.parent_index];
      cj.location_in_parent_m = Vec2(j.frame_in_parent.position_m[0], j.frame_in_parent.position_m[1]);
      cj.parent_frame_angle_rad = j.frame_in_parent.orientation_rad[2];
      if (j.parent_index == m.base_index) {
        cj.location_in_parent_m = from_base(cj.location_in_parent_m);
        cj.parent_frame_angle_rad += c.base_in_body_angle_rad;
      }
      cj.location_in_child_m = Vec2(j.frame_in_child.position_m[0], j.frame_in_child.position_m[1]);
      cj.child_frame_angle_rad = j.frame_in_child.orientation_rad[2];
      cj.ancestors = (cj.parent == 0 ? 0u : c.joint[cj.parent - 1].ancestors) | (1u << k);
      c.model_coordinate[k] = model_coordinate_of_joint[ji];
      chain_of_body[j.child_index] = k + 1;
      fill_body(k + 1, j.child_index);
      placed[ji] = true;
      ++k;
    }
    if (k == before) throw Error("model '" + m.name + "': joints do not form a tree rooted at the base");
  }
  for (const auto& l : m.laws) {
    int k = first;
    while (c.model_coordinate[k] != model_coordinate_of_joint[l.joint_index]) ++k;
    const int states = laws::joint_state_count(l.law);
    c.law[c.laws++] = {k, l.law, c.law_states, states, laws::blend_ends(l.law)};
    c.law_states += states;
  }
  auto surface = [&](int si) {
    const ContactSurface& s = m.surfaces[si];
    ChainSurface cs;
    cs.body = chain_of_body[s.body_index];
    cs.position_m = Vec2(s.frame.position_m[0], s.frame.position_m[1]);
    cs.half_space = s.shape == ShapeKind::kHalfSpace;
    cs.radius_m = cs.half_space ? 0.0 : s.radius_m;
    double a = s.frame.orientation_rad[2];
    if (s.body_index == m.base_index) cs.position_m = from_base(cs.position_m), a += c.base_in_body_angle_rad;
    cs.outward_normal = -Vec2(std::cos(a), std::sin(a));  // half-space occupies x > 0 of its frame
    double reach = 0.0;
    Vec2 from = cs.position_m;  // in the frame of body b
    for (int b = cs.body; b > 0; b = c.joint[b - 1].parent) {
      const ChainJoint& j = c.joint[b - 1];
      reach += (from - j.location_in_child_m).norm();
      cs.reach_m[b - 1] = reach;
      from = j.location_in_parent_m;  // the joint centre, in the parent's frame
    }
    return cs;
  };
  for (const auto& pr : m.pairs) {
    const PreparedPair pp = prepare_pair(m, pr);
    c.pair[c.pairs++] = {surface(pp.surface1), surface(pp.surface2), pp.parameters};
  }
  for (const auto& s : m.imus) {
    ChainImu imu{chain_of_body[s.body_index], Vec2(s.frame.position_m[0], s.frame.position_m[1]),
                 rotation_xyz(s.frame.orientation_rad), s.accelerometer_range_mps2};
    if (s.body_index == m.base_index) {
      imu.position_m = from_base(imu.position_m);
      imu.R_BS = Eigen::AngleAxisd(c.base_in_body_angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * imu.R_BS;
    }
    c.imu[c.imus++] = imu;
  }
  c.gravity_mps2 = Vec2(m.gravity_mps2[0], m.gravity_mps2[1]);
  c.gravity3_mps2 = Eigen::Vector3d(m.gravity_mps2[0], m.gravity_mps2[1], 0.0);
  c.head = chain_of_body[m.head_index];
  return c;
}

}  // namespace

ChainModel compile_chain(const Model& m) { return compile(m, nullptr); }

ChainModel compile_chain(const Model& m, const ArmDrive& arm) {
  check_arm_drive(arm);
  return compile(m, &arm);
}

}  // namespace ahtsim::chain
