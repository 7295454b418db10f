// The chain engine's torque-driven shaker (SPEC §14.1: the arm's three actuated pins on
// ground, the infant's torso welded at the grip, 3 + 8 coordinates) against independent
// truth:
//   * Simbody's coupled system (engine/simbody/simbody_system.h) at random states: the
//     accelerations of all 11 coordinates, with the applied torques clamped or not, the arm
//     inside and beyond its ranges of motion, the head in contact and apart;
//   * whole 5-s torque-driven shakes on both engines: peaks, trajectories, and whether and
//     when each torque limit binds;
//   * the energy balance with damping and contact off: the work of the arm's torques equals
//     the change of kinetic, gravitational and elastic energy, the energy evaluated by
//     Simbody (System::calcEnergy) at the chain's recorded states.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "ahtsim/engine/chain/chain_dynamics.h"
#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/chain/chain_model.h"
#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/laws/joint_law.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/torque_drive.h"

namespace ahtsim {
namespace {

using chain::ChainModel;
using chain::ChainWorkspace;

const char* const kShippedModels[] = {"infant-4.5mo", "infant-newborn", "infant-12mo"};
const char* const kArmJoints[3] = {"shoulder", "elbow", "wrist"};

const std::vector<double>& column(const RunResult& r, const std::string& name) {
  const int i = r.series.find(name);
  if (i < 0) throw std::runtime_error("no column " + name);
  return r.series.columns[i].values;
}

ArmTorqueProfile harmonic_profile(double shoulder_Nm, double elbow_Nm, double wrist_Nm, double f_hz) {
  ArmTorqueProfile p;
  p.ramp_s = 0.5;
  p.joints[0].harmonics = {{f_hz, shoulder_Nm, 0.0}};
  p.joints[1].harmonics = {{f_hz, elbow_Nm, 0.3}};
  p.joints[2].harmonics = {{f_hz, wrist_Nm, 0.0}};
  return p;
}

// The Simbody u index of every model joint (one rotation_z coordinate each).
int joint_of_model_coordinate(const Model& m, int coordinate) {
  int k = 0;
  for (size_t ji = 0; ji < m.joints.size(); ++ji)
    for (size_t i = 0; i < m.joints[ji].coordinates.size(); ++i, ++k)
      if (k == coordinate) return static_cast<int>(ji);
  return -1;
}

// Sets Simbody's coupled state from chain-ordered y = (q, q̇): the arm's Pin angles are
// minus the chain's arm coordinates (chain_model.h), the infant's joints the same.
void set_simbody_state(const Model& m, const ChainModel& c, const SimbodySystem& sys, SimTK::State& s, const double* y) {
  for (int k = 0; k < c.dof; ++k) {
    const SimTK::MobilizedBody& mb =
        k < 3 ? sys.arm_mobods[k] : sys.joint_mobods[joint_of_model_coordinate(m, c.model_coordinate[k])];
    const double sign = k < 3 ? -1.0 : 1.0;
    mb.setOneQ(s, 0, sign * y[k]);
    mb.setOneU(s, 0, sign * y[c.dof + k]);
  }
}

double simbody_udot(const Model& m, const ChainModel& c, const SimbodySystem& sys, const SimTK::State& s, int k) {
  const SimTK::MobilizedBody& mb =
      k < 3 ? sys.arm_mobods[k] : sys.joint_mobods[joint_of_model_coordinate(m, c.model_coordinate[k])];
  return (k < 3 ? -1.0 : 1.0) * s.getUDot()[mb.getFirstUIndex(s)];
}

// ---------------------------------------------------------------------------------------
// Random states of the coupled system: both evaluate the same closed-form physics, so q̈
// agrees to rounding. q̈ goes through M⁻¹, whose condition number grows with the 2.3-kg head
// on 0.03-kg vertebrae and now the 7-kg arm segments too; 1e-9 relative is far above the
// rounding (measured below) and far below any modelling error (a wrong grip offset, sign or
// weld angle changes q̈ by ≥ 1e-3).
TEST(ChainTorqueDrive, AccelerationsMatchSimbodyAtRandomStates) {
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  for (const char* name : kShippedModels) {
    const Model m = io::load_model(name);
    // Large harmonics and a low strength so that about half the states clamp a torque.
    const ArmDrive drive = shaker::make_arm_drive(arm, harmonic_profile(150.0, 120.0, 15.0, 2.5), 0.5);
    const ChainModel c = chain::compile_chain(m, drive);
    ASSERT_EQ(c.dof, 11) << name;
    SimbodySystem sys(m, drive);
    sys.arm_torques->driving = true;
    const ArmTorqueEvaluator profile(drive.profile);
    double worst = 0.0;
    int clamped = 0, beyond_range = 0, in_contact = 0;
    for (int trial = 0; trial < 30; ++trial) {
      const double t = 0.2 + 1.0 * std::abs(u(rng));
      std::array<double, 3> static_Nm;
      for (int j = 0; j < 3; ++j) static_Nm[j] = 20.0 * u(rng);
      sys.arm_torques->static_Nm = static_Nm;
      std::vector<double> y(2 * c.dof);
      for (int j = 0; j < 3; ++j) {
        // Arm angles up to 0.9 rad from neutral: the elbow's and wrist's ranges are reached.
        y[j] = -(drive.neutral_pose_rad[j] + 0.9 * u(rng));
        y[c.dof + j] = 4.0 * u(rng);
      }
      for (int k = 3; k < c.dof; ++k) y[k] = 0.12 * u(rng) - 0.04, y[c.dof + k] = 5.0 * u(rng);
      SimTK::State s = sys.make_state(m, t);
      set_simbody_state(m, c, sys, s, y.data());
      sys.system.realize(s, SimTK::Stage::Acceleration);

      ChainWorkspace w(c.dof);
      std::array<bool, 3> bound{};
      const std::array<double, 3> tau = arm_applied_torques(drive, profile, static_Nm, t, &bound);
      for (int j = 0; j < 3; ++j) {
        const double range = arm_range_torque(drive, j, -y[j], -y[c.dof + j]);
        w.applied_joint_torque[j] = -(tau[j] + range);
        beyond_range += range != 0.0;
      }
      clamped += bound[0] || bound[1] || bound[2];
      compute_forward_dynamics(c, FixedBaseMotion().at(0.0), y.data(), y.data() + c.dof, w);
      for (int i = 0; i < c.pairs; ++i) in_contact += w.contact_force_N[i] > 0;
      double scale = 0.0, diff = 0.0;
      for (int k = 0; k < c.dof; ++k) {
        const double ref = simbody_udot(m, c, sys, s, k);
        scale = std::max(scale, std::abs(ref));
        diff = std::max(diff, std::abs(w.qdd[k] - ref));
      }
      EXPECT_LT(diff / scale, 1e-9) << name << " trial " << trial;
      worst = std::max(worst, diff / scale);
    }
    std::printf("[ %s ] coupled random states: worst rel. error of q̈ %.2e (%d/30 clamped, %d arm joints beyond "
                "their range, %d contacts)\n",
                name, worst, clamped, beyond_range, in_contact);
    EXPECT_GT(clamped, 5);
    EXPECT_GT(beyond_range, 5);
  }
}

// ---------------------------------------------------------------------------------------
// Whole torque-driven shakes, settling and static solve included, on both engines.
struct ShakeComparison {
  double omega_rel = 0, alpha_rel = 0;
  double arm_angle_diff_rad = 0, head_omega_diff = 0, peak_omega = 0;
  double static_rel = 0;
};

ShakeComparison compare_shakes(const Model& m, const RunResult& c, const RunResult& s, double until_s) {
  ShakeComparison r;
  r.omega_rel = std::abs(c.peaks[PeakId::kAngularVelocity].value / s.peaks[PeakId::kAngularVelocity].value - 1);
  r.alpha_rel = std::abs(c.peaks[PeakId::kAngularAcceleration].value / s.peaks[PeakId::kAngularAcceleration].value - 1);
  r.peak_omega = s.peaks[PeakId::kAngularVelocity].value;
  EXPECT_EQ(c.series.rows(), s.series.rows());
  for (int j = 0; j < 3; ++j) {
    const auto &a = column(c, std::string("arm_") + kArmJoints[j] + "_angle"), &b = column(s, std::string("arm_") + kArmJoints[j] + "_angle");
    for (size_t k = 0; k < a.size() && c.series.time_s[k] <= until_s; ++k)
      r.arm_angle_diff_rad = std::max(r.arm_angle_diff_rad, std::abs(a[k] - b[k]));
    r.static_rel = std::max(r.static_rel, std::abs(c.arm_drive->static_torque_Nm[j] / s.arm_drive->static_torque_Nm[j] - 1));
  }
  const auto &wc = column(c, "head_angular_velocity_z"), &ws = column(s, "head_angular_velocity_z");
  for (size_t k = 0; k < wc.size() && c.series.time_s[k] <= until_s; ++k)
    r.head_omega_diff = std::max(r.head_omega_diff, std::abs(wc[k] - ws[k]));
  (void)m;
  return r;
}

TEST(ChainTorqueDrive, WholeShakesMatchSimbody) {
  const Model m = io::load_model("infant-4.5mo");
  const shaker::ShakerArm example =
      io::load_shaker(std::string(AHTSIM_SOURCE_DIR) + "/examples/shakers/torque-harmonic-4.5mo.toml");
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  struct Case {
    const char* what;
    ArmDrive drive;
  };
  // The shipped example (no limit binds) and a harder shake at strength 0.5 whose shoulder
  // and elbow torques clamp.
  const std::vector<Case> cases = {
      {"shipped example", shaker::make_arm_drive(example, *example.torque_drive, 1.0)},
      {"strength 0.5, clamped", shaker::make_arm_drive(arm, harmonic_profile(45.0, 35.0, 0.5, 3.0), 0.5)},
  };
  // Driven by torques alone the arm is unstable (the settled infant above the wrist, the
  // raised forearm above the elbow), so the engines' integration errors grow: at accuracy
  // 1e-8 the trajectories agree to ~1e-4 rad (arm) and ~1e-2 rad/s (head ω) for 3 s and
  // drift apart after (measured: 1.8e-2 rad by 5 s in the example; 0.5 rad in the clamped
  // case, whose infant spins about the wrist). The peaks are compared over the whole 5 s in
  // the example, and over the first 3 s in the clamped case, whose late impacts differ once
  // the trajectories have (peak |α| over 5 s: 6 % apart).
  SolverOptions o;
  o.accuracy = 1e-8;
  for (const Case& k : cases) {
    Protocol p = Protocol::for_model(m);
    if (k.drive.limit_positive_Nm[0] < 80.0) p.window_end_s = 3.0;
    const RunResult c = ChainEngine().run_arm_driven(m, k.drive, p, o);
    const RunResult s = SimbodyEngine().run_arm_driven(m, k.drive, p, o);
    ASSERT_TRUE(c.ok) << c.failure;
    ASSERT_TRUE(s.ok) << s.failure;
    ASSERT_TRUE(c.arm_drive && s.arm_drive);
    const ShakeComparison r = compare_shakes(m, c, s, p.duration_s);
    const ShakeComparison early = compare_shakes(m, c, s, 3.0);
    std::printf("[ %s ] peak |ω| chain %.4f, simbody %.4f (%.3f %%); peak |α| chain %.1f, simbody %.1f (%.3f %%); "
                "τ^static %.1e rel.\n  over 5 s: largest arm angle difference %.2e rad, head ω difference %.3f rad/s of "
                "peak %.2f; steps chain %ld, simbody %ld; wall %.2f s / %.2f s\n",
                k.what, c.peaks[PeakId::kAngularVelocity].value, s.peaks[PeakId::kAngularVelocity].value, 100 * r.omega_rel,
                c.peaks[PeakId::kAngularAcceleration].value, s.peaks[PeakId::kAngularAcceleration].value, 100 * r.alpha_rel,
                r.static_rel, r.arm_angle_diff_rad, r.head_omega_diff, r.peak_omega, c.stats.steps_taken,
                s.stats.steps_taken, c.stats.wall_time_s, s.stats.wall_time_s);
    EXPECT_LT(r.omega_rel, 0.005) << k.what;
    EXPECT_LT(r.alpha_rel, 0.005) << k.what;
    EXPECT_LT(r.static_rel, 1e-5) << k.what;  // the settled states differ by the integrators' errors
    std::printf("  over the first 3 s: largest arm angle difference %.2e rad, head ω difference %.3e rad/s\n",
                early.arm_angle_diff_rad, early.head_omega_diff);
    EXPECT_LT(early.arm_angle_diff_rad, 1e-3) << k.what;
    EXPECT_LT(early.head_omega_diff, 0.05) << k.what;
    for (int j = 0; j < 3; ++j) {
      const ArmDriveOutcome &a = *c.arm_drive, &b = *s.arm_drive;
      std::printf("    %s: bound chain %d at %.4f s, simbody %d at %.4f s; peak +%.2f/−%.2f vs +%.2f/−%.2f N·m\n",
                  kArmJoints[j], a.limit_bound[j], a.first_bound_time_s[j], b.limit_bound[j], b.first_bound_time_s[j],
                  a.peak_positive_Nm[j], a.peak_negative_Nm[j], b.peak_positive_Nm[j], b.peak_negative_Nm[j]);
      EXPECT_EQ(a.limit_bound[j], b.limit_bound[j]) << k.what << " " << kArmJoints[j];
      if (a.limit_bound[j] && b.limit_bound[j]) EXPECT_NEAR(a.first_bound_time_s[j], b.first_bound_time_s[j], 2e-3);
      EXPECT_NEAR(a.peak_positive_Nm[j], b.peak_positive_Nm[j], 0.005 * std::max(1.0, b.peak_positive_Nm[j]));
      EXPECT_NEAR(a.peak_negative_Nm[j], b.peak_negative_Nm[j], 0.005 * std::max(1.0, b.peak_negative_Nm[j]));
    }
    if (std::string(k.what) != "shipped example") {
      EXPECT_TRUE(c.arm_drive->limit_bound[0] || c.arm_drive->limit_bound[1]) << "the clamped case must clamp";
    }
  }
}

// ---------------------------------------------------------------------------------------
// Energy balance: damping and contact off, the ranges of motion out of reach, no settling
// (the static solve at the default state). Then the only non-conservative forces are the
// arm's torques, and W(t) = ∫ Σ_j τ_j θ̇_j dt (τ of all arms, trapezoid rule on a 0.1-ms
// grid) equals E(t) − E(0), E = kinetic + gravitational potential (Simbody's calcEnergy of
// the coupled system, set to the chain's recorded state) + the joint laws' elastic energy.
TEST(ChainTorqueDrive, WorkOfTheArmTorquesEqualsTheChangeOfEnergy) {
  Model m = io::load_model("infant-4.5mo");
  override_value(m, "damping", 0.0, "test");
  m.pairs.clear();
  validate(m, "test");
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  ArmDrive drive = shaker::make_arm_drive(arm, harmonic_profile(20.0, 10.0, 0.5, 2.0), 1.0);
  // No range-of-motion forces (stiffness 0: arm_range_torque is zero): the hand, free, spins
  // the infant about the wrist within the second.
  for (ArmRange& r : drive.ranges) r.stiffness_Nm_per_rad = 0.0, r.damping_Nms_per_rad = 0.0;
  Protocol p = Protocol::for_model(m, 1.0);
  p.settle_duration_s = 0.0;
  p.output_step_s = 1e-4;
  SolverOptions o;
  o.accuracy = 1e-9;
  {
  const RunResult r = ChainEngine().run_arm_driven(m, drive, p, o);
  ASSERT_TRUE(r.ok) << r.failure;
  const ChainModel c = chain::compile_chain(m, drive);
  SimbodySystem sys(m, drive);
  std::vector<const std::vector<double>*> q(c.dof), u(c.dof);
  for (int k = 0; k < c.dof; ++k) {
    const std::string n = k < 3 ? std::string("arm_") + kArmJoints[k] : [&] {
      const int ji = joint_of_model_coordinate(m, c.model_coordinate[k]);
      return m.joints[ji].coordinates[0].name;
    }();
    q[k] = &column(r, k < 3 ? n + "_angle" : n);
    u[k] = &column(r, n + "_rate");
  }
  std::array<const std::vector<double>*, 3> tau;
  for (int j = 0; j < 3; ++j) tau[j] = &column(r, std::string("arm_") + kArmJoints[j] + "_torque");
  auto energy = [&](size_t row) {
    SimTK::State s = sys.make_state(m, r.series.time_s[row]);
    for (int k = 0; k < c.dof; ++k) {
      const SimTK::MobilizedBody& mb =
          k < 3 ? sys.arm_mobods[k] : sys.joint_mobods[joint_of_model_coordinate(m, c.model_coordinate[k])];
      mb.setOneQ(s, 0, (*q[k])[row]);
      mb.setOneU(s, 0, (*u[k])[row]);
    }
    sys.system.realize(s, SimTK::Stage::Dynamics);
    double e = sys.system.calcEnergy(s);
    for (const JointLaw& l : m.laws) {
      int k = 3;
      while (joint_of_model_coordinate(m, c.model_coordinate[k]) != l.joint_index) ++k;
      e += laws::joint_elastic_energy(l.law, (*q[k])[row]);
    }
    return e;
  };
  // joint_elastic_energy integrates the exponential branches in closed form; beyond |Bφ| = 40
  // the laws continue linearly (SPEC §13), which it does not follow: the balance is checked
  // up to the first grid row where any joint gets within 10 % of that regime (measured: none
  // does within the second; Simbody's run through the same check: 3.0e-5 J of 67.5 J).
  double largest_B = 0.0;
  for (const JointLaw& l : m.laws)
    if (const auto* e = std::get_if<ExponentialLaw>(&l.law)) largest_B = std::max({largest_B, e->B_extension_per_rad, e->B_flexion_per_rad});
  const double angle_limit_rad = 0.9 * 40.0 / largest_B;
  const double e0 = energy(0);
  double work = 0.0, worst = 0.0, scale = 0.0, checked_until_s = 0.0;
  for (size_t k = 1; k < r.series.rows(); ++k) {
    bool beyond = false;
    for (int kk = 3; kk < c.dof; ++kk) beyond = beyond || std::abs((*q[kk])[k]) > angle_limit_rad;
    if (beyond) break;
    checked_until_s = r.series.time_s[k];
    const double dt = r.series.time_s[k] - r.series.time_s[k - 1];
    for (int j = 0; j < 3; ++j)  // the modelled arm's torque is arms × the per-arm one
      work += 0.5 * dt * drive.arms * ((*tau[j])[k] * (*u[j])[k] + (*tau[j])[k - 1] * (*u[j])[k - 1]);
    if (k % 100 != 0) continue;
    worst = std::max(worst, std::abs(energy(k) - e0 - work));

    scale = std::max(scale, std::abs(work));
  }
  std::printf("largest |ΔE − W| %.3e J of max |W| %.3f J, up to t = %.3f s\n", worst, scale,
              checked_until_s);
  EXPECT_GT(checked_until_s, 0.5);
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-4 * scale);
  }
}
}  // namespace
}  // namespace ahtsim
