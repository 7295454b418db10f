#pragma once
// A Model compiled for the sagittal-chain engine: a planar tree of bodies on one-DOF
// rotation_z joints, rooted at a prescribed base (the infant, lamb and phantom families).
// Plain fixed-capacity data, built once per run (or shared by many runs), no allocation
// afterwards.
//
// Planar reduction (exact for this class): every joint axis is parallel to ground z, so
// each body's angular velocity is ω ẑ and only the in-plane COM (x, y) and I_zz enter the
// equations of motion; out-of-plane terms are constraint reactions the pins carry.
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "ahtsim/engine/contact_pair.h"
#include "ahtsim/model/model.h"
#include "ahtsim/model/schema.h"

namespace ahtsim::chain {

constexpr int kMaxBodies = 16;  ///< base + up to 15 moving bodies
constexpr int kMaxDof = kMaxBodies - 1;
constexpr int kMaxPairs = 8;
constexpr int kMaxImus = 4;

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
  int pairs = 0;
  std::array<ChainPair, kMaxPairs> pair;
  int imus = 0;
  std::array<ChainImu, kMaxImus> imu;
  Vec2 gravity_mps2 = Vec2::Zero();
  Eigen::Vector3d gravity3_mps2 = Eigen::Vector3d::Zero();
  int head = 0;  ///< chain body index of the head
};

/// Why a model cannot run on the chain engine, or nothing when it can.
std::optional<std::string> chain_disqualification(const Model& model);

/// Compiles a model; throws ahtsim::Error with the disqualification when it does not qualify.
ChainModel compile_chain(const Model& model);

}  // namespace ahtsim::chain
