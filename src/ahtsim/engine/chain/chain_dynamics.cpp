#include "ahtsim/engine/chain/chain_dynamics.h"

#include <cmath>
#include <utility>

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

laws::ContactHalfSpace half_space_state(const ChainSurface& s, const ChainWorkspace& w) {
  const laws::ContactSphere p = sphere_state(s, w);
  laws::ContactHalfSpace h;
  h.point_m = p.centre_m;
  h.velocity_mps = p.velocity_mps;
  h.angular_velocity_radps = p.angular_velocity_radps;
  h.outward_normal = v3(rotate(w, s.body, s.outward_normal));
  return h;
}

// Adds a force F (ground) applied at point p on body b to the body's force accumulators
// (the base is prescribed: forces on it do no generalized work).
void add_point_force(int b, const Vec2& p, const Vec2& F, ChainWorkspace& w) {
  if (b == 0) return;
  w.sub_force[b - 1] += F;
  w.sub_moment[b - 1] += cross(p, F);
}

// Adds each subtree's sums into its parent joint's (reverse topological order).
template <class T>
void sweep_up(const ChainModel& c, std::array<T, kMaxDof>& x) {
  for (int k = c.dof - 1; k >= 0; --k)
    if (const int p = c.joint[k].parent; p > 0) x[p - 1] += x[k];
}

// Elastic energy of the exponential law: ∫₀^φ T(s) ds by 2-point Gauss–Legendre on each
// piece (exact on the cubic blend; on the exponential branches by the closed form).
double exponential_energy(const ExponentialLaw& e, double phi) {
  const double d = e.blend_half_width_rad;
  auto gauss = [&](double a, double b) {
    const double m = 0.5 * (a + b), h = 0.5 * (b - a), x = h / std::sqrt(3.0);
    return h * (laws::exponential_elastic_torque(e, m - x).torque_Nm + laws::exponential_elastic_torque(e, m + x).torque_Nm);
  };
  if (std::abs(phi) <= d) return gauss(0.0, phi);
  const double blend = phi > 0 ? gauss(0.0, d) : gauss(0.0, -d);
  // Branch beyond ±δ: T = k(e^{Bu} − 1) with u = |φ|; ∫_δ^u = k[(e^{Bu} − e^{Bδ})/B − (u − δ)].
  const double u = std::abs(phi);
  const double k = phi > 0 ? e.k_extension_Nm : e.k_flexion_Nm, B = phi > 0 ? e.B_extension_per_rad : e.B_flexion_per_rad;
  return blend + k * ((std::exp(B * u) - std::exp(B * d)) / B - (u - d));
}

// q̈ = M⁻¹ Q by an in-place Cholesky factorisation M = L Lᵀ (M is symmetric positive
// definite). Written out rather than Eigen::LLT because at n ≈ 8 Eigen's generic blocked
// LLT and triangular solves cost about 0.13 µs of a 0.6 µs evaluation (perf, bench/
// ChainForwardDynamics); these three loops are the textbook algorithm (Golub & Van Loan
// Alg. 4.2.1) on the fixed-capacity storage.
void solve_cholesky(ChainWorkspace& w, int n) {
  MatrixN& L = w.mass_matrix;  // overwritten by its factor (lower triangle)
  double inv_diag[kMaxDof];
  for (int j = 0; j < n; ++j) {
    double d = L(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    const double r = std::sqrt(d), inv = 1.0 / r;
    L(j, j) = r;
    inv_diag[j] = inv;
    for (int i = j + 1; i < n; ++i) {
      double s = L(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv;
    }
  }
  VectorN& x = w.qdd;
  for (int i = 0; i < n; ++i) {  // L z = Q
    double s = w.generalized_force[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s * inv_diag[i];
  }
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ x = z
    double s = x[i];
    for (int k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s * inv_diag[i];
  }
}

}  // namespace

ChainWorkspace::ChainWorkspace(int dof) : mass_matrix(dof, dof), generalized_force(dof), qdd(dof) {
  contact_force_N.fill(0.0);
}

void compute_kinematics(const ChainModel& c, const BaseKinematics& base, const double* q, const double* qd,
                        ChainWorkspace& w) {
  w.angle[0] = base.position.pitch_rad;
  ::sincos(w.angle[0], &w.sin_angle[0], &w.cos_angle[0]);
  w.omega[0] = base.velocity.pitch_rad;
  w.alpha[0] = base.acceleration.pitch_rad;
  // Positions are kept relative to the base origin (the physics only sees differences), so
  // the composite-body sums about the origin lose no digits when the base is far from ground's.
  w.base_origin_m = Vec2(base.position.x_m, base.position.y_m);
  w.origin[0] = Vec2::Zero();
  w.v_origin[0] = Vec2(base.velocity.x_m, base.velocity.y_m);
  w.a_origin[0] = Vec2(base.acceleration.x_m, base.acceleration.y_m);
  for (int k = 0; k < c.dof; ++k) {
    const ChainJoint& j = c.joint[k];
    const int p = j.parent, b = k + 1;
    const Vec2 r1 = rotate(w, p, j.location_in_parent_m);  // parent origin → joint centre
    const Vec2 J = w.origin[p] + r1;
    w.joint_centre[k] = J;
    w.angle[b] = w.angle[p] + j.parent_frame_angle_rad + q[k] - j.child_frame_angle_rad;
    ::sincos(w.angle[b], &w.sin_angle[b], &w.cos_angle[b]);
    w.omega[b] = w.omega[p] + qd[k];
    w.alpha[b] = w.alpha[p];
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

void compute_generalized_forces(const ChainModel& c, const double* q, const double* qd, ChainWorkspace& w) {
  // Body forces: gravity and the inertial terms with q̈ = 0 at each COM, then contact.
  for (int k = 0; k < c.dof; ++k) {
    const int b = k + 1;
    const Vec2 F = c.body[b].mass_kg * (c.gravity_mps2 - w.a_com[b]);
    w.sub_force[k] = F;
    w.sub_moment[k] = cross(w.com[b], F) - c.body[b].inertia_zz_kgm2 * w.alpha[b];
  }
  w.head_load_force_N = Vec2::Zero();
  if (w.head_load.active) {  // the prescribed head load (quasi-static experiments, SPEC §9)
    const int h = c.head;
    const ChainHeadLoad& l = w.head_load;
    const Vec2 F = l.in_head_frame ? rotate(w, h, l.force_N) : l.force_N;  // z rotations: torque unchanged
    w.head_load_point_m = w.origin[h] + rotate(w, h, l.point_m);
    w.head_load_force_N = F;
    add_point_force(h, w.head_load_point_m, F, w);
    if (h > 0) w.sub_moment[h - 1] += l.torque_Nm;
  }
  for (int i = 0; i < c.pairs; ++i) {
    const ChainPair& pr = c.pair[i];
    const laws::ContactSphere s2 = sphere_state(pr.surface2, w);
    const laws::ContactKinematics k =
        pr.surface1.half_space ? laws::half_space_sphere_contact(half_space_state(pr.surface1, w), s2, pr.parameters.stiffness_fraction)
                               : laws::sphere_sphere_contact(sphere_state(pr.surface1, w), s2, pr.parameters.stiffness_fraction);
    w.contact_force_N[i] = 0.0;
    if (!k.in_contact) continue;
    w.contact_force_N[i] = laws::hunt_crossley_normal_force(pr.parameters, k.effective_radius_m, k.penetration_m, k.penetration_rate_mps);
    const Eigen::Vector3d F = laws::hunt_crossley_force_on_surface2(pr.parameters, k);
    const Vec2 F2(F.x(), F.y()), p(k.point_m.x(), k.point_m.y());
    add_point_force(pr.surface2.body, p, F2, w);
    add_point_force(pr.surface1.body, p, -F2, w);
  }
  sweep_up(c, w.sub_force);
  sweep_up(c, w.sub_moment);
  VectorN& Q = w.generalized_force;
  for (int k = 0; k < c.dof; ++k) Q[k] = w.sub_moment[k] - cross(w.joint_centre[k], w.sub_force[k]);
  for (int i = 0; i < c.laws; ++i) {
    const ChainLaw& l = c.law[i];
    const int k = l.joint;
    if (const auto* e = std::get_if<ExponentialLaw>(&l.law)) Q[k] += laws::exponential_joint_torque(*e, q[k], qd[k]);
    else Q[k] += laws::linear_joint_torque(std::get<LinearLaw>(l.law), q[k], qd[k]);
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
  compute_mass_matrix(c, w);
  compute_generalized_forces(c, q, qd, w);
  solve_cholesky(w, c.dof);  // destroys w.mass_matrix (call compute_mass_matrix again to inspect M)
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
    if (const auto* ex = std::get_if<ExponentialLaw>(&l.law)) e.elastic_J += exponential_energy(*ex, q[l.joint] - ex->zero_angle_rad);
    else {
      const auto& lin = std::get<LinearLaw>(l.law);
      const double d = q[l.joint] - lin.zero_angle_rad;
      e.elastic_J += 0.5 * lin.stiffness_Nm_per_rad * d * d;
    }
  }
  return e;
}

}  // namespace ahtsim::chain
