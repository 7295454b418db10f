#include "ahtsim/engine/chain/spatial_engine.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>

#include "ahtsim/engine/chain/cvode_solver.h"
#include "ahtsim/engine/chain/run_loop.h"
#include "ahtsim/engine/chain/spatial_dynamics.h"
#include "ahtsim/engine/recorder.h"
#include "ahtsim/error.h"
#include "ahtsim/laws/imu.h"

namespace ahtsim {
namespace {
using namespace chain;

// ẏ = f(t, y) with y = (q, q̇): the spatial chain on its base, held still while settling.
class SpatialOde final : public OdeSystem {
 public:
  SpatialOde(const SpatialModel& c, const BaseMotion& base, const HeadLoad* load)
      : c_(c), base_(base), load_(load), w_(c.dof), scratch_(c.dof),
        three_d_(std::any_of(c.axis.begin(), c.axis.begin() + c.dof,
                             [](const SpatialAxis& a) { return !a.rotation || a.principal != 2 || !a.R_PF_identity; })) {
    if (load_) {
      w_.head_load.active = true;
      w_.head_load.in_head_frame = load_->frame == LoadFrame::kHead;
      w_.head_load.point_m = Vec3d(load_->point_m[0], load_->point_m[1], load_->point_m[2]);
    }
  }
  int dimension() const override { return 2 * c_.dof; }
  bool is_second_order() const override { return true; }
  int rhs(double t, const double* y, double* ydot) override {
    evaluate(t, y);
    last_rhs_time_ = t;
    last_rhs_shaking_ = shaking;
    std::copy(y, y + 2 * c_.dof, last_rhs_y_.begin());
    for (int k = 0; k < c_.dof; ++k) ydot[k] = y[c_.dof + k], ydot[c_.dof + k] = w_.qdd[k];
    return std::isfinite(w_.qdd.sum()) ? 0 : 1;  // > 0: CVODE retries with a smaller step
  }
  /// A 3-D chain gives the Newton matrix in mass-matrix form (cvode_solver.h): M by the
  /// composite-rigid-body algorithm and the inverse-dynamics residual's derivatives
  /// (compute_spatial_residual_jacobian), at a fraction of 2n forward-dynamics evaluations and
  /// without a solve by M⁻¹ per column. A planar chain (every axis a z pin) keeps the planar
  /// chain engine's forward differences of f (OdeSystem::acceleration_jacobian), so that the
  /// two engines, which are compared run against run, take the same Newton iterations (its
  /// Jacobian is cheap anyway).
  bool jacobian_in_mass_matrix_form() const override { return three_d_; }
  int mass_matrix_jacobian(double t, const double* y, const double*, double* M, double* R_q, double* R_v, int ld) override {
    // The articulated-body factors and q̈ at y: CVODE sets the Jacobian up at the state of
    // its last f evaluation (the predictor's), which the workspace then still holds.
    if (!holds_rhs_at(t, y)) evaluate(t, y);
    compute_spatial_residual_jacobian(c_, base_at(t), y, y + c_.dof, w_, scratch_, R_q, R_v, ld);
    compute_spatial_mass_matrix(c_, w_, M, ld);
    for (int j = 0; j < c_.dof; ++j)
      for (int i = 0; i < c_.dof; ++i)
        if (!std::isfinite(R_q[i + ld * j]) || !std::isfinite(R_v[i + ld * j]) || !std::isfinite(M[i + ld * j])) return 1;
    return 0;
  }
  /// A 3-D chain's Newton iterations converge poorly on a stale Jacobian, and a fresh one costs
  /// only about 2n Newton–Euler passes: at most 20 steps per Jacobian (CVODE's default is 51)
  /// takes fewer steps and fewer instructions overall (measured in docs/performance.md).
  long jacobian_reuse_steps() const override { return three_d_ ? 20 : 0; }
  /// Forward dynamics at (t, y), leaving everything in workspace().
  void evaluate(double t, const double* y) {
    if (load_) {  // held at its t = 0 value while settling, like the base
      const HeadLoadSample a = load_->at(shaking ? t : 0.0);
      w_.head_load.force_N = Vec3d(a.force_x_N, a.force_y_N, 0.0);
      w_.head_load.torque_Nm = Vec3d(0.0, 0.0, a.torque_z_Nm);
    }
    compute_spatial_forward_dynamics(c_, base_at(t), y, y + c_.dof, w_);
    last_rhs_time_ = std::nan("");
  }
  /// Positions, velocities and contact forces at (t, y) only (accelerations left stale).
  void evaluate_kinematics(double t, const double* y) {
    compute_spatial_kinematics(c_, base_at(t), y, y + c_.dof, w_);
    compute_spatial_contact_forces(c_, w_);
    last_rhs_time_ = std::nan("");
  }
  /// The time of the last rhs() call when workspace() still holds its results, else NaN.
  double last_rhs_time() const { return last_rhs_time_; }
  /// The workspace holds rhs() at exactly (t, y), bit for bit, in the current phase.
  bool holds_rhs_at(double t, const double* y) const {
    return last_rhs_time_ == t && last_rhs_shaking_ == shaking &&
           std::memcmp(y, last_rhs_y_.data(), sizeof(double) * 2 * c_.dof) == 0;
  }
  /// The base's motion, cached for the last time asked: CVODE evaluates f many times at one
  /// t (Newton iterations, Jacobian columns). While settling, the pose at t = 0 (in and out
  /// of the plane), held still, as the Simbody engine holds it.
  const SpatialBaseState& base_at(double t) {
    if (t != cached_time_ || shaking != cached_shaking_) {
      BaseKinematics k = base_.at(shaking ? t : 0.0);
      if (!shaking) k = BaseKinematics{k.position, {}, {}, k.out_of_plane_position, {}, {}};
      cached_base_ = spatial_base_state(k);
      cached_time_ = t, cached_shaking_ = shaking;
    }
    return cached_base_;
  }
  const SpatialWorkspace& workspace() const { return w_; }
  bool shaking = false;

 private:
  const SpatialModel& c_;
  const BaseMotion& base_;
  const HeadLoad* load_;
  SpatialWorkspace w_, scratch_;
  bool three_d_;  ///< some axis is not a z pin
  SpatialBaseState cached_base_;
  double cached_time_ = std::nan(""), last_rhs_time_ = std::nan("");
  bool cached_shaking_ = false, last_rhs_shaking_ = false;
  std::array<double, 2 * kMaxSpatialDof> last_rhs_y_{};  ///< the state of the last rhs() call
};

std::array<double, 3> arr(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }

// What needs positions and velocities only (after SpatialOde::evaluate or evaluate_kinematics
// at t, whose base state is `base`).
void observe_kinematics(const SpatialModel& c, const SpatialWorkspace& w, const SpatialBaseState& base, double t,
                        const double* y, Observation& o) {
  o.time_s = t;
  const Mat3d& R_GT = w.R[0];  // the base (torso) body's frame is spatial body 0's
  o.base = base.pose;  // the prescribed pose, as the Simbody engine reads its base mobilizer's q
  o.base_out_of_plane = base.out_of_plane_pose;
  for (int k = 0; k < c.dof; ++k)
    o.coordinates[c.model_coordinate[k]] = y[k], o.coordinate_rates[c.model_coordinate[k]] = y[c.dof + k];
  o.head_angular_velocity = arr(w.v[c.head].head<3>());
  // The head's model frame relative to the torso's, read about z as Simbody reads it.
  const Mat3d R_TH = R_GT.transpose() * w.R[c.head] * c.R_head_model;
  o.head_angle_rel_torso_rad = std::atan2(R_TH(1, 0), R_TH(0, 0));
  // R_GH of the head's model frame, row-major: the head-frame components of ω and α (SPEC §14.3).
  const Mat3d R_GH = w.R[c.head] * c.R_head_model;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) o.head_rotation[3 * r + k] = R_GH(r, k);
  for (int i = 0; i < c.pairs; ++i) o.contact_forces_N[i] = w.contact_force_N[i];
}

// The head's accelerations (after SpatialOde::evaluate, or its last rhs as an estimate).
void observe_head_accelerations(const SpatialModel& c, const SpatialWorkspace& w, Observation& o) {
  const int h = c.head;
  o.head_angular_acceleration = arr(w.a[h].head<3>());
  o.head_linear_acceleration = arr(spatial_point_acceleration(w, h, w.com[h]));
}

// What needs the accelerations (after SpatialOde::evaluate).
void observe_accelerations(const SpatialModel& c, const SpatialWorkspace& w, Observation& o) {
  observe_head_accelerations(c, w, o);
  for (int i = 0; i < c.imus; ++i) {
    const SpatialImu& s = c.imu[i];
    const int b = s.body;
    const Vec3d r = w.origin[b] + w.R[b] * s.position_m;
    const laws::ImuReading rd = laws::imu_reading(w.R[b] * s.R_BS, spatial_point_acceleration(w, b, r), c.gravity_mps2,
                                                  w.v[b].head<3>(), s.range_mps2);
    for (int a3 = 0; a3 < 3; ++a3) o.imus[i][a3] = rd.specific_force_mps2[a3], o.imus[i][3 + a3] = rd.angular_velocity_rad_per_s[a3];
  }
  // The load on the base about its origin O (engine/outputs.h), as the Simbody engine forms
  // it: Newton–Euler of every body it carries, the z moment with each body's own I_zz.
  double fx = 0, fy = 0, mz = 0;
  for (int b = 1; b < c.bodies; ++b) {
    const SpatialBody& body = c.body[b];
    if (body.model_index < 0) continue;
    const Vec3d p = body.mass_kg * (spatial_point_acceleration(w, b, w.com[b]) - c.gravity_mps2);
    const Vec3d& r = w.com[b];
    fx -= p.x(), fy -= p.y();
    mz -= r.x() * p.y() - r.y() * p.x() + body.model_inertia_zz_kgm2 * w.a[b](2);
  }
  const Vec3d& F = w.head_load_force_N;
  const Vec3d& r = w.head_load_point_m;
  fx += F.x(), fy += F.y();
  mz += r.x() * F.y() - r.y() * F.x() + w.head_load_torque_Nm.z();
  o.load_on_base = {fx, fy, mz};
}

void observe(const SpatialModel& c, SpatialOde& ode, double t, const double* y, Observation& o) {
  ode.evaluate(t, y);
  observe_kinematics(c, ode.workspace(), ode.base_at(t), t, y, o);
  observe_accelerations(c, ode.workspace(), o);
}

// An integrator step end between output times matters only through the peaks and the
// contact events (Recorder). As in the planar chain engine (chain_engine.cpp), CVODE's last
// evaluation of f within the step is at t_n and a Newton iterate within the corrector's
// tolerance of y_n: its head accelerations estimate those at y_n, and the exact forward
// dynamics is evaluated only when that estimate comes within kScreenMargin of a running
// peak that needs them (or a windowed criterion integrates them, Recorder::could_set_peak);
// otherwise positions, velocities and contact forces are evaluated exactly at y_n.
constexpr double kScreenMargin = 0.25;

void observe_step_end(const SpatialModel& c, SpatialOde& ode, const CvodeSolver& solver, const Recorder& rec, bool screen,
                      Observation& o) {
  const double t = solver.time();
  const double* y = solver.state();
  if (!screen || !(ode.last_rhs_time() == t)) return observe(c, ode, t, y, o);
  if (rec.in_window(t)) {
    observe_head_accelerations(c, ode.workspace(), o);
    if (rec.could_set_peak(o, 1.0 - kScreenMargin)) return observe(c, ode, t, y, o);
  }
  ode.evaluate_kinematics(t, y);
  observe_kinematics(c, ode.workspace(), ode.base_at(t), t, y, o);
  o.head_angular_acceleration = o.head_linear_acceleration = {0.0, 0.0, 0.0};
}

// The model's default coordinates and speeds in chain order.
void default_state(const Model& m, const SpatialModel& c, double* y) {
  std::vector<const Coordinate*> coordinates;
  for (const auto& j : m.joints)
    for (const auto& q : j.coordinates) coordinates.push_back(&q);
  for (int k = 0; k < c.dof; ++k) {
    const Coordinate& q = *coordinates[c.model_coordinate[k]];
    y[k] = q.default_value, y[c.dof + k] = q.default_speed;
  }
}

}  // namespace

RunResult SpatialChainEngine::run(const Model& m, const BaseMotion& base, const Protocol& p, const SolverOptions& o) const {
  p.validate();
  o.validate();
  if (o.integrator != IntegratorKind::kCpodes)
    throw Error("the spatial chain engine integrates with CVODE (BDF); --integrator " + to_string(o.integrator) +
                " needs --engine simbody");
  const auto wall_start = std::chrono::steady_clock::now();
  const SpatialModel c = compile_spatial(m);
  RunResult r;
  r.engine = name();
  r.base_motion = base.describe();
  r.stats.integrator = "cvode-bdf";
  r.stats.accuracy = o.accuracy;
  SpatialOde ode(c, base, p.head_load.get());
  CvodeSolver solver(ode, o.accuracy, o.internal_step_limit);
  Recorder rec(m, p, base.is_spatial());  // a spatial base: base_z, base_roll, base_twist too
  Observation obs(m);
  std::array<double, 2 * kMaxSpatialDof> y{}, yi{};
  RunLimits limits(o);
  default_state(m, c, y.data());
  try {
    ode.shaking = false;
    settle(solver, p, limits, y.data(), 2 * c.dof);
    ode.shaking = true;  // the base's velocity jumps here; joint coordinates and rates stay continuous
    solver.start(0.0, y.data(), p.duration_s);
    observe(c, ode, 0.0, y.data(), obs);
    rec.observe(obs, true);
    r.settled_head_angle_rad = obs.head_angle_rel_torso_rad;
    integrate_shake(
        solver, p, limits, yi.data(),
        [&](double tk, const double* y_k) {
          observe(c, ode, tk, y_k, obs);
          rec.observe(obs, true);
        },
        [&] {
          observe_step_end(c, ode, solver, rec, screen_step_ends_, obs);
          rec.observe(obs, false);
        });
  } catch (const Error& e) {
    r.ok = false;
    r.failure = e.what();
  }
  add_cvode_stats(solver.stats(), r.stats);
  rec.finish(r);
  r.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace ahtsim
