#include "ahtsim/engine/chain/chain_engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <Eigen/Cholesky>

#include "ahtsim/engine/arm_drive_record.h"
#include "ahtsim/engine/chain/chain_dynamics.h"
#include "ahtsim/engine/chain/cvode_solver.h"
#include "ahtsim/engine/chain/run_loop.h"
#include "ahtsim/engine/recorder.h"
#include "ahtsim/error.h"
#include "ahtsim/laws/imu.h"

namespace ahtsim {
namespace {
using namespace chain;

// The engine's state vector: (q, q̇) and, after them, the rate-dependent laws' internal
// states h (SPEC §14.4), which start relaxed (0) with the settling phase.
constexpr int kMaxState = 2 * kMaxDof + kMaxLawStates;
using StateArray = std::array<double, kMaxState>;

// ẏ = f(t, y) with y = (q, q̇, h): the chain on its base, held still while settling. With
// internal states the system is no longer (q, v) alone, and CVODE's dense Newton solver
// takes the place of the structured one (cvode_solver.h).
class ChainOde final : public OdeSystem {
 public:
  /// `arm` (with its profile and τ^static): the torque-driven arm of a fixed-base chain
  /// (compile_chain(model, arm)), driven while `shaking`.
  ChainOde(const ChainModel& c, const BaseMotion& base, const HeadLoad* load, const ArmDrive* arm = nullptr,
           const ArmTorqueEvaluator* profile = nullptr, std::array<double, 3> static_Nm = {0, 0, 0})
      : c_(c), base_(base), load_(load), arm_(arm), profile_(profile), static_Nm_(static_Nm), w_(c.dof) {
    if (load_) {
      w_.head_load.active = true;
      w_.head_load.in_head_frame = load_->frame == LoadFrame::kHead;
      w_.head_load.point_m = Vec2(load_->point_m[0], load_->point_m[1]);
    }
  }
  int dimension() const override { return 2 * c_.dof + c_.law_states; }
  bool is_second_order() const override { return c_.law_states == 0; }
  int rhs(double t, const double* y, double* ydot) override {
    evaluate(t, y);
    last_rhs_time_ = t;
    std::copy(y, y + c_.dof, last_rhs_q_.begin());
    for (int k = 0; k < c_.dof; ++k) ydot[k] = y[c_.dof + k], ydot[c_.dof + k] = w_.qdd[k];
    if (c_.law_states) compute_law_state_derivatives(c_, y, y + c_.dof, y + 2 * c_.dof, ydot + 2 * c_.dof);
    return std::isfinite(w_.qdd.sum()) ? 0 : 1;  // > 0: CVODE retries with a smaller step
  }
  /// Forward dynamics at (t, y), leaving everything in workspace().
  void evaluate(double t, const double* y) {
    if (load_) {  // held at its t = 0 value while settling, like the base
      const HeadLoadSample a = load_->at(shaking ? t : 0.0);
      w_.head_load.force_N = Vec2(a.force_x_N, a.force_y_N);
      w_.head_load.torque_Nm = a.torque_z_Nm;
    }
    if (arm_) set_arm_torques(t, y);
    w_.law_states = c_.law_states ? y + 2 * c_.dof : nullptr;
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
      cached_base_ = shaking ? base_.at(t) : BaseKinematics{base_.at(0.0).position, {}, {}, {}, {}, {}};
      cached_time_ = t, cached_shaking_ = shaking;
    }
    return cached_base_;
  }
  const ChainWorkspace& workspace() const { return w_; }
  /// The arm's applied torques at time t (all arms, joint torques of shaker/arm.h) and which
  /// clamps acted: arm_applied_torques, the function Simbody's coupling applies.
  std::array<double, 3> arm_torques(double t, std::array<bool, 3>* bound) const {
    return arm_applied_torques(*arm_, *profile_, static_Nm_, t, bound);
  }
  bool shaking = false;

 private:
  // The arm's generalized forces in chain coordinates (q = −θ, so Q = −τ): the applied
  // torques and the range-of-motion limits at θ = −q, θ̇ = −q̇ (SPEC §14.1).
  void set_arm_torques(double t, const double* y) {
    const std::array<double, 3> tau = arm_torques(t, nullptr);
    for (int j = 0; j < 3; ++j)
      w_.applied_joint_torque[j] = -(tau[j] + arm_range_torque(*arm_, j, -y[j], -y[c_.dof + j]));
  }
  const ChainModel& c_;
  const BaseMotion& base_;
  const HeadLoad* load_;
  const ArmDrive* arm_;
  const ArmTorqueEvaluator* profile_;
  std::array<double, 3> static_Nm_;
  ChainWorkspace w_;
  BaseKinematics cached_base_;
  double cached_time_ = std::nan(""), last_rhs_time_ = std::nan("");
  std::array<double, kMaxDof> last_rhs_q_{};
  bool cached_shaking_ = false;
};

// What needs positions and velocities only (after ChainOde::evaluate or evaluate_kinematics).
// The model base's (torso's) origin relative to the chain's base origin, and its angle: on
// the chain's base itself, or welded to the arm's hand (chain_model.h).
Vec2 torso_origin(const ChainModel& c, const ChainWorkspace& w) {
  if (c.base_body == 0) return Vec2::Zero();
  const int b = c.base_body;
  const double cb = w.cos_angle[b], sb = w.sin_angle[b];
  const Vec2& r = c.base_in_body_m;
  return w.origin[b] + Vec2(cb * r.x() - sb * r.y(), sb * r.x() + cb * r.y());
}
double torso_angle(const ChainModel& c, const ChainWorkspace& w) { return w.angle[c.base_body] + c.base_in_body_angle_rad; }

void observe_kinematics(const ChainModel& c, const ChainWorkspace& w, double t, const double* y, Observation& o) {
  o.time_s = t;
  const Vec2 torso = w.base_origin_m + torso_origin(c, w);
  o.base = {torso.x(), torso.y(), torso_angle(c, w)};
  for (int k = c.arm_joints; k < c.dof; ++k)
    o.coordinates[c.model_coordinate[k]] = y[k], o.coordinate_rates[c.model_coordinate[k]] = y[c.dof + k];
  o.head_angular_velocity = {0.0, 0.0, w.omega[c.head]};
  o.head_angle_rel_torso_rad = std::remainder(w.angle[c.head] - torso_angle(c, w), 2 * M_PI);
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
  // Moments about the torso origin (the chain's base origin, or the torso welded to the arm).
  const Vec2 o_T = torso_origin(c, w);
  double fx = 0, fy = 0, mz = 0;
  for (int b = c.first_carried_body; b < c.bodies; ++b) {
    const double m = c.body[b].mass_kg;
    const double px = m * (w.a_com[b].x() - c.gravity_mps2.x()), py = m * (w.a_com[b].y() - c.gravity_mps2.y());
    const Vec2 r = w.com[b] - o_T;
    fx -= px, fy -= py;
    mz -= r.x() * py - r.y() * px + c.body[b].inertia_zz_kgm2 * w.alpha[b];
  }
  // An applied head load is carried by the base too (Newton–Euler of everything it carries).
  const Vec2& F = w.head_load_force_N;
  const Vec2 r = w.head_load_point_m - o_T;
  fx += F.x(), fy += F.y();
  mz += r.x() * F.y() - r.y() * F.x() + (w.head_load.active ? w.head_load.torque_Nm : 0.0);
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
  // With the torso on the arm its pose needs the positions: no angles-only shortcut.
  if (c.base_body == 0 && pairs_certainly_apart(c, w, dq.data())) ode.evaluate_apart(t, y);
  else ode.evaluate_kinematics(t, y);
  observe_kinematics(c, w, t, y, o);
  // Cannot set a peak (or outside the window): accelerations not evaluated.
  o.head_angular_acceleration = o.head_linear_acceleration = {0.0, 0.0, 0.0};
}

// The model's default coordinates and speeds in chain order (chain joint order may differ
// from model order: placed by model coordinate).
void default_state(const Model& m, const ChainModel& c, double* y) {
  for (size_t ji = 0, k = 0; ji < m.joints.size(); ++ji, ++k)
    for (int cj = c.arm_joints; cj < c.dof; ++cj)
      if (c.model_coordinate[cj] == static_cast<int>(k)) {
        y[cj] = m.joints[ji].coordinates[0].default_value;
        y[c.dof + cj] = m.joints[ji].coordinates[0].default_speed;
      }
}

// The torque-driven arm's observation (every grid row and step end): its applied torques
// depend on time only; angles and rates are minus the chain coordinates (chain_model.h).
void observe_arm(const ChainModel& c, const ChainOde& ode, double t, const double* y, bool on_grid, const Protocol& p,
                 ArmDriveRecord& arm) {
  std::array<bool, 3> bound{};
  const std::array<double, 3> tau = ode.arm_torques(t, &bound);
  std::array<double, 3> q, u;
  for (int j = 0; j < 3; ++j) q[j] = -y[j], u[j] = -y[c.dof + j];
  arm.observe(t, tau, bound, q, u, on_grid, p.window_start_s, p.window_end_s);
}

// The shaking phase from y at t = 0 to the protocol's end: grid rows and step ends into the
// recorder (and the arm's record, for a torque-driven run).
void shake(const ChainModel& c, ChainOde& ode, CvodeSolver& solver, const Protocol& p, bool screen, RunLimits& limits,
           Recorder& rec, Observation& obs, const double* y, RunResult& r, ArmDriveRecord* arm) {
  StateArray yi{};
  ode.shaking = true;  // the base's velocity jumps here; relative angles and rates stay continuous
  solver.start(0.0, y, p.duration_s);
  observe(c, ode, 0.0, y, obs);
  rec.observe(obs, true);
  if (arm) observe_arm(c, ode, 0.0, y, true, p, *arm);
  r.settled_head_angle_rad = obs.head_angle_rel_torso_rad;
  integrate_shake(
      solver, p, limits, yi.data(),
      [&](double tk, const double* y_k) {
        observe(c, ode, tk, y_k, obs);
        rec.observe(obs, true);
        if (arm) observe_arm(c, ode, tk, y_k, true, p, *arm);
      },
      [&] {
        observe_step_end(c, ode, solver, rec, screen, obs);
        rec.observe(obs, false);
        if (arm) observe_arm(c, ode, solver.time(), solver.state(), false, p, *arm);
      });
}

// SPEC §14.1's static solve on the coupled chain at the settled state y (the arm at rest at
// its neutral pose): with the arm held (q̈_arm = 0) the infant's accelerations solve
// M_ii q̈_i = Q_i, and the torques the held pins carry are τ_arm = M_ai q̈_i − Q_a (M q̈ =
// Q + τ), as Simbody's findMotionForces on its locked pins. Returned as joint torques of
// shaker/arm.h (all arms): minus the chain coordinates' generalized forces.
std::array<double, 3> static_arm_torques(const ChainModel& c, const double* y, const HeadLoad* load) {
  ChainWorkspace w(c.dof);
  w.law_states = c.law_states ? y + 2 * c.dof : nullptr;
  if (load) {  // held at its t = 0 value, as while settling
    const HeadLoadSample a = load->at(0.0);
    w.head_load = {true, load->frame == LoadFrame::kHead, Vec2(load->point_m[0], load->point_m[1]),
                   Vec2(a.force_x_N, a.force_y_N), a.torque_z_Nm};
  }
  compute_kinematics(c, FixedBaseMotion().at(0.0), y, y + c.dof, w);
  compute_mass_matrix(c, w);
  compute_generalized_forces(c, y, y + c.dof, w);
  const int a = c.arm_joints, n = c.dof - a;
  const MatrixN Mii = w.mass_matrix.block(a, a, n, n);
  const VectorN qdd_i = Mii.ldlt().solve(w.generalized_force.segment(a, n));
  const VectorN tau = w.mass_matrix.block(0, a, a, n) * qdd_i - w.generalized_force.head(a);
  return {-tau[0], -tau[1], -tau[2]};
}

}  // namespace

RunResult ChainEngine::run(const Model& m, const BaseMotion& base, const Protocol& p, const SolverOptions& o) const {
  p.validate();
  o.validate();
  if (o.integrator != IntegratorKind::kCpodes)
    throw Error("the chain engine integrates with CVODE (BDF); --integrator " + to_string(o.integrator) + " needs --engine simbody");
  if (base.is_spatial())
    throw Error("the chain engine moves its base in the sagittal plane only; this base motion (" + base.describe() +
                ") leaves it: use --engine spatial or auto");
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
  StateArray y{};  // the laws' states relaxed (0)
  RunLimits limits(o);
  default_state(m, c, y.data());
  try {
    ode.shaking = false;
    settle(solver, p, limits, y.data(), ode.dimension());
    shake(c, ode, solver, p, screen_step_ends_, limits, rec, obs, y.data(), r, nullptr);
  } catch (const Error& e) {
    r.ok = false;
    r.failure = e.what();
  }
  add_cvode_stats(solver.stats(), r.stats);
  rec.finish(r);
  r.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

RunResult ChainEngine::run_arm_driven(const Model& m, const ArmDrive& drive, const Protocol& p, const SolverOptions& o) const {
  p.validate();
  o.validate();
  if (o.integrator != IntegratorKind::kCpodes)
    throw Error("the chain engine integrates with CVODE (BDF); --integrator " + to_string(o.integrator) + " needs --engine simbody");
  const auto wall_start = std::chrono::steady_clock::now();
  const ChainModel c = compile_chain(m, drive);  // checks the drive
  const ChainModel infant = compile_chain(m);
  const ArmTorqueEvaluator profile(drive.profile);
  RunResult r;
  r.engine = name();
  r.base_motion = drive.describe();
  r.stats.integrator = "cvode-bdf";
  r.stats.accuracy = o.accuracy;
  Recorder rec(m, p);
  Observation obs(m);
  ArmDriveRecord arm(drive);
  RunLimits limits(o);
  // The coupled state: the arm at its neutral pose and at rest, the infant at its defaults.
  StateArray y{};  // the laws' states relaxed (0)
  for (int j = 0; j < 3; ++j) y[j] = -drive.neutral_pose_rad[j];
  default_state(m, c, y.data());
  // While settling the arm is held at its neutral pose (as Simbody locks its pins): the
  // infant alone on a still base at the torso's neutral pose in ground.
  ChainWorkspace w0(c.dof);
  compute_kinematics(c, FixedBaseMotion().at(0.0), y.data(), y.data() + c.dof, w0);
  const Vec2 torso = torso_origin(c, w0);
  const FixedBaseMotion held({torso.x(), torso.y(), torso_angle(c, w0)});
  std::unique_ptr<ChainOde> ode;
  const FixedBaseMotion ground;
  try {
    if (p.settle_duration_s > 0) {
      StateArray yi{};
      default_state(m, infant, yi.data());
      ChainOde settling(infant, held, p.head_load.get());
      CvodeSolver solver(settling, o.accuracy, o.internal_step_limit);
      settling.shaking = false;
      try {
        settle(solver, p, limits, yi.data(), settling.dimension());
      } catch (...) {
        add_cvode_stats(solver.stats(), r.stats);
        throw;
      }
      add_cvode_stats(solver.stats(), r.stats);
      // The same joints in the same topological order, behind the arm's three.
      for (int k = 0; k < infant.dof; ++k)
        for (int cj = c.arm_joints; cj < c.dof; ++cj)
          if (c.model_coordinate[cj] == infant.model_coordinate[k])
            y[cj] = solver.state()[k], y[c.dof + cj] = solver.state()[infant.dof + k];
      // The laws' states: the same laws in the same order (compile_chain).
      for (int i = 0; i < infant.law_states; ++i) y[2 * c.dof + i] = solver.state()[2 * infant.dof + i];
    }
    const std::array<double, 3> static_Nm = static_arm_torques(c, y.data(), p.head_load.get());
    arm.set_static_torque(static_Nm);
    // Released with the profile's initial rates (chain rates are minus the joint rates).
    for (int j = 0; j < 3; ++j) y[c.dof + j] = -drive.profile.initial_rates_rad_per_s[j];
    ode = std::make_unique<ChainOde>(c, ground, p.head_load.get(), &drive, &profile, static_Nm);
    CvodeSolver solver(*ode, o.accuracy, o.internal_step_limit);
    try {
      shake(c, *ode, solver, p, screen_step_ends_, limits, rec, obs, y.data(), r, &arm);
    } catch (...) {
      add_cvode_stats(solver.stats(), r.stats);
      throw;
    }
    add_cvode_stats(solver.stats(), r.stats);
  } catch (const Error& e) {
    r.ok = false;
    r.failure = e.what();
  }
  rec.finish(r);
  arm.finish(r);
  r.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace ahtsim
