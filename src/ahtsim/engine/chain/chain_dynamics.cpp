#include "ahtsim/engine/chain/chain_dynamics.h"

#include <cmath>
#include <utility>

#include "ahtsim/engine/chain/pair_contact.h"
#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/laws/joint_law.h"

namespace ahtsim::chain {
namespace {

// ẑ × r in the plane.
inline Vec2 perp(const Vec2& r) { return Vec2(-r.y(), r.x()); }
// R(φ_b) r with the body's cached cosine and sine.
inline Vec2 rotate(const ChainWorkspace& w, int b, const Vec2& r) {
  const double c = w.cos_angle[b], s = w.sin_angle[b];
  return Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y());
}
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector3d v3(const Vec2& v) { return Eigen::Vector3d(v.x(), v.y(), 0.0); }

// A surface point's position, velocity and the body's angular velocity, in ground.
laws::ContactSphere sphere_state(const ChainSurface& s, const ChainWorkspace& w) {
  const int b = s.body;
  const Vec2 r = rotate(w, b, s.position_m);
  laws::ContactSphere sp;
  sp.centre_m = v3(w.origin[b] + r);
  sp.velocity_mps = v3(w.v_origin[b] + w.omega[b] * perp(r));
  sp.angular_velocity_radps = Eigen::Vector3d(0, 0, w.omega[b]);
  sp.radius_m = s.radius_m;
  return sp;
}

// Where the pair's surfaces touch, from the bodies' current kinematics.
laws::ContactKinematics pair_kinematics(const ChainPair& pr, const ChainWorkspace& w) {
  return pair_contact_kinematics(
      pr, [&](const ChainSurface& s) { return sphere_state(s, w); },
      [&](const ChainSurface& s) { return v3(rotate(w, s.body, s.outward_normal)); });
}

// Adds a force F (ground) applied at point p on body b to the body's force accumulators
// (the base is prescribed: forces on it do no generalized work).
void add_point_force(int b, const Vec2& p, const Vec2& F, ChainWorkspace& w) {
  if (b == 0) return;
  w.body_force[b - 1] += F;
  w.body_moment[b - 1] += cross(p, F);
}

// Adds each subtree's sums into its parent joint's (reverse topological order).
template <class T>
void sweep_up(const ChainModel& c, std::array<T, kMaxDof>& x) {
  for (int k = c.dof - 1; k >= 0; --k)
    if (const int p = c.joint[k].parent; p > 0) x[p - 1] += x[k];
}

}  // namespace

ChainWorkspace::ChainWorkspace(int dof) : mass_matrix(dof, dof), generalized_force(dof), qdd(dof) {
  applied_joint_torque.fill(0.0);
  contact_force_N.fill(0.0);
  contact_depth_m.fill(0.0);
}

void compute_angles_and_rates(const ChainModel& c, const BaseKinematics& base, const double* q, const double* qd,
                              ChainWorkspace& w) {
  w.angle[0] = base.position.pitch_rad;
  w.omega[0] = base.velocity.pitch_rad;
  w.alpha[0] = base.acceleration.pitch_rad;
  w.base_origin_m = Vec2(base.position.x_m, base.position.y_m);
  for (int k = 0; k < c.dof; ++k) {
    const ChainJoint& j = c.joint[k];
    const int p = j.parent, b = k + 1;
    w.angle[b] = w.angle[p] + j.parent_frame_angle_rad + q[k] - j.child_frame_angle_rad;
    w.omega[b] = w.omega[p] + qd[k];
    w.alpha[b] = w.alpha[p];
  }
}

bool pairs_certainly_apart(const ChainModel& c, const ChainWorkspace& w, const double* dq) {
  auto moved = [&](const ChainSurface& s) {
    double d = 0.0;
    for (int b = s.body; b > 0; b = c.joint[b - 1].parent) d += s.reach_m[b - 1] * std::abs(dq[b - 1]);
    return d;
  };
  for (int i = 0; i < c.pairs; ++i) {
    const ChainPair& pr = c.pair[i];
    if (pr.surface1.half_space && pr.surface1.body != 0) return false;  // its normal turns too
    if (!(w.contact_depth_m[i] + moved(pr.surface1) + moved(pr.surface2) < 0.0)) return false;
  }
  return true;
}

void compute_kinematics(const ChainModel& c, const BaseKinematics& base, const double* q, const double* qd,
                        ChainWorkspace& w) {
  compute_angles_and_rates(c, base, q, qd, w);
  ::sincos(w.angle[0], &w.sin_angle[0], &w.cos_angle[0]);
  // Positions are kept relative to the base origin (the physics only sees differences), so
  // the composite-body sums about the origin lose no digits when the base is far from ground's.
  w.origin[0] = Vec2::Zero();
  w.v_origin[0] = Vec2(base.velocity.x_m, base.velocity.y_m);
  w.a_origin[0] = Vec2(base.acceleration.x_m, base.acceleration.y_m);
  for (int k = 0; k < c.dof; ++k) {
    const ChainJoint& j = c.joint[k];
    const int p = j.parent, b = k + 1;
    const Vec2 r1 = rotate(w, p, j.location_in_parent_m);  // parent origin → joint centre
    const Vec2 J = w.origin[p] + r1;
    w.joint_centre[k] = J;
    ::sincos(w.angle[b], &w.sin_angle[b], &w.cos_angle[b]);
    const Vec2 r2 = -rotate(w, b, j.location_in_child_m);  // joint centre → child origin
    w.origin[b] = J + r2;
    const Vec2 vJ = w.v_origin[p] + w.omega[p] * perp(r1);
    const Vec2 aJ = w.a_origin[p] + w.alpha[p] * perp(r1) - w.omega[p] * w.omega[p] * r1;
    w.v_origin[b] = vJ + w.omega[b] * perp(r2);
    w.a_origin[b] = aJ + w.alpha[b] * perp(r2) - w.omega[b] * w.omega[b] * r2;
  }
  for (int b = 1; b < c.bodies; ++b) {
    const Vec2 rc = rotate(w, b, c.body[b].com_m);
    w.com[b] = w.origin[b] + rc;
    w.v_com[b] = w.v_origin[b] + w.omega[b] * perp(rc);
    w.a_com[b] = w.a_origin[b] + w.alpha[b] * perp(rc) - w.omega[b] * w.omega[b] * rc;
  }
}

void compute_mass_matrix(const ChainModel& c, ChainWorkspace& w) {
  for (int k = 0; k < c.dof; ++k) {
    const ChainBody& b = c.body[k + 1];
    const Vec2& x = w.com[k + 1];
    w.sub_mass[k] = b.mass_kg;
    w.sub_first_moment[k] = b.mass_kg * x;
    w.sub_second_moment[k] = b.mass_kg * x.squaredNorm() + b.inertia_zz_kgm2;
  }
  sweep_up(c, w.sub_mass);
  sweep_up(c, w.sub_first_moment);
  sweep_up(c, w.sub_second_moment);
  MatrixN& M = w.mass_matrix;
  M.setZero();
  for (int k = 0; k < c.dof; ++k) {
    const Vec2& J = w.joint_centre[k];
    const Vec2 h = w.sub_first_moment[k] - w.sub_mass[k] * J;  // Σ m (c − J_k)
    const double I = w.sub_second_moment[k] - 2 * J.dot(w.sub_first_moment[k]) + w.sub_mass[k] * J.squaredNorm();
    const unsigned anc = c.joint[k].ancestors;
    for (int l = 0; l <= k; ++l)
      if (anc & (1u << l)) M(k, l) = M(l, k) = I + (J - w.joint_centre[l]).dot(h);
  }
}

void compute_body_forces(const ChainModel& c, const double* q, const double* qd, ChainWorkspace& w) {
  // Body forces: gravity and the inertial terms with q̈ = 0 at each COM, then contact.
  for (int k = 0; k < c.dof; ++k) {
    const int b = k + 1;
    const Vec2 F = c.body[b].mass_kg * (c.gravity_mps2 - w.a_com[b]);
    w.body_force[k] = F;
    w.body_moment[k] = cross(w.com[b], F) - c.body[b].inertia_zz_kgm2 * w.alpha[b];
  }
  w.head_load_force_N = Vec2::Zero();
  if (w.head_load.active) {  // the prescribed head load (quasi-static experiments, SPEC §9)
    const int h = c.head;
    const ChainHeadLoad& l = w.head_load;
    const Vec2 F = l.in_head_frame ? rotate(w, h, l.force_N) : l.force_N;  // z rotations: torque unchanged
    w.head_load_point_m = w.origin[h] + rotate(w, h, l.point_m);
    w.head_load_force_N = F;
    add_point_force(h, w.head_load_point_m, F, w);
    if (h > 0) w.body_moment[h - 1] += l.torque_Nm;
  }
  for (int i = 0; i < c.pairs; ++i) {
    const ChainPair& pr = c.pair[i];
    const laws::ContactKinematics k = pair_kinematics(pr, w);
    w.contact_force_N[i] = pair_normal_force(pr.parameters, k);
    w.contact_depth_m[i] = k.signed_penetration_m;
    if (!k.in_contact) continue;
    const Eigen::Vector3d F = laws::hunt_crossley_force_on_surface2(pr.parameters, k);
    const Vec2 F2(F.x(), F.y()), p(k.point_m.x(), k.point_m.y());
    add_point_force(pr.surface2.body, p, F2, w);
    add_point_force(pr.surface1.body, p, -F2, w);
  }
  for (int k = 0; k < c.dof; ++k) w.joint_torque[k] = w.applied_joint_torque[k];
  for (int i = 0; i < c.laws; ++i) {
    const ChainLaw& l = c.law[i];
    const int k = l.joint;
    w.joint_torque[k] += l.states && w.law_states ? laws::joint_torque(l.law, q[k], qd[k], w.law_states + l.first_state)
                                                  : laws::joint_torque(l.law, l.ends, q[k], qd[k]);
  }
}

void compute_law_state_derivatives(const ChainModel& c, const double* q, const double* qd, const double* h, double* hdot) {
  for (int i = 0; i < c.laws; ++i) {
    const ChainLaw& l = c.law[i];
    if (l.states) laws::joint_state_derivative(l.law, q[l.joint], qd[l.joint], h + l.first_state, hdot + l.first_state);
  }
}

void compute_generalized_forces(const ChainModel& c, const double* q, const double* qd, ChainWorkspace& w) {
  compute_body_forces(c, q, qd, w);
  w.sub_force = w.body_force;
  w.sub_moment = w.body_moment;
  sweep_up(c, w.sub_force);
  sweep_up(c, w.sub_moment);
  VectorN& Q = w.generalized_force;
  for (int k = 0; k < c.dof; ++k) Q[k] = w.sub_moment[k] - cross(w.joint_centre[k], w.sub_force[k]) + w.joint_torque[k];
}

void solve_articulated_body(const ChainModel& c, ChainWorkspace& w) {
  // Spatial (planar) vectors about the base origin P, ordered (rotation, x, y): a joint's
  // motion s_k = (1, J_k.y, −J_k.x), i.e. q̇_k ẑ × (x − J_k) at a point x; a force (n_P, F);
  // a body's inertia Î = [[I_c + m|c|², −m c_y, m c_x], [−m c_y, m, 0], [m c_x, 0, m]].
  // All in one frame, so no spatial transforms. The bias (q̈ = 0) accelerations are in the
  // body forces already: what remains is Σ_subtree s_kᵀ(Î Ã + b) = τ_k, with Ã the bodies'
  // acceleration fields from q̈ alone and b = −(body moment, body force).
  for (int k = 0; k < c.dof; ++k) {
    const ChainBody& b = c.body[k + 1];
    const Vec2& x = w.com[k + 1];
    const double m = b.mass_kg;
    w.art_inertia[k] = {b.inertia_zz_kgm2 + m * x.squaredNorm(), -m * x.y(), m * x.x(), m, 0.0, m};
    w.art_bias[k] = {-w.body_moment[k], -w.body_force[k].x(), -w.body_force[k].y()};
  }
  for (int k = c.dof - 1; k >= 0; --k) {  // children before parents
    const auto& I = w.art_inertia[k];     // I00 I01 I02 I11 I12 I22
    const auto& p = w.art_bias[k];
    const double s1 = w.joint_centre[k].y(), s2 = -w.joint_centre[k].x();
    auto& U = w.art_U[k];
    U = {I[0] + I[1] * s1 + I[2] * s2, I[1] + I[3] * s1 + I[4] * s2, I[2] + I[4] * s1 + I[5] * s2};
    const double D = U[0] + s1 * U[1] + s2 * U[2];
    w.art_inv_D[k] = 1.0 / D;
    w.art_u[k] = w.joint_torque[k] - (p[0] + s1 * p[1] + s2 * p[2]);
    const int parent = c.joint[k].parent;
    if (parent == 0) continue;  // the base is prescribed
    auto& Ip = w.art_inertia[parent - 1];
    auto& pp = w.art_bias[parent - 1];
    const double invD = w.art_inv_D[k], uD = w.art_u[k] * invD;
    Ip[0] += I[0] - U[0] * U[0] * invD, Ip[1] += I[1] - U[0] * U[1] * invD, Ip[2] += I[2] - U[0] * U[2] * invD;
    Ip[3] += I[3] - U[1] * U[1] * invD, Ip[4] += I[4] - U[1] * U[2] * invD, Ip[5] += I[5] - U[2] * U[2] * invD;
    pp[0] += p[0] + U[0] * uD, pp[1] += p[1] + U[1] * uD, pp[2] += p[2] + U[2] * uD;
  }
  for (int k = 0; k < c.dof; ++k) {  // parents before children; the base's field is zero
    const int parent = c.joint[k].parent;
    static constexpr std::array<double, 3> kZero{0.0, 0.0, 0.0};
    const auto& A = parent == 0 ? kZero : w.art_accel[parent - 1];
    const auto& U = w.art_U[k];
    const double qdd = (w.art_u[k] - (U[0] * A[0] + U[1] * A[1] + U[2] * A[2])) * w.art_inv_D[k];
    w.qdd[k] = qdd;
    w.art_accel[k] = {A[0] + qdd, A[1] + w.joint_centre[k].y() * qdd, A[2] - w.joint_centre[k].x() * qdd};
  }
}

void compute_contact_forces(const ChainModel& c, ChainWorkspace& w) {
  for (int i = 0; i < c.pairs; ++i) {
    const laws::ContactKinematics k = pair_kinematics(c.pair[i], w);
    w.contact_force_N[i] = pair_normal_force(c.pair[i].parameters, k);
    w.contact_depth_m[i] = k.signed_penetration_m;
  }
}

void finish_accelerations(const ChainModel& c, ChainWorkspace& w) {
  // Forward sweep as in compute_kinematics, now with q̈.
  for (int k = 0; k < c.dof; ++k) {
    const int p = c.joint[k].parent, b = k + 1;
    const Vec2 r1 = w.joint_centre[k] - w.origin[p], r2 = w.origin[b] - w.joint_centre[k];
    w.alpha[b] = w.alpha[p] + w.qdd[k];
    const Vec2 aJ = w.a_origin[p] + w.alpha[p] * perp(r1) - w.omega[p] * w.omega[p] * r1;
    w.a_origin[b] = aJ + w.alpha[b] * perp(r2) - w.omega[b] * w.omega[b] * r2;
    const Vec2 rc = w.com[b] - w.origin[b];
    w.a_com[b] = w.a_origin[b] + w.alpha[b] * perp(rc) - w.omega[b] * w.omega[b] * rc;
  }
}

void compute_forward_dynamics(const ChainModel& c, const BaseKinematics& base, const double* q, const double* qd,
                              ChainWorkspace& w) {
  compute_kinematics(c, base, q, qd, w);
  compute_body_forces(c, q, qd, w);
  solve_articulated_body(c, w);
  finish_accelerations(c, w);
}

ChainEnergy compute_energy(const ChainModel& c, const double* q, const ChainWorkspace& w) {
  ChainEnergy e{0, 0, 0};
  for (int b = 1; b < c.bodies; ++b) {
    e.kinetic_J += 0.5 * c.body[b].mass_kg * w.v_com[b].squaredNorm() + 0.5 * c.body[b].inertia_zz_kgm2 * w.omega[b] * w.omega[b];
    e.gravity_J -= c.body[b].mass_kg * c.gravity_mps2.dot(w.base_origin_m + w.com[b]);
  }
  for (int i = 0; i < c.laws; ++i) {
    const ChainLaw& l = c.law[i];
    e.elastic_J += laws::joint_elastic_energy(l.law, q[l.joint]);
  }
  return e;
}

}  // namespace ahtsim::chain
