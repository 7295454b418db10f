#include "ahtsim/engine/chain/chain_engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ahtsim/engine/chain/chain_dynamics.h"
#include "ahtsim/engine/chain/cvode_solver.h"
#include "ahtsim/engine/recorder.h"
#include "ahtsim/error.h"
#include "ahtsim/laws/imu.h"

namespace ahtsim {
namespace {
using namespace chain;

// ẏ = f(t, y) with y = (q, q̇): the chain on its base, held still while settling.
class ChainOde final : public OdeSystem {
 public:
  ChainOde(const ChainModel& c, const BaseMotion& base, const HeadLoad* load) : c_(c), base_(base), load_(load), w_(c.dof) {
    if (load_) {
      w_.head_load.active = true;
      w_.head_load.in_head_frame = load_->frame == LoadFrame::kHead;
      w_.head_load.point_m = Vec2(load_->point_m[0], load_->point_m[1]);
    }
  }
  int dimension() const override { return 2 * c_.dof; }
  bool is_second_order() const override { return true; }
  int rhs(double t, const double* y, double* ydot) override {
    evaluate(t, y);
    last_rhs_time_ = t;
    std::copy(y, y + c_.dof, last_rhs_q_.begin());
    for (int k = 0; k < c_.dof; ++k) ydot[k] = y[c_.dof + k], ydot[c_.dof + k] = w_.qdd[k];
    return std::isfinite(w_.qdd.sum()) ? 0 : 1;  // > 0: CVODE retries with a smaller step
  }
  /// Forward dynamics at (t, y), leaving everything in workspace().
  void evaluate(double t, const double* y) {
    if (load_) {  // held at its t = 0 value while settling, like the base
      const HeadLoadSample a = load_->at(shaking ? t : 0.0);
      w_.head_load.force_N = Vec2(a.force_x_N, a.force_y_N);
      w_.head_load.torque_Nm = a.torque_z_Nm;
    }
    compute_forward_dynamics(c_, base_at(t), y, y + c_.dof, w_);
    last_rhs_time_ = std::nan("");
  }
  /// Positions, velocities and contact forces at (t, y) only (accelerations left stale).
  void evaluate_kinematics(double t, const double* y) {
    compute_kinematics(c_, base_at(t), y, y + c_.dof, w_);
    compute_contact_forces(c_, w_);
    last_rhs_time_ = std::nan("");
  }
  /// Angles and rates at (t, y) only, every contact force set to zero: for an instant where
  /// pairs_certainly_apart() holds (positions, velocities and accelerations left stale).
  void evaluate_apart(double t, const double* y) {
    compute_angles_and_rates(c_, base_at(t), y, y + c_.dof, w_);
    for (int i = 0; i < c_.pairs; ++i) w_.contact_force_N[i] = 0.0;
    last_rhs_time_ = std::nan("");
  }
  /// The time of the last rhs() call when workspace() still holds its results, else NaN,
  /// and the coordinates q it was evaluated at.
  double last_rhs_time() const { return last_rhs_time_; }
  const double* last_rhs_q() const { return last_rhs_q_.data(); }
  /// The base's kinematics, cached for the last time asked: CVODE evaluates f many times at
  /// one t (Newton iterations, Jacobian columns).
  const BaseKinematics& base_at(double t) {
    if (t != cached_time_ || shaking != cached_shaking_) {
      cached_base_ = shaking ? base_.at(t) : BaseKinematics{base_.at(0.0).position, {}, {}};
      cached_time_ = t, cached_shaking_ = shaking;
    }
    return cached_base_;
  }
  const ChainWorkspace& workspace() const { return w_; }
  bool shaking = false;

 private:
  const ChainModel& c_;
  const BaseMotion& base_;
  const HeadLoad* load_;
  ChainWorkspace w_;
  BaseKinematics cached_base_;
  double cached_time_ = std::nan(""), last_rhs_time_ = std::nan("");
  std::array<double, kMaxDof> last_rhs_q_{};
  bool cached_shaking_ = false;
};

// What needs positions and velocities only (after ChainOde::evaluate or evaluate_kinematics).
void observe_kinematics(const ChainModel& c, const ChainWorkspace& w, double t, const double* y, Observation& o) {
  o.time_s = t;
  o.base = {w.base_origin_m.x(), w.base_origin_m.y(), w.angle[0]};
  for (int k = 0; k < c.dof; ++k) o.coordinates[c.model_coordinate[k]] = y[k], o.coordinate_rates[c.model_coordinate[k]] = y[c.dof + k];
  o.head_angular_velocity = {0.0, 0.0, w.omega[c.head]};
  o.head_angle_rel_torso_rad = std::remainder(w.angle[c.head] - w.angle[0], 2 * M_PI);
  for (int i = 0; i < c.pairs; ++i) o.contact_forces_N[i] = w.contact_force_N[i];
}

// What needs the accelerations (after ChainOde::evaluate).
void observe_accelerations(const ChainModel& c, const ChainWorkspace& w, Observation& o) {
  const int h = c.head;
  o.head_angular_acceleration = {0.0, 0.0, w.alpha[h]};
  o.head_linear_acceleration = {w.a_com[h].x(), w.a_com[h].y(), 0.0};
  for (int i = 0; i < c.imus; ++i) {
    const ChainImu& s = c.imu[i];
    const int b = s.body;
    const double cb = std::cos(w.angle[b]), sb = std::sin(w.angle[b]);
    Eigen::Matrix3d R_GB;
    R_GB << cb, -sb, 0, sb, cb, 0, 0, 0, 1;
    const Vec2 r(cb * s.position_m.x() - sb * s.position_m.y(), sb * s.position_m.x() + cb * s.position_m.y());
    const Vec2 a = w.a_origin[b] + w.alpha[b] * Vec2(-r.y(), r.x()) - w.omega[b] * w.omega[b] * r;
    const laws::ImuReading rd = laws::imu_reading(R_GB * s.R_BS, Eigen::Vector3d(a.x(), a.y(), 0), c.gravity3_mps2,
                                                  Eigen::Vector3d(0, 0, w.omega[b]), s.range_mps2);
    for (int a3 = 0; a3 < 3; ++a3) o.imus[i][a3] = rd.specific_force_mps2[a3], o.imus[i][3 + a3] = rd.angular_velocity_rad_per_s[a3];
  }
  double fx = 0, fy = 0, mz = 0;  // positions are relative to the base origin already
  for (int b = 1; b < c.bodies; ++b) {
    const double m = c.body[b].mass_kg;
    const double px = m * (w.a_com[b].x() - c.gravity_mps2.x()), py = m * (w.a_com[b].y() - c.gravity_mps2.y());
    fx -= px, fy -= py;
    mz -= w.com[b].x() * py - w.com[b].y() * px + c.body[b].inertia_zz_kgm2 * w.alpha[b];
  }
  // An applied head load is carried by the base too (Newton–Euler of everything it carries).
  const Vec2& F = w.head_load_force_N;
  fx += F.x(), fy += F.y();
  mz += w.head_load_point_m.x() * F.y() - w.head_load_point_m.y() * F.x() + (w.head_load.active ? w.head_load.torque_Nm : 0.0);
  o.load_on_base = {fx, fy, mz};
}

void observe(const ChainModel& c, ChainOde& ode, double t, const double* y, Observation& o) {
  ode.evaluate(t, y);
  observe_kinematics(c, ode.workspace(), t, y, o);
  observe_accelerations(c, ode.workspace(), o);
}

// An integrator step end between output times matters only through the peaks and the
// contact events (Recorder). α and the head's linear acceleration need q̈, i.e. the full
// forward dynamics; contact forces need the bodies' positions and velocities (trigonometry);
// ω and the angles need neither. CVODE's last evaluation of f within the step is at the same
// time t_n, at a Newton iterate y* (usually the predictor) within the corrector's tolerance
// of y_n, and its results are still in the workspace. So:
// - the exact forward dynamics is evaluated only when a peak quantity that needs the head's
//   accelerations (|α|, |a|; PeakNeeds in engine/outputs.h) at y* comes within
//   kScreenMargin of its running peak (a miss would need y*'s estimate to be 25 % low,
//   where CVODE's error and convergence tests bound y_n − y* by a few times the tolerance),
//   and always inside the analysis window while a quantity integrates them over windows
//   (HIC, RIC of SPEC §14.2: PeakNeeds::kHeadAccelerationsEveryStep, Recorder::could_set_peak);
// - the contact forces at y_n are known to be zero without evaluating them when every
//   pair's depth at y* plus the most the actual y_n − y* can move its surfaces is negative
//   (pairs_certainly_apart: a rigorous bound, not an estimate);
// - otherwise positions, velocities and contact forces are evaluated exactly at y_n.
// The recorded peaks, contact events and grid are then those of evaluating every step end
// in full (test ChainStepEndScreen: identical with the screen off).
constexpr double kScreenMargin = 0.25;

void observe_step_end(const ChainModel& c, ChainOde& ode, const CvodeSolver& solver, const Recorder& rec, bool screen,
                      Observation& o) {
  const double t = solver.time();
  const double* y = solver.state();
  const ChainWorkspace& w = ode.workspace();
  if (!screen || !(ode.last_rhs_time() == t)) return observe(c, ode, t, y, o);
  if (rec.in_window(t)) {
    // The head's accelerations at y* estimate those at y_n (see above).
    o.head_angular_acceleration = {0.0, 0.0, w.alpha[c.head]};
    o.head_linear_acceleration = {w.a_com[c.head].x(), w.a_com[c.head].y(), 0.0};
    if (rec.could_set_peak(o, 1.0 - kScreenMargin)) return observe(c, ode, t, y, o);
  }
  std::array<double, kMaxDof> dq;
  for (int k = 0; k < c.dof; ++k) dq[k] = y[k] - ode.last_rhs_q()[k];
  if (pairs_certainly_apart(c, w, dq.data())) ode.evaluate_apart(t, y);
  else ode.evaluate_kinematics(t, y);
  observe_kinematics(c, w, t, y, o);
  // Cannot set a peak (or outside the window): accelerations not evaluated.
  o.head_angular_acceleration = o.head_linear_acceleration = {0.0, 0.0, 0.0};
}

}  // namespace

RunResult ChainEngine::run(const Model& m, const BaseMotion& base, const Protocol& p, const SolverOptions& o) const {
  p.validate();
  o.validate();
  if (o.integrator != IntegratorKind::kCpodes)
    throw Error("the chain engine integrates with CVODE (BDF); --integrator " + to_string(o.integrator) + " needs --engine simbody");
  const auto wall_start = std::chrono::steady_clock::now();
  const ChainModel c = compile_chain(m);
  RunResult r;
  r.engine = name();
  r.base_motion = base.describe();
  r.stats.integrator = "cvode-bdf";
  r.stats.accuracy = o.accuracy;
  ChainOde ode(c, base, p.head_load.get());
  CvodeSolver solver(ode, o.accuracy, o.internal_step_limit);
  Recorder rec(m, p);
  Observation obs(m);
  std::array<double, 2 * kMaxDof> y{}, yi{};
  RunLimits limits(o);
  for (size_t ji = 0, k = 0; ji < m.joints.size(); ++ji, ++k) {
    // Chain joint order may differ from model order: place defaults by model coordinate.
    for (int cj = 0; cj < c.dof; ++cj)
      if (c.model_coordinate[cj] == static_cast<int>(k)) {
        y[cj] = m.joints[ji].coordinates[0].default_value;
        y[c.dof + cj] = m.joints[ji].coordinates[0].default_speed;
      }
  }
  try {
    if (p.settle_duration_s > 0) {
      ode.shaking = false;
      solver.start(-p.settle_duration_s, y.data(), 0.0);
      while (solver.time() < 0.0) limits.step(solver.step());
      std::copy(solver.state(), solver.state() + 2 * c.dof, y.begin());
    }
    ode.shaking = true;  // the base's velocity jumps here; relative angles and rates stay continuous
    solver.start(0.0, y.data(), p.duration_s);
    observe(c, ode, 0.0, y.data(), obs);
    rec.observe(obs, true);
    r.settled_head_angle_rad = obs.head_angle_rel_torso_rad;
    const long n = std::lround(p.duration_s / p.output_step_s);
    long k = 1;
    while (solver.time() < p.duration_s) {
      const double t = solver.step();
      limits.step(t);
      for (; k <= n && (k == n ? p.duration_s : k * p.output_step_s) <= t; ++k) {
        const double tk = k == n ? p.duration_s : k * p.output_step_s;
        solver.interpolate(tk, yi.data());
        observe(c, ode, tk, yi.data(), obs);
        rec.observe(obs, true);
      }
      observe_step_end(c, ode, solver, rec, screen_step_ends_, obs);
      rec.observe(obs, false);
    }
  } catch (const Error& e) {
    r.ok = false;
    r.failure = e.what();
  }
  const CvodeStats s = solver.stats();
  r.stats.steps_taken = s.steps;
  r.stats.steps_attempted = s.steps + s.error_test_failures + s.nonlinear_convergence_failures;
  r.stats.realizations = s.rhs_evaluations + s.jacobian_rhs_evaluations;
  r.stats.jacobian_evaluations = s.jacobian_evaluations;
  r.stats.error_test_failures = s.error_test_failures;
  r.stats.convergence_failures = s.nonlinear_convergence_failures;
  rec.finish(r);
  r.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace ahtsim
