#pragma once
// Equations of motion of a spatial chain on a prescribed base (SPEC §2, thesis Eq. 2.5),
//     M(q) q̈ = τ_passive(q, q̇) + τ_contact(q, q̇) + G(q) + C(q, q̇) + τ_ext,
// solved for q̈ by the articulated-body algorithm (Featherstone 2008, Rigid Body Dynamics
// Algorithms, §7.3, Table 7.1) in 6-D spatial vectors (angular; linear), all expressed in
// one frame: ground's axes at the point O where the base origin is at that instant. So no
// spatial transforms are needed between bodies, and positions are kept relative to the
// base origin (the physics sees differences only) so that nothing loses digits when the base
// is far from ground's origin. For elementary axis k moving body b = k + 1 from parent p:
//     s_k = (u; x_F × u) for a rotation about the unit axis u through x_F, (0; d) for a
//           translation along d (u, d, x_F in ground, O-relative),
//     v_b = v_p + s_k q̇_k,   c_k = v_p ×ₘ s_k q̇_k   (s_k is fixed in the parent),
//     a_b = a_p + c_k + s_k q̈_k,
// with the base's spatial velocity and acceleration prescribed (spatial_base_state). Body
// forces: gravity m g at the COM, Hunt–Crossley contact at its point (SPEC §4), an applied
// head load, and the bias v ×* I v. Each axis's pivot D_k = s_kᵀ I^A s_k is a scalar, the
// massless frames between a joint's axes (spatial_model.h) carry the inertia of what is
// outboard of them, and no allocation happens: fixed-capacity storage throughout.
// These are pure functions of (model, base state, q, q̇): no solver, no I/O.
#include <array>

#include <Eigen/Core>

#include "ahtsim/engine/chain/spatial_model.h"
#include "ahtsim/motion/base_motion.h"

namespace ahtsim::chain {

using SpatialVector = Eigen::Matrix<double, 6, 1>;
using SpatialMatrix = Eigen::Matrix<double, 6, 6>;
using SpatialVectorN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSpatialDof, 1>;

/// The prescribed base's motion in ground as a rigid body: orientation and origin, angular
/// velocity and acceleration, and the origin's velocity and acceleration.
struct SpatialBaseState {
  Mat3d R_GB = Mat3d::Identity();
  Vec3d origin_m = Vec3d::Zero();
  Vec3d angular_velocity_radps = Vec3d::Zero();
  Vec3d angular_acceleration_radps2 = Vec3d::Zero();
  Vec3d velocity_mps = Vec3d::Zero();
  Vec3d acceleration_mps2 = Vec3d::Zero();
  /// The pose it was made from (motion/base_motion.h), recorded as the run's base pose.
  PlanarPose pose;
  OutOfPlanePose out_of_plane_pose;
};

/// The one place the spatial engine reads the base motion: the base's full spatial pose
/// (motion/base_motion.h: x, y, z in ground and the body-fixed X-Y-Z angles roll, twist,
/// pitch; the planar pose when the out-of-plane part is zero) and its first two time
/// derivatives as a rigid-body motion, exactly as the Simbody engine's prescribed Bushing
/// moves the base (SPEC §1, §5.1): R_GB = R_x(roll) R_y(twist) R_z(pitch), the origin
/// translated in ground, the angles' rates the Bushing's generalized speeds.
SpatialBaseState spatial_base_state(const BaseKinematics& base);

/// An external load on the head for one instant (motion/head_load.h), set by the caller.
struct SpatialHeadLoad {
  bool active = false;
  bool in_head_frame = true;          ///< components in the head's model frame, else ground
  Vec3d point_m = Vec3d::Zero();      ///< point of application in the head's model frame
  Vec3d force_N = Vec3d::Zero();
  Vec3d torque_Nm = Vec3d::Zero();
};

/// Everything computed for one (t, q, q̇): reused between calls.
struct SpatialWorkspace {
  SpatialHeadLoad head_load;  ///< input (inactive by default)
  // Output: the applied head load in ground (point O-relative), after the forward dynamics.
  Vec3d head_load_point_m = Vec3d::Zero(), head_load_force_N = Vec3d::Zero(), head_load_torque_Nm = Vec3d::Zero();
  Vec3d base_origin_m = Vec3d::Zero();  ///< O in ground
  // Per body (0 = base): orientation in ground, origin (O-relative), spatial velocity and
  // acceleration at O (acceleration: the base's and the velocity-product terms after the
  // kinematics; with q̈ after the forward dynamics), COM (O-relative) and its velocity.
  std::array<Mat3d, kMaxSpatialBodies> R;
  std::array<Vec3d, kMaxSpatialBodies> origin, com, v_com;
  std::array<Mat3d, kMaxSpatialBodies> inertia_com;  ///< central inertia in ground (kg·m²), after the dynamics
  std::array<SpatialVector, kMaxSpatialBodies> v, a;
  // Per axis: motion axis s_k and velocity-product acceleration c_k (both at O, ground).
  std::array<SpatialVector, kMaxSpatialDof> s, c;
  std::array<double, kMaxSpatialDof> sin_q, cos_q;  ///< of each rotation axis's angle, after the kinematics
  std::array<double, kMaxSpatialDof> joint_torque;  ///< the laws' generalized force (N·m or N)
  std::array<double, kMaxSpatialPairs> contact_force_N;  ///< normal force per pair
  std::array<double, kMaxSpatialPairs> contact_depth_m;  ///< signed penetration per pair
  // Articulated-body recursion: inertia and bias force per body, and per axis U = I^A s,
  // 1 / D and u = τ − sᵀ p^A. art_inertia is the recursion's storage: after it, an entry
  // holds the I^a last passed through it (compute_spatial_forward_dynamics); the entry of a
  // frame that takes its child's I^a in place (SpatialBody::inertia_in_child_slot) is unused.
  std::array<SpatialMatrix, kMaxSpatialBodies> art_inertia;
  std::array<SpatialVector, kMaxSpatialBodies> art_bias;
  std::array<SpatialVector, kMaxSpatialDof> art_U;
  std::array<double, kMaxSpatialDof> art_inv_D, art_u;
  SpatialVectorN qdd;
  explicit SpatialWorkspace(int dof);
};

/// Positions and velocities of every body, the motion axes and velocity-product terms.
void compute_spatial_kinematics(const SpatialModel& c, const SpatialBaseState& base, const double* q, const double* qd,
                                SpatialWorkspace& w);
/// The velocities alone (v, c_k, the COMs' velocities) and the base's acceleration, at the
/// positions and motion axes already in w (compute_spatial_kinematics calls it).
void compute_spatial_velocities(const SpatialModel& c, const SpatialBaseState& base, const double* qd, SpatialWorkspace& w);
/// The contact normal forces alone into w.contact_force_N (after the kinematics).
void compute_spatial_contact_forces(const SpatialModel& c, SpatialWorkspace& w);
/// Forward dynamics: kinematics, forces, q̈ into w.qdd by the articulated-body recursion,
/// and every body's spatial acceleration into w.a.
void compute_spatial_forward_dynamics(const SpatialModel& c, const SpatialBaseState& base, const double* q,
                                      const double* qd, SpatialWorkspace& w);

/// A_q = ∂q̈/∂q and A_v = ∂q̈/∂q̇ at (q, q̇) (column-major n × n, leading dimension ld), by
/// forward differences with CVODE's increments of the inverse-dynamics residual: with
/// q̈₀ = q̈(q, q̇) held fixed, r(q', q̇') = ID(q', q̇', q̈₀) − τ(q', q̇') = M(q')(q̈₀ − q̈(q', q̇')),
/// so ∂q̈/∂x = −M(q)⁻¹ ∂r/∂x for x = q or q̇. A column costs the velocities (for A_q also the
/// positions outboard of the perturbed axis) and a Newton–Euler pass (6-vectors only,
/// Featherstone 2008 §5.3) instead of an articulated-body recursion with its 6 × 6
/// inertias, and M⁻¹ is applied in O(n) by w's articulated-body factors. A_v's columns are
/// the forward differences of q̈ itself (M does not change with q̇); A_q's differ from
/// those by O(h) (M(q)⁻¹ for M(q + h e_j)⁻¹), the order of either difference's truncation.
/// `w` holds compute_spatial_forward_dynamics at (q, q̇) (same base and head load);
/// `scratch` is overwritten.
void compute_spatial_acceleration_jacobian(const SpatialModel& c, const SpatialBaseState& base, const double* q,
                                           const double* qd, const SpatialWorkspace& w, SpatialWorkspace& scratch,
                                           double* A_q, double* A_v, int ld);

/// The residual's derivatives R_q = −∂r/∂q = M A_q and R_v = −∂r/∂q̇ = M A_v, the columns
/// compute_spatial_acceleration_jacobian computes before applying M⁻¹ (same arguments):
/// with compute_spatial_mass_matrix, the Newton matrix in mass-matrix form
/// (cvode_solver.h), which needs no M⁻¹.
void compute_spatial_residual_jacobian(const SpatialModel& c, const SpatialBaseState& base, const double* q,
                                       const double* qd, const SpatialWorkspace& w, SpatialWorkspace& scratch,
                                       double* R_q, double* R_v, int ld);

/// The joint-space mass matrix M(q) (column-major n × n, leading dimension ld) by the
/// composite-rigid-body algorithm (Featherstone 2008 §6.2, Table 6.2) in the one frame:
/// body b's composite inertia I^c_b (its own and its subtree's spatial inertias at O) and
/// M_ik = s_iᵀ I^c_{k+1} s_k for each axis i between axis k and the base. `w` holds
/// compute_spatial_forward_dynamics at q (its COMs, central inertias and motion axes).
void compute_spatial_mass_matrix(const SpatialModel& c, const SpatialWorkspace& w, double* M, int ld);

/// The classical acceleration (ground) of the point of body b at O-relative position r_m,
/// from its spatial acceleration (after the forward dynamics).
Vec3d spatial_point_acceleration(const SpatialWorkspace& w, int b, const Vec3d& r_m);

/// Kinetic, gravitational and the joint laws' elastic energy (J) after the kinematics
/// (contact energy excluded).
struct SpatialEnergy {
  double kinetic_J, gravity_J, elastic_J;
  double total() const { return kinetic_J + gravity_J + elastic_J; }
};
SpatialEnergy compute_spatial_energy(const SpatialModel& c, const double* q, const SpatialWorkspace& w);

}  // namespace ahtsim::chain
