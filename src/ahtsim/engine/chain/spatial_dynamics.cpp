#include "ahtsim/engine/chain/spatial_dynamics.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <Eigen/Geometry>

#include "ahtsim/engine/chain/pair_contact.h"
#include "ahtsim/laws/hunt_crossley.h"
#include "ahtsim/laws/joint_law.h"

namespace ahtsim::chain {
namespace {

inline Vec3d angular(const SpatialVector& v) { return v.head<3>(); }
inline Vec3d linear(const SpatialVector& v) { return v.tail<3>(); }

// Fixed-size halves: Eigen's comma initializer assigns through dynamic-size blocks, which
// cost as much as the rest of the kinematics (docs/performance.md).
inline void set_spatial(SpatialVector& r, const Vec3d& top, const Vec3d& bottom) {
  r.head<3>() = top;
  r.tail<3>() = bottom;
}

inline SpatialVector spatial(const Vec3d& top, const Vec3d& bottom) {
  SpatialVector r;
  set_spatial(r, top, bottom);
  return r;
}

// I^a = I^A − Ũ Uᵀ (Ũ = U / D) in place and I^a c, in one pass over the columns, adding I^a to
// `parent` when given. Each entry sees the operations of `I^A −= Ũ * Uᵀ`, `y = I^a * c` and
// `parent += I^a` in Eigen's order (y's products summed over columns 0 to 5), so the same
// numbers, without storing I^a and reading it back twice.
inline void articulate(SpatialMatrix& IA, const SpatialVector& Ut, const SpatialVector& U, const SpatialVector& c,
                       SpatialVector& Iac, SpatialMatrix* parent) {
  IA.col(0) -= Ut * U(0);
  Iac = IA.col(0) * c(0);
  if (parent) parent->col(0) += IA.col(0);
  for (int j = 1; j < 6; ++j) {
    IA.col(j) -= Ut * U(j);
    Iac += IA.col(j) * c(j);
    if (parent) parent->col(j) += IA.col(j);
  }
}

// Featherstone's motion cross product v ×ₘ m = (ω × m_ω; ω × m_v + v_O × m_ω).
inline SpatialVector cross_motion(const SpatialVector& v, const SpatialVector& m) {
  const Vec3d w = angular(v), vo = linear(v), mw = angular(m), mv = linear(m);
  return spatial(w.cross(mw), w.cross(mv) + vo.cross(mw));
}

// The columns a rotation about principal axis a turns: column kTurned[a][0] toward kTurned[a][1]
// (a table: the integer divisions of (a + 1) % 3 cost as much as the turn).
constexpr int kTurned[3][2] = {{1, 2}, {2, 0}, {0, 1}};

// R_F · R(axis, q) for a principal axis, changing only the two columns it turns.
inline void turn_about_principal(Mat3d& R, int axis, double c, double s) {
  const int i = kTurned[axis][0], j = kTurned[axis][1];
  const Vec3d ci = R.col(i), cj = R.col(j);
  R.col(i) = c * ci + s * cj;
  R.col(j) = c * cj - s * ci;
}

// A surface point's position, velocity and the body's angular velocity, in ground (O-relative
// positions: the contact law sees differences only).
laws::ContactSphere sphere_state(const SpatialSurface& s, const SpatialWorkspace& w) {
  const int b = s.body;
  laws::ContactSphere sp;
  sp.centre_m = w.origin[b] + w.R[b] * s.position_m;
  sp.angular_velocity_radps = angular(w.v[b]);
  sp.velocity_mps = linear(w.v[b]) + sp.angular_velocity_radps.cross(sp.centre_m);
  sp.radius_m = s.radius_m;
  return sp;
}

laws::ContactKinematics pair_kinematics(const SpatialPair& pr, const SpatialWorkspace& w) {
  return pair_contact_kinematics(
      pr, [&](const SpatialSurface& s) { return sphere_state(s, w); },
      [&](const SpatialSurface& s) { return Vec3d(w.R[s.body] * s.outward_normal); });
}

// Applies a force F (ground) at O-relative point p to body b's bias (p^A = ... − f_ext);
// forces on the prescribed base do no generalized work.
inline void add_point_force(int b, const Vec3d& p, const Vec3d& F, SpatialWorkspace& w) {
  if (b == 0) return;
  w.art_bias[b].head<3>() -= p.cross(F);
  w.art_bias[b].tail<3>() -= F;
}

// Orientations, origins, motion axes and COMs of the bodies moved by axes first_axis, ...
// (parents first: the bodies before first_axis + 1 are w's and not moved by them). With
// only_first_angle_changed, the axes after first_axis keep w's sines and cosines (their
// angles are those w was computed at: a Jacobian column).
void compute_positions_from(const SpatialModel& c, const double* q, int first_axis, SpatialWorkspace& w,
                            bool only_first_angle_changed = false);
// The velocities, velocity-product terms and COM velocities of the bodies moved by axes
// first_axis, ... (the base's velocity and acceleration and the bodies before are w's).
void compute_velocities_from(const SpatialModel& c, const double* qd, int first_axis, SpatialWorkspace& w);

inline bool massless_frame(const SpatialBody& body) { return body.massless_frame; }

// Each body's central inertia in ground (w.inertia_com, for bodies from `first_moved` on: those
// before it are left from the last call, their positions unchanged) and its bias force
// v ×* (I v) − f_gravity into w.art_bias (after the kinematics), for bodies from first_body on.
void body_bias(const SpatialModel& c, SpatialWorkspace& w, int first_moved = 1, int first_body = 1) {
  for (int b = first_body; b < c.bodies; ++b) {
    const SpatialBody& body = c.body[b];
    SpatialVector& p = w.art_bias[b];
    if (massless_frame(body)) {
      p.setZero();
      continue;
    }
    const double m = body.mass_kg;
    const Vec3d& x = w.com[b];
    if (b >= first_moved)
      w.inertia_com[b] = body.isotropic_inertia ? body.inertia_com_kgm2 : Mat3d(w.R[b] * body.inertia_com_kgm2 * w.R[b].transpose());
    const Mat3d& Ic = w.inertia_com[b];
    // Momentum h = I v = (I_c ω + x × m v_c; m v_c); v ×* h = (ω × h_ω + v_O × h_v; ω × h_v).
    const Vec3d omega = angular(w.v[b]), vo = linear(w.v[b]);
    const Vec3d hv = m * w.v_com[b];
    const Vec3d hw = Ic * omega + x.cross(hv);
    const Vec3d Fg = m * c.gravity_mps2;
    set_spatial(p, omega.cross(hw) + vo.cross(hv) - x.cross(Fg), omega.cross(hv) - Fg);
  }
}

// A body's spatial inertia at O, I = [I_c + m [x]×[x]×ᵀ, m [x]×; m [x]×ᵀ, m 1] (Featherstone
// 2008 Eq. 2.63) with x its COM (O-relative) and I_c its central inertia in ground, written
// column by column: Eigen's block assignments store the 3 × 3 blocks one entry at a time.
void spatial_inertia(double m, const Vec3d& x, const Mat3d& Ic, SpatialMatrix& I) {
  const double sq = x.squaredNorm(), mx = m * x.x(), my = m * x.y(), mz = m * x.z();
  double* col = I.data();  // column-major
  for (int j = 0; j < 3; ++j, col += 6)
    for (int i = 0; i < 3; ++i) col[i] = Ic(i, j) + m * ((i == j ? sq : 0.0) - x(i) * x(j));
  col = I.data();
  col[3] = 0.0, col[4] = -mz, col[5] = my;     // −m [x]× = m [x]×ᵀ, column 0
  col[9] = mz, col[10] = 0.0, col[11] = -mx;   // column 1
  col[15] = -my, col[16] = mx, col[17] = 0.0;  // column 2
  col[18] = 0.0, col[19] = mz, col[20] = -my, col[21] = m, col[22] = 0.0, col[23] = 0.0;
  col[24] = -mz, col[25] = 0.0, col[26] = mx, col[27] = 0.0, col[28] = m, col[29] = 0.0;
  col[30] = my, col[31] = -mx, col[32] = 0.0, col[33] = 0.0, col[34] = 0.0, col[35] = m;
}

// Each body's spatial inertia at O into I[b] (after body_bias); a massless frame's is zero,
// or left alone when it takes its child's in place (SpatialBody::inertia_in_child_slot).
void body_inertias(const SpatialModel& c, const SpatialWorkspace& w, std::array<SpatialMatrix, kMaxSpatialBodies>& I) {
  for (int b = 1; b < c.bodies; ++b) {
    const SpatialBody& body = c.body[b];
    if (!massless_frame(body)) spatial_inertia(body.mass_kg, w.com[b], w.inertia_com[b], I[b]);
    else if (!body.inertia_in_child_slot) I[b].setZero();
  }
}

// Pair i's contact kinematics, with its normal force and signed depth into w.
laws::ContactKinematics evaluate_pair(const SpatialModel& c, int i, SpatialWorkspace& w) {
  const SpatialPair& pr = c.pair[i];
  const laws::ContactKinematics k = pair_kinematics(pr, w);
  w.contact_force_N[i] = pair_normal_force(pr.parameters, k);
  w.contact_depth_m[i] = k.signed_penetration_m;
  return k;
}

// The applied loads (after body_bias): the head load and the contact forces into the bodies'
// bias forces, the joint laws' generalized forces into w.joint_torque — of every axis, or of
// axis law_axis alone when only its coordinate or rate differs from those w's torques were
// evaluated at (a Jacobian column; each law sees its own axis only).
void apply_loads(const SpatialModel& c, const double* q, const double* qd, SpatialWorkspace& w, int law_axis = -1) {
  w.head_load_force_N.setZero();
  w.head_load_torque_Nm.setZero();
  if (w.head_load.active) {  // the prescribed head load (quasi-static experiments, SPEC §9)
    const SpatialHeadLoad& l = w.head_load;
    const int h = c.head;
    const Mat3d R_GH = w.R[h] * c.R_head_model;  // the head's model frame in ground
    w.head_load_force_N = l.in_head_frame ? Vec3d(R_GH * l.force_N) : l.force_N;
    w.head_load_torque_Nm = l.in_head_frame ? Vec3d(R_GH * l.torque_Nm) : l.torque_Nm;
    w.head_load_point_m = w.origin[h] + w.R[h] * (c.R_head_model * l.point_m + c.p_head_model_m);
    add_point_force(h, w.head_load_point_m, w.head_load_force_N, w);
    if (h > 0) w.art_bias[h].head<3>() -= w.head_load_torque_Nm;
  }
  for (int i = 0; i < c.pairs; ++i) {
    const laws::ContactKinematics k = evaluate_pair(c, i, w);
    if (!k.in_contact) continue;
    const SpatialPair& pr = c.pair[i];
    const Vec3d F = laws::hunt_crossley_force_on_surface2(pr.parameters, k);
    add_point_force(pr.surface2.body, k.point_m, F, w);
    add_point_force(pr.surface1.body, k.point_m, -F, w);
  }
  if (law_axis >= 0) {
    w.joint_torque[law_axis] = 0.0;
    for (int i = 0; i < c.laws; ++i)
      if (c.law[i].axis == law_axis)
        w.joint_torque[law_axis] += laws::joint_torque(c.law[i].law, c.law[i].ends, q[law_axis], qd[law_axis]);
    return;
  }
  for (int k = 0; k < c.dof; ++k) w.joint_torque[k] = 0.0;
  for (int i = 0; i < c.laws; ++i) {
    const SpatialLaw& l = c.law[i];
    w.joint_torque[l.axis] += laws::joint_torque(l.law, l.ends, q[l.axis], qd[l.axis]);
  }
}

// The inverse-dynamics residual r = ID(q, q̇, q̈) − τ(q, q̇) at the given q̈ (after the
// kinematics, body_bias and apply_loads at (q, q̇)), by the recursive Newton–Euler algorithm
// (Featherstone 2008, §5.3) in the same one frame: a_b = a_p + c_k + s_k q̈_k, each body's
// force f_b = I_b a_b + p_b, summed from children to parents, r_k = s_kᵀ f − τ_k. With
// I_b a = (I_c α + m x × a_x; m a_x), a_x = a_O + α × x the COM's, no 6 × 6 matrix is
// formed. Leaves the accelerations in w.a and the subtree forces in w.art_bias. A Jacobian
// column passes the first axis whose body moved (the accelerations before it are w's) and
// the first body whose force must be formed (those before it hold their forces f_b already);
// own_force, when given, receives every f_b before the children-to-parents sums.
void inverse_dynamics_residual(const SpatialModel& c, const double* qdd, SpatialWorkspace& w, double* r,
                               int first_axis = 0, int first_body = 1, SpatialVector* own_force = nullptr) {
  for (int k = first_axis; k < c.dof; ++k) w.a[k + 1] = w.a[c.axis[k].parent] + w.c[k] + w.s[k] * qdd[k];
  for (int b = first_body; b < c.bodies; ++b) {
    const SpatialBody& body = c.body[b];
    if (massless_frame(body)) continue;
    const Vec3d& x = w.com[b];
    const Vec3d alpha = angular(w.a[b]);
    const Vec3d ax = body.mass_kg * (linear(w.a[b]) + alpha.cross(x));
    w.art_bias[b].head<3>() += w.inertia_com[b] * alpha + x.cross(ax);
    w.art_bias[b].tail<3>() += ax;
  }
  if (own_force) std::copy(w.art_bias.begin(), w.art_bias.begin() + c.bodies, own_force);
  for (int k = c.dof - 1; k >= 0; --k) {
    const int b = k + 1, p = c.axis[k].parent;
    r[k] = w.s[k].dot(w.art_bias[b]) - w.joint_torque[k];
    if (p > 0) w.art_bias[p] += w.art_bias[b];
  }
}

// What of w a Jacobian column reads: the bodies' positions, velocities, accelerations and
// central inertias, the motion axes, the angles' sines and cosines and the head load; not
// the recursion's factors (M⁻¹ is applied with w's own) nor w's forces (recomputed).
void copy_kinematics(const SpatialModel& c, const SpatialWorkspace& w, SpatialWorkspace& to) {
  const int nb = c.bodies, n = c.dof;
  to.head_load = w.head_load;
  to.base_origin_m = w.base_origin_m;
  std::copy_n(w.R.begin(), nb, to.R.begin());
  std::copy_n(w.origin.begin(), nb, to.origin.begin());
  std::copy_n(w.com.begin(), nb, to.com.begin());
  std::copy_n(w.v_com.begin(), nb, to.v_com.begin());
  std::copy_n(w.inertia_com.begin(), nb, to.inertia_com.begin());
  std::copy_n(w.v.begin(), nb, to.v.begin());
  std::copy_n(w.a.begin(), nb, to.a.begin());
  std::copy_n(w.s.begin(), n, to.s.begin());
  std::copy_n(w.c.begin(), n, to.c.begin());
  std::copy_n(w.sin_q.begin(), n, to.sin_q.begin());
  std::copy_n(w.cos_q.begin(), n, to.cos_q.begin());
  std::copy_n(w.joint_torque.begin(), n, to.joint_torque.begin());
}

// x = M(q)⁻¹ τ by the articulated-body factors of w (after compute_spatial_forward_dynamics
// at q): the recursion's two passes with no velocity, gravity or external terms (its
// articulated inertias, U and D depend on q alone). x may alias τ.
void apply_inverse_mass_matrix(const SpatialModel& c, const SpatialWorkspace& w, const double* tau, double* x) {
  std::array<SpatialVector, kMaxSpatialBodies> f;  // articulated bias forces, then accelerations
  std::array<double, kMaxSpatialDof> u;
  for (int b = 0; b < c.bodies; ++b) f[b].setZero();
  for (int k = c.dof - 1; k >= 0; --k) {
    const int b = k + 1, p = c.axis[k].parent;
    u[k] = tau[k] - w.s[k].dot(f[b]);
    if (p > 0) f[p] += f[b] + w.art_U[k] * (u[k] * w.art_inv_D[k]);
  }
  f[0].setZero();
  for (int k = 0; k < c.dof; ++k) {  // f[b] now holds body b's acceleration
    const int b = k + 1, p = c.axis[k].parent;
    x[k] = (u[k] - w.art_U[k].dot(f[p])) * w.art_inv_D[k];
    f[b] = f[p] + w.s[k] * x[k];
  }
}

}  // namespace

SpatialBaseState spatial_base_state(const BaseKinematics& base) {
  SpatialBaseState s;
  s.pose = base.position;
  s.out_of_plane_pose = base.out_of_plane_position;
  const OutOfPlanePose &o = base.out_of_plane_position, &od = base.out_of_plane_velocity,
                       &odd = base.out_of_plane_acceleration;
  const double ca = std::cos(o.roll_rad), sa = std::sin(o.roll_rad);
  const double cb = std::cos(o.twist_rad), sb = std::sin(o.twist_rad);
  const double cc = std::cos(base.position.pitch_rad), sc = std::sin(base.position.pitch_rad);
  Mat3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
  Ry << cb, 0, sb, 0, 1, 0, -sb, 0, cb;
  Rz << cc, -sc, 0, sc, cc, 0, 0, 0, 1;
  const Mat3d Rxy = Rx * Ry;
  s.R_GB = Rxy * Rz;
  // Each angle turns about its axis in the frame the previous rotations left: ground x, the
  // rolled y, the rolled and twisted z. ω = ṙ e_x + ṫ u_y + ṗ u_z; its derivative adds the
  // turning of u_y (at ṙ e_x) and of u_z (at ṙ e_x + ṫ u_y).
  const Vec3d ex = Vec3d::UnitX(), uy = Rx.col(1), uz = Rxy.col(2);
  const Vec3d w_roll = od.roll_rad * ex, w_twist = od.twist_rad * uy, w_pitch = base.velocity.pitch_rad * uz;
  s.angular_velocity_radps = w_roll + w_twist + w_pitch;
  s.angular_acceleration_radps2 = odd.roll_rad * ex + odd.twist_rad * uy + base.acceleration.pitch_rad * uz +
                                  w_roll.cross(w_twist) + (w_roll + w_twist).cross(w_pitch);
  s.origin_m = Vec3d(base.position.x_m, base.position.y_m, o.z_m);
  s.velocity_mps = Vec3d(base.velocity.x_m, base.velocity.y_m, od.z_m);
  s.acceleration_mps2 = Vec3d(base.acceleration.x_m, base.acceleration.y_m, odd.z_m);
  return s;
}

SpatialWorkspace::SpatialWorkspace(int dof) : qdd(dof) {
  contact_force_N.fill(0.0);
  contact_depth_m.fill(0.0);
  joint_torque.fill(0.0);
  sin_q.fill(0.0), cos_q.fill(1.0);
}

void compute_spatial_kinematics(const SpatialModel& c, const SpatialBaseState& base, const double* q, const double* qd,
                                SpatialWorkspace& w) {
  w.base_origin_m = base.origin_m;
  w.R[0] = base.R_GB;
  w.origin[0].setZero();
  compute_positions_from(c, q, 0, w);
  compute_spatial_velocities(c, base, qd, w);
}

namespace {

void compute_positions_from(const SpatialModel& c, const double* q, int first_axis, SpatialWorkspace& w,
                            bool only_first_angle_changed) {
  for (int k = first_axis; k < c.dof; ++k) {
    const SpatialAxis& ax = c.axis[k];
    const int p = ax.parent, b = k + 1;
    const Mat3d& R_p = w.R[p];
    Mat3d& R = w.R[b];
    const Vec3d xF = ax.p_PF_zero ? w.origin[p] : Vec3d(w.origin[p] + R_p * ax.p_PF_m);
    SpatialVector& s = w.s[k];
    if (ax.rotation) {
      if (!only_first_angle_changed || k == first_axis) ::sincos(q[k], &w.sin_q[k], &w.cos_q[k]);
      const double sn = w.sin_q[k], cs = w.cos_q[k];
      Vec3d u;  // the axis in ground: fixed in F, so unturned by its own rotation
      if (ax.R_PF_identity && ax.principal >= 0) {
        // R = R_p · R(axis, q): the axis's own column is R_p's, the other two turn.
        const int a = ax.principal, i = kTurned[a][0], j = kTurned[a][1];
        R.col(a) = R_p.col(a);
        R.col(i) = cs * R_p.col(i) + sn * R_p.col(j);
        R.col(j) = cs * R_p.col(j) - sn * R_p.col(i);
        u = R.col(a);
      } else {
        const Mat3d R_GF = ax.R_PF_identity ? R_p : Mat3d(R_p * ax.R_PF);
        u = ax.principal >= 0 ? Vec3d(R_GF.col(ax.principal)) : Vec3d(R_GF * ax.axis);
        R = R_GF;
        if (ax.principal >= 0) turn_about_principal(R, ax.principal, cs, sn);
        else R = R * Eigen::AngleAxisd(q[k], ax.axis).toRotationMatrix();
      }
      w.origin[b] = xF;
      set_spatial(s, u, xF.cross(u));
    } else {
      R = ax.R_PF_identity ? R_p : Mat3d(R_p * ax.R_PF);
      const Vec3d u = ax.principal >= 0 ? Vec3d(R.col(ax.principal)) : Vec3d(R * ax.axis);
      w.origin[b] = xF + u * q[k];
      set_spatial(s, Vec3d::Zero(), u);
    }
  }
  for (int b = first_axis + 1; b < c.bodies; ++b)
    if (c.body[b].model_index >= 0) w.com[b] = w.origin[b] + w.R[b] * c.body[b].com_m;
}

}  // namespace

void compute_spatial_velocities(const SpatialModel& c, const SpatialBaseState& base, const double* qd, SpatialWorkspace& w) {
  w.v[0] = spatial(base.angular_velocity_radps, base.velocity_mps);
  // The base origin is at O: its spatial acceleration's linear part is a_O − ω × v_O.
  w.a[0] = spatial(base.angular_acceleration_radps2,
                   base.acceleration_mps2 - base.angular_velocity_radps.cross(base.velocity_mps));
  compute_velocities_from(c, qd, 0, w);
}

namespace {

void compute_velocities_from(const SpatialModel& c, const double* qd, int first_axis, SpatialWorkspace& w) {
  for (int k = first_axis; k < c.dof; ++k) {
    const int p = c.axis[k].parent;
    w.v[k + 1] = w.v[p] + w.s[k] * qd[k];
    w.c[k] = cross_motion(w.v[p], w.s[k]) * qd[k];
  }
  for (int b = first_axis + 1; b < c.bodies; ++b)
    if (c.body[b].model_index >= 0) w.v_com[b] = linear(w.v[b]) + angular(w.v[b]).cross(w.com[b]);
}

}  // namespace

void compute_spatial_contact_forces(const SpatialModel& c, SpatialWorkspace& w) {
  for (int i = 0; i < c.pairs; ++i) evaluate_pair(c, i, w);
}

void compute_spatial_forward_dynamics(const SpatialModel& c, const SpatialBaseState& base, const double* q,
                                      const double* qd, SpatialWorkspace& w) {
  compute_spatial_kinematics(c, base, q, qd, w);
  body_bias(c, w);
  body_inertias(c, w, w.art_inertia);
  apply_loads(c, q, qd, w);
  // Articulated-body recursion (Featherstone 2008, Table 7.1), children before parents. Each
  // body's I^A lives in w.art_inertia[slot[b]]; I^a = I^A − U Uᵀ/D overwrites it in place (b
  // needs it no more). A massless frame with one child (the frames between a joint's
  // rotations) has I^A = 0 + I^a of that child: it takes the child's slot instead of a copy,
  // the same numbers with two 6 × 6 passes fewer.
  std::array<int, kMaxSpatialBodies> slot;
  for (int b = 0; b < c.bodies; ++b) slot[b] = b;
  for (int k = c.dof - 1; k >= 0; --k) {
    const int b = k + 1, p = c.axis[k].parent;
    const SpatialVector& s = w.s[k];
    SpatialMatrix& IA = w.art_inertia[slot[b]];
    SpatialVector& U = w.art_U[k];
    U.noalias() = IA * s;
    const double inv_D = 1.0 / s.dot(U);
    w.art_inv_D[k] = inv_D;
    const double u = w.joint_torque[k] - s.dot(w.art_bias[b]);
    w.art_u[k] = u;
    if (p == 0) continue;  // the base is prescribed
    SpatialVector Iac;  // I^a c_k
    if (c.axis[k].parent_takes_inertia_in_place) {
      articulate(IA, U * inv_D, U, w.c[k], Iac, nullptr);
      slot[p] = slot[b];
    } else {
      articulate(IA, U * inv_D, U, w.c[k], Iac, &w.art_inertia[p]);
    }
    w.art_bias[p] += w.art_bias[b] + Iac + U * (u * inv_D);
  }
  for (int k = 0; k < c.dof; ++k) {  // parents before children
    const int b = k + 1, p = c.axis[k].parent;
    const SpatialVector a = w.a[p] + w.c[k];
    const double qdd = (w.art_u[k] - w.art_U[k].dot(a)) * w.art_inv_D[k];
    w.qdd[k] = qdd;
    w.a[b] = a + w.s[k] * qdd;
  }
}

namespace {

// The residual's columns −∂r/∂q̇_j into X_v and −∂r/∂q_j into X_q (forward differences, as
// compute_spatial_acceleration_jacobian describes), each multiplied by M⁻¹ when `times_inverse_mass`
// (A_q, A_v), else left as they are (R_q = M A_q, R_v = M A_v). The base's motion enters
// through w (its velocity and acceleration in w.v[0], w.a[0]).
void residual_jacobian(const SpatialModel& c, const double* q, const double* qd, const SpatialWorkspace& w,
                       SpatialWorkspace& scratch, double* X_q, double* X_v, int ld, bool times_inverse_mass) {
  const int n = c.dof;
  const double* qdd = w.qdd.data();
  std::array<double, kMaxSpatialDof> x, v, r0, r;
  std::copy(q, q + n, x.begin());
  std::copy(qd, qd + n, v.begin());
  // Perturbing q_j or q̇_j moves only the bodies after axis j (parents first): the others'
  // positions, velocities, accelerations and biases are those at (q, q̇), kept in `bias`,
  // `accel` and w; so are their forces f_b, kept in `force`, for the bodies before the first
  // that any load acts on (a contact's partner may move).
  copy_kinematics(c, w, scratch);
  body_bias(c, scratch, c.bodies);
  std::array<SpatialVector, kMaxSpatialBodies> bias, accel, force;
  std::copy(scratch.art_bias.begin(), scratch.art_bias.begin() + c.bodies, bias.begin());
  int first_loaded = c.bodies;
  if (w.head_load.active && c.head > 0) first_loaded = c.head;
  for (int i = 0; i < c.pairs; ++i)
    for (const int b : {c.pair[i].surface1.body, c.pair[i].surface2.body})
      if (b > 0) first_loaded = std::min(first_loaded, b);
  // The joint torques at (q, q̇): a column changes axis j's alone.
  std::array<double, kMaxSpatialDof> tau0;
  auto residual = [&](int j, double* out) {  // r at (x, v), bodies from j + 1 moved, axis j's law
    const int formed = std::min(j + 1, first_loaded);  // the first body whose force is formed
    std::copy(force.begin() + 1, force.begin() + formed, scratch.art_bias.begin() + 1);
    std::copy(bias.begin() + formed, bias.begin() + j + 1, scratch.art_bias.begin() + formed);
    std::copy(accel.begin() + 1, accel.begin() + j + 1, scratch.a.begin() + 1);
    apply_loads(c, x.data(), v.data(), scratch, j < n ? j : -1);
    inverse_dynamics_residual(c, qdd, scratch, out, j, formed);
  };
  // The axis-j body's velocity terms and axis j's torque back at (q, q̇), for the next column.
  auto restore_velocities = [&](int j) {
    scratch.v[j + 1] = w.v[j + 1], scratch.c[j] = w.c[j], scratch.v_com[j + 1] = w.v_com[j + 1];
    scratch.joint_torque[j] = tau0[j];
  };
  // Zero up to rounding; subtracted so that the rounding cancels.
  std::copy(bias.begin() + 1, bias.begin() + c.bodies, scratch.art_bias.begin() + 1);
  apply_loads(c, x.data(), v.data(), scratch);
  inverse_dynamics_residual(c, qdd, scratch, r0.data(), 0, 1, force.data());
  std::copy(scratch.a.begin(), scratch.a.begin() + c.bodies, accel.begin());
  std::copy(scratch.joint_torque.begin(), scratch.joint_torque.begin() + n, tau0.begin());
  // A_v: M(q) and every position-dependent quantity are w's; only the velocities change.
  for (int j = 0; j < n; ++j) {
    const double vj = v[j];
    const double h = std::sqrt(DBL_EPSILON) * std::max(std::abs(vj), 1.0);  // CVODE's increment
    v[j] = vj + h;
    compute_velocities_from(c, v.data(), j, scratch);
    body_bias(c, scratch, c.bodies, j + 1);
    residual(j, r.data());
    v[j] = vj;
    double* column = X_v + ld * j;
    for (int i = 0; i < n; ++i) column[i] = (r0[i] - r[i]) / h;  // −∂r/∂q̇_j
    if (times_inverse_mass) apply_inverse_mass_matrix(c, w, column, column);
    restore_velocities(j);
  }
  // A_q from the same residual at fixed q̈₀ (SPEC §14.3 engine; Featherstone 2008 §5.3):
  // r(q') = M(q')(q̈₀ − q̈(q')), so ∂q̈/∂q_j = −M(q)⁻¹ ∂r/∂q_j exactly, and its forward
  // difference −M(q)⁻¹ (r(q + h e_j) − r(q)) / h is first-order accurate like that of q̈
  // itself, its O(h) term now M⁻¹ ∂M/∂q_j times the column instead of q̈'s curvature. A
  // column costs the positions and velocities outboard of axis j, the loads and a
  // Newton–Euler pass, instead of a whole articulated-body recursion.
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    const double h = std::sqrt(DBL_EPSILON) * std::max(std::abs(xj), 1.0);  // CVODE's increment
    x[j] = xj + h;
    compute_positions_from(c, x.data(), j, scratch, true);
    compute_velocities_from(c, v.data(), j, scratch);
    body_bias(c, scratch, j + 1, j + 1);
    residual(j, r.data());
    x[j] = xj;
    double* column = X_q + ld * j;
    for (int i = 0; i < n; ++i) column[i] = (r0[i] - r[i]) / h;  // −∂r/∂q_j
    if (times_inverse_mass) apply_inverse_mass_matrix(c, w, column, column);
    const int b = j + 1;  // axis j's body back at q
    scratch.R[b] = w.R[b], scratch.origin[b] = w.origin[b], scratch.com[b] = w.com[b];
    scratch.inertia_com[b] = w.inertia_com[b], scratch.s[j] = w.s[j];
    scratch.sin_q[j] = w.sin_q[j], scratch.cos_q[j] = w.cos_q[j];
    restore_velocities(j);
  }
}

}  // namespace

void compute_spatial_acceleration_jacobian(const SpatialModel& c, const SpatialBaseState&, const double* q, const double* qd,
                                           const SpatialWorkspace& w, SpatialWorkspace& scratch, double* A_q, double* A_v,
                                           int ld) {
  residual_jacobian(c, q, qd, w, scratch, A_q, A_v, ld, true);
}

void compute_spatial_residual_jacobian(const SpatialModel& c, const SpatialBaseState&, const double* q, const double* qd,
                                       const SpatialWorkspace& w, SpatialWorkspace& scratch, double* R_q, double* R_v,
                                       int ld) {
  residual_jacobian(c, q, qd, w, scratch, R_q, R_v, ld, false);
}

void compute_spatial_mass_matrix(const SpatialModel& c, const SpatialWorkspace& w, double* M, int ld) {
  // Composite inertias, children before parents; a massless frame with one child shares its
  // child's (its own is zero), as in the articulated-body recursion.
  std::array<SpatialMatrix, kMaxSpatialBodies> composite;
  body_inertias(c, w, composite);
  std::array<int, kMaxSpatialBodies> slot;
  for (int b = 0; b < c.bodies; ++b) slot[b] = b;
  for (int k = c.dof - 1; k >= 0; --k) {
    const int b = k + 1, p = c.axis[k].parent;
    if (p == 0) continue;
    if (c.axis[k].parent_takes_inertia_in_place) slot[p] = slot[b];
    else composite[slot[p]] += composite[slot[b]];
  }
  // M_ik = s_iᵀ I^c_{k+1} s_k for each axis i from k to the base: in one frame the force
  // F = I^c s_k needs no transform on the way. Axes on different branches do not couple.
  for (int k = 0; k < c.dof; ++k) std::fill(M + ld * k, M + ld * k + c.dof, 0.0);
  for (int k = 0; k < c.dof; ++k) {
    const SpatialVector F = composite[slot[k + 1]] * w.s[k];
    M[k + ld * k] = w.s[k].dot(F);
    for (int p = c.axis[k].parent; p > 0; p = c.axis[p - 1].parent) {
      const int i = p - 1;  // the axis that moves body p
      M[i + ld * k] = M[k + ld * i] = w.s[i].dot(F);
    }
  }
}

Vec3d spatial_point_acceleration(const SpatialWorkspace& w, int b, const Vec3d& r_m) {
  const Vec3d omega = angular(w.v[b]);
  const Vec3d v_point = linear(w.v[b]) + omega.cross(r_m);
  return linear(w.a[b]) + angular(w.a[b]).cross(r_m) + omega.cross(v_point);
}

SpatialEnergy compute_spatial_energy(const SpatialModel& c, const double* q, const SpatialWorkspace& w) {
  SpatialEnergy e{0, 0, 0};
  for (int b = 1; b < c.bodies; ++b) {
    const SpatialBody& body = c.body[b];
    if (body.model_index < 0) continue;
    const Vec3d omega = angular(w.v[b]);
    const Mat3d Ic = body.isotropic_inertia ? body.inertia_com_kgm2 : Mat3d(w.R[b] * body.inertia_com_kgm2 * w.R[b].transpose());
    e.kinetic_J += 0.5 * body.mass_kg * w.v_com[b].squaredNorm() + 0.5 * omega.dot(Ic * omega);
    e.gravity_J -= body.mass_kg * c.gravity_mps2.dot(w.base_origin_m + w.com[b]);
  }
  for (int i = 0; i < c.laws; ++i) e.elastic_J += laws::joint_elastic_energy(c.law[i].law, q[c.law[i].axis]);
  return e;
}

}  // namespace ahtsim::chain
