#pragma once
// A Model compiled for the sagittal-chain engine: a planar tree of bodies on one-DOF
// rotation_z joints, rooted at a prescribed base (the infant, lamb and phantom families).
// Plain fixed-capacity data, built once per run (or shared by many runs), no allocation
// afterwards.
//
// The torque-driven shaker (SPEC §14.1, motion/arm_drive.h) compiles to a fixed-base chain:
// body 0 is ground (held still), chain joints 0, 1, 2 are the modelled arm's shoulder, elbow
// and wrist pins (bodies 1–3: upper arm, forearm, hand), the infant's torso is welded to the
// hand (its mass merged into body 3, its frame at base_in_body_m, turned by
// base_in_body_angle_rad), and the infant's joints follow (3 + 8 coordinates for the infant).
// The arm lives in the shaker frame S, which is ground G turned half a turn about y
// (shaker/arm_motion.h): a rotation θ about z_S is −θ about z_G, so each arm chain
// coordinate is minus the joint angle of shaker/arm.h (and its generalized force minus the
// joint torque), and each segment's chain frame is turned by −Θ_i (Θ_i the segment's
// absolute angle in S) with the segment along its −y, the COM at (0, −com_from_proximal).
//
// Planar reduction (exact for this class): every joint axis is parallel to ground z, so
// each body's angular velocity is ω ẑ and only the in-plane COM (x, y) and I_zz enter the
// equations of motion; out-of-plane terms are constraint reactions the pins carry.
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "ahtsim/engine/contact_pair.h"
#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/model/model.h"
#include "ahtsim/model/schema.h"
#include "ahtsim/motion/arm_drive.h"

namespace ahtsim::chain {

constexpr int kMaxBodies = 16;  ///< base + up to 15 moving bodies
constexpr int kMaxDof = kMaxBodies - 1;
constexpr int kMaxPairs = 8;
constexpr int kMaxImus = 4;
/// The rate-dependent laws' internal states (SPEC §14.4), all laws together.
constexpr int kMaxLawStates = 48;

using Vec2 = Eigen::Vector2d;

struct ChainBody {
  double mass_kg = 0.0;
  Vec2 com_m = Vec2::Zero();
  double inertia_zz_kgm2 = 0.0;  ///< about the COM
  int model_index = -1;
};

/// Joint k moves chain body k + 1 relative to its parent.
struct ChainJoint {
  int parent = 0;                              ///< chain body index
  Vec2 location_in_parent_m = Vec2::Zero();    ///< joint frame origin in the parent
  double parent_frame_angle_rad = 0.0;         ///< joint frame orientation (about z) in the parent
  Vec2 location_in_child_m = Vec2::Zero();
  double child_frame_angle_rad = 0.0;
  /// Ancestor joints of this joint's child, including itself, as a bit mask.
  unsigned ancestors = 0;
};

struct ChainLaw {
  int joint = 0;
  PassiveLaw law;  ///< the model's law variant (model/schema.h)
  /// Its internal states (laws/joint_law.h): `states` of them from index `first_state` of
  /// the chain's law states.
  int first_state = 0;
  int states = 0;
  laws::ExponentialBlendEnds ends;  ///< laws::blend_ends(law), computed once
};

/// A sphere (radius > 0) or half-space (radius = 0; outward normal in the body frame).
struct ChainSurface {
  int body = 0;
  Vec2 position_m = Vec2::Zero();
  double radius_m = 0.0;
  bool half_space = false;
  Vec2 outward_normal = Vec2::Zero();
  /// Per joint: an upper bound on the distance from the joint centre to position_m in any
  /// configuration (the lengths of the rigid segments between them), 0 for joints that do
  /// not move the surface. A change Δq moves position_m by at most Σ reach_m[k] |Δq_k|.
  std::array<double, kMaxDof> reach_m{};
};

struct ChainPair {
  ChainSurface surface1, surface2;  ///< ordered as the law wants (half-space first)
  laws::HuntCrossleyPairParameters parameters;
};

struct ChainImu {
  int body = 0;
  Vec2 position_m = Vec2::Zero();
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();  ///< sensor axes in the body frame (3-D)
  double range_mps2 = 0.0;
};

struct ChainModel {
  int dof = 0;     ///< number of joints (= moving bodies)
  int bodies = 1;  ///< including the base (index 0)
  std::array<ChainBody, kMaxBodies> body;
  std::array<ChainJoint, kMaxDof> joint;  ///< in an order where parents come first
  std::array<int, kMaxDof> model_coordinate;  ///< joint k's coordinate index in model order
  int laws = 0;
  std::array<ChainLaw, 2 * kMaxDof> law;
  /// The laws' internal states, all laws together (0 for elastic laws only). They follow
  /// (q, q̇) in the engine's state vector.
  int law_states = 0;
  int pairs = 0;
  std::array<ChainPair, kMaxPairs> pair;
  int imus = 0;
  std::array<ChainImu, kMaxImus> imu;
  Vec2 gravity_mps2 = Vec2::Zero();
  Eigen::Vector3d gravity3_mps2 = Eigen::Vector3d::Zero();
  int head = 0;  ///< chain body index of the head
  /// Torque-driven arm joints at the front of the chain (3), or 0 for a prescribed base.
  int arm_joints = 0;
  /// The chain body that carries the model's base (torso) frame: 0 (the prescribed base
  /// itself) or 3 (the hand, with the torso welded to it), and the torso frame's origin and
  /// orientation in that body's frame (zero for body 0).
  int base_body = 0;
  Vec2 base_in_body_m = Vec2::Zero();
  double base_in_body_angle_rad = 0.0;
  /// The first chain body the model's base carries (the load on the base sums from it).
  int first_carried_body = 1;
};

/// Why a model cannot run on the chain engine, or nothing when it can.
std::optional<std::string> chain_disqualification(const Model& model);

/// Compiles a model on a prescribed base; throws ahtsim::Error with the disqualification
/// when it does not qualify.
ChainModel compile_chain(const Model& model);
/// Compiles the torque-driven arm with the model's base welded at its grip (SPEC §14.1; see
/// above); the same qualification as compile_chain(model).
ChainModel compile_chain(const Model& model, const ArmDrive& arm);

}  // namespace ahtsim::chain
