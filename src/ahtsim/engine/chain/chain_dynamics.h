#pragma once
// Equations of motion of a planar chain on a prescribed base (SPEC §2, thesis Eq. 2.5):
//     M(q) q̈ = τ_passive(q, q̇) + τ_contact(q, q̇) + Jᵀ m (g − a₀)  − Jωᵀ I α₀
// in reduced (relative-angle) coordinates, where a₀ and α₀ are the body accelerations with
// q̈ = 0 (base acceleration, centripetal terms) and J, Jω the COM and angular Jacobians:
//     ∂c_i/∂q_k = ẑ × (c_i − J_k),  ∂φ_i/∂q_k = 1   for every joint k on body i's path,
// J_k the joint centre. M_kl = Σ_i m_i (c_i − J_k)·(c_i − J_l) + I_i over the bodies below
// both joints. With the subtree below joint k summarised by its mass m̄_k, first moment
// h_k = Σ m_i (c_i − J_k) and inertia Ī_k = Σ m_i |c_i − J_k|² + I_i about J_k (composite
// rigid bodies), M_kl = Ī_k + (J_k − J_l)·h_k for l on k's path, and the generalized force
// of the body forces is Q_k = Σ (c_i − J_k) × F_i + M_i = (moment about J_k of the subtree's
// forces): both from one backward sweep, O(n). Then a Cholesky solve, in fixed-capacity Eigen
// storage: no allocation.
// These are pure functions of (model, base kinematics, q, q̇): no solver, no I/O.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "ahtsim/engine/chain/chain_model.h"
#include "ahtsim/motion/base_motion.h"

namespace ahtsim::chain {

using VectorN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
using MatrixN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

/// An external load on the head for one instant (motion/head_load.h), set by the caller
/// before compute_generalized_forces / compute_forward_dynamics.
struct ChainHeadLoad {
  bool active = false;
  bool in_head_frame = true;           ///< force and torque components in the head frame, else ground
  Vec2 point_m = Vec2::Zero();         ///< point of application in the head body frame
  Vec2 force_N = Vec2::Zero();
  double torque_Nm = 0.0;              ///< about z
};

/// Everything computed for one (t, q, q̇): reused between calls.
struct ChainWorkspace {
  ChainHeadLoad head_load;  ///< input: the applied head load at this instant (inactive by default)
  // Output: the applied head load in ground, after compute_generalized_forces.
  Vec2 head_load_point_m = Vec2::Zero();  ///< relative to the base origin, like every position
  Vec2 head_load_force_N = Vec2::Zero();
  // Per body (0 = base): absolute angle, rate, angular acceleration; origin and COM with
  // velocity and acceleration. "0" quantities exclude q̈ until finish_accelerations().
  std::array<double, kMaxBodies> angle, omega, alpha;
  std::array<double, kMaxBodies> cos_angle, sin_angle;
  /// Positions (origin, com, joint_centre) are relative to the base origin, which is at
  /// base_origin_m in ground; velocities and accelerations are absolute.
  Vec2 base_origin_m = Vec2::Zero();
  std::array<Vec2, kMaxBodies> origin, v_origin, a_origin, com, v_com, a_com;
  std::array<Vec2, kMaxDof> joint_centre;
  std::array<double, kMaxPairs> contact_force_N;  ///< normal force per pair
  MatrixN mass_matrix;
  VectorN generalized_force;  ///< right-hand side Q
  VectorN qdd;
  // Subtree sums below each joint (backward sweep), about the ground origin.
  std::array<double, kMaxDof> sub_mass;
  std::array<Vec2, kMaxDof> sub_first_moment;  ///< Σ m c
  std::array<double, kMaxDof> sub_second_moment;  ///< Σ m |c|² + I
  std::array<Vec2, kMaxDof> sub_force;         ///< Σ F (N)
  std::array<double, kMaxDof> sub_moment;      ///< Σ (p × F + M) about the origin (N·m)
  explicit ChainWorkspace(int dof);
};

/// Positions and velocities of every body, and accelerations with q̈ = 0.
void compute_kinematics(const ChainModel& c, const BaseKinematics& base, const double* q, const double* qd,
                        ChainWorkspace& w);
/// M(q) into w.mass_matrix (after compute_kinematics).
void compute_mass_matrix(const ChainModel& c, ChainWorkspace& w);
/// Q (joint laws, contact, gravity, inertial terms) into w.generalized_force and the
/// contact normal forces into w.contact_force_N (after compute_kinematics).
void compute_generalized_forces(const ChainModel& c, const double* q, const double* qd, ChainWorkspace& w);
/// Forward dynamics: all of the above, then q̈ = M⁻¹ Q into w.qdd, then the bodies' full
/// accelerations (finish_accelerations). Afterwards w.mass_matrix holds M's Cholesky
/// factor, not M.
void compute_forward_dynamics(const ChainModel& c, const BaseKinematics& base, const double* q, const double* qd,
                              ChainWorkspace& w);
/// Adds the q̈ contributions to the bodies' accelerations (after w.qdd is set).
void finish_accelerations(const ChainModel& c, ChainWorkspace& w);

/// Kinetic energy, gravitational potential energy and the joint laws' elastic energy (J)
/// after compute_kinematics (contact energy excluded).
struct ChainEnergy {
  double kinetic_J, gravity_J, elastic_J;
  double total() const { return kinetic_J + gravity_J + elastic_J; }
};
ChainEnergy compute_energy(const ChainModel& c, const double* q, const ChainWorkspace& w);

}  // namespace ahtsim::chain
