#pragma once
// A Model compiled for the spatial chain engine: a tree of rigid bodies on a prescribed
// base whose joints move their child by rotations about, and translations along, axes
// constant in the joint frame, each axis following one coordinate with slope 1 and offset 0
// (SPEC §1 joints: a rotation_z pin, the fixed-axis joints of translations then body-fixed
// X-Y-Z rotations, and general joints whose spatial transform is of that form, e.g. the
// 3-D neck joint of SPEC §14.3: rotations about z, x, y in that order and an optional
// translation along y). Plain fixed-capacity data, built once per run, no allocation after.
//
// Each joint becomes a sequence of elementary one-coordinate axes, in the order the
// transform applies them (translations along the parent joint frame's axes first, then the
// rotations, each about its axis in the frame the previous rotations left; SPEC §1), with
// one spatial body per axis: the bodies between a joint's axes are massless frames, and the
// last axis's body carries the model body, its mass properties, surfaces, sensors and child
// joints re-expressed in that axis's frame (the joint's child frame M: X_MB = X_BM⁻¹). So
// spatial body b + 1 is moved by axis b, which is chain coordinate b: the articulated-body
// recursion runs over one-coordinate joints only, with a scalar pivot per axis.
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "ahtsim/engine/contact_pair.h"
#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/model/model.h"
#include "ahtsim/model/schema.h"

namespace ahtsim::chain {

constexpr int kMaxSpatialDof = 48;  ///< elementary axes: e.g. 12 joints of 3 rotations and a stretch
constexpr int kMaxSpatialBodies = kMaxSpatialDof + 1;  ///< the base and one body per axis
constexpr int kMaxSpatialPairs = 8;
constexpr int kMaxSpatialImus = 4;

using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;

/// A rigid body's mass properties in its spatial body's frame (zero for the massless
/// frames between a joint's axes).
struct SpatialBody {
  double mass_kg = 0.0;
  Vec3d com_m = Vec3d::Zero();
  Mat3d inertia_com_kgm2 = Mat3d::Zero();  ///< about the COM, in the spatial body's axes
  /// inertia_com_kgm2 is a multiple of the identity, exactly (the same in ground's axes).
  bool isotropic_inertia = false;
  /// The model body's central I_zz in its own axes (Body::inertia_kgm2[2]), which the load on
  /// the base uses as both engines do (engine/outputs.h); 0 for a massless frame.
  double model_inertia_zz_kgm2 = 0.0;
  int model_index = -1;  ///< model body, or -1 for a massless frame between axes
  bool massless_frame = true;  ///< a frame between axes (model_index < 0, no mass): set by compile_spatial
  /// A massless frame whose one child's I^a the recursion uses in place (SpatialAxis::
  /// parent_takes_inertia_in_place): its own inertia storage is never read.
  bool inertia_in_child_slot = false;
};

/// Axis k moves spatial body k + 1 relative to its parent body: the axis frame F sits at a
/// fixed place in the parent, and the child's frame is F rotated about, or translated
/// along, `axis` (a unit vector in F) by coordinate k.
struct SpatialAxis {
  int parent = 0;                      ///< spatial body index
  Mat3d R_PF = Mat3d::Identity();      ///< F's orientation in the parent's frame
  Vec3d p_PF_m = Vec3d::Zero();        ///< F's origin in the parent's frame
  bool p_PF_zero = true;               ///< p_PF_m is exactly zero (F at the parent's origin: skips a product)
  bool R_PF_identity = true;           ///< R_PF is exactly the identity (skips a product)
  Vec3d axis = Vec3d::UnitZ();         ///< unit, in F
  int principal = 2;                   ///< 0, 1, 2 when axis is that unit vector exactly, else −1
  bool rotation = true;                ///< rotation about axis (rad), else translation along it (m)
  /// The parent is a massless frame whose only child is this axis's body (the frames between
  /// a joint's axes): the articulated-body recursion hands it this body's I^a in place.
  bool parent_takes_inertia_in_place = false;
};

struct SpatialLaw {
  int axis = 0;    ///< chain coordinate
  PassiveLaw law;  ///< the model's law variant (model/schema.h)
  laws::ExponentialBlendEnds ends;  ///< laws::blend_ends(law), computed once
};

/// A sphere (radius > 0) or half-space (outward normal in the body frame) on a spatial body.
struct SpatialSurface {
  int body = 0;
  Vec3d position_m = Vec3d::Zero();
  double radius_m = 0.0;
  bool half_space = false;
  Vec3d outward_normal = Vec3d::Zero();
};

struct SpatialPair {
  SpatialSurface surface1, surface2;  ///< ordered as the law wants (half-space first)
  laws::HuntCrossleyPairParameters parameters;
};

struct SpatialImu {
  int body = 0;
  Vec3d position_m = Vec3d::Zero();
  Mat3d R_BS = Mat3d::Identity();  ///< sensor axes in the spatial body's frame
  double range_mps2 = 0.0;
};

struct SpatialModel {
  int dof = 0;     ///< elementary axes (= chain coordinates = moving spatial bodies)
  int bodies = 1;  ///< including the base (index 0)
  std::array<SpatialBody, kMaxSpatialBodies> body;
  std::array<SpatialAxis, kMaxSpatialDof> axis;  ///< parents first
  std::array<int, kMaxSpatialDof> model_coordinate;  ///< axis k's coordinate index in model order
  int laws = 0;
  std::array<SpatialLaw, 2 * kMaxSpatialDof> law;
  int pairs = 0;
  std::array<SpatialPair, kMaxSpatialPairs> pair;
  int imus = 0;
  std::array<SpatialImu, kMaxSpatialImus> imu;
  Vec3d gravity_mps2 = Vec3d::Zero();
  int head = 0;  ///< spatial body of the head
  /// The head's model frame in its spatial body's frame (X_MB of the head's joint): the
  /// head's angle relative to the torso is read from the model frames, as Simbody reads it.
  Mat3d R_head_model = Mat3d::Identity();
  Vec3d p_head_model_m = Vec3d::Zero();
};

/// Why a model cannot run on the spatial chain engine, or nothing when it can.
std::optional<std::string> spatial_disqualification(const Model& model);

/// Compiles a model on a prescribed base; throws ahtsim::Error with the disqualification
/// when it does not qualify.
SpatialModel compile_spatial(const Model& model);

}  // namespace ahtsim::chain
