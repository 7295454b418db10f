// The chain engine against the Simbody engine (the reference) on whole runs: every shipped
// reference infant under the arc and the linear reference shakes (through the simulate
// tool, settling included), every lamb and phantom under a shipped base recording, and
// randomised parameter sets and shakes across the ranges of SPEC §11.1. Both engines integrate at the same accuracy; what they must agree on is the
// output grid (joint angles, head angular velocity) and the study's peaks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "ahtsim/engine/engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/arm_motion.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

const std::vector<double>& column(const RunResult& r, const std::string& name) {
  const int i = r.series.find(name);
  if (i < 0) throw std::runtime_error("no column " + name);
  return r.series.columns[i].values;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

struct RunComparison {
  double max_joint_angle_diff_rad = 0;
  double max_omega_diff = 0, peak_omega = 0;
  double omega_peak_rel = 0, alpha_peak_rel = 0, force_peak_rel = 0;
  double force_peak_N = 0;
  double linear_peak_rel = 0, imu_accel_diff_rel = 0;
  // The injury criteria of SPEC §14.2 (HIC15, HIC36, BrIC, RIC36, Δω): relative difference each.
  std::vector<std::pair<PeakId, double>> criteria_rel;
  double delta_omega_diff = 0;  ///< |Δω_chain − Δω_simbody| (rad/s)
  int events_chain = 0, events_simbody = 0;
  // Significant contact events (peak force > 1 % of the run's largest): matched in order.
  int significant_chain = 0, significant_simbody = 0;
  double event_start_diff_s = 0, event_peak_rel = 0;
};

std::vector<ContactEvent> significant_events(const RunResult& r, double max_force_N) {
  std::vector<ContactEvent> e;
  for (const auto& ev : r.contact_events)
    if (ev.peak_force_N > 0.01 * max_force_N) e.push_back(ev);
  return e;
}

/// Grid and peak differences of two runs of the same model (chain vs Simbody).
RunComparison compare_runs(const Model& m, const RunResult& c, const RunResult& s) {
  RunComparison r;
  EXPECT_TRUE(c.ok) << c.failure;
  EXPECT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(c.series.rows(), s.series.rows());
  const size_t n = std::min(c.series.rows(), s.series.rows());
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(c.series.time_s[i], s.series.time_s[i], 1e-12);
  for (const auto& j : m.joints)
    for (const auto& q : j.coordinates) {
      const auto &a = column(c, q.name), &b = column(s, q.name);
      for (size_t i = 0; i < n; ++i)
        r.max_joint_angle_diff_rad = std::max(r.max_joint_angle_diff_rad, std::abs(a[i] - b[i]));
    }
  const auto &wa = column(c, "head_angular_velocity_z"), &wb = column(s, "head_angular_velocity_z");
  for (size_t i = 0; i < n; ++i) {
    r.max_omega_diff = std::max(r.max_omega_diff, std::abs(wa[i] - wb[i]));
    r.peak_omega = std::max(r.peak_omega, std::abs(wb[i]));
  }
  r.omega_peak_rel = rel(c.peaks[PeakId::kAngularVelocity].value, s.peaks[PeakId::kAngularVelocity].value);
  r.alpha_peak_rel =
      rel(c.peaks[PeakId::kAngularAcceleration].value, s.peaks[PeakId::kAngularAcceleration].value);
  r.force_peak_N = s.peaks[PeakId::kContactForce].value;
  r.linear_peak_rel = rel(c.peaks[PeakId::kLinearAcceleration].value, s.peaks[PeakId::kLinearAcceleration].value);
  for (const PeakQuantity& q : peak_quantities())
    if (q.criterion) r.criteria_rel.push_back({q.id, rel(c.peaks[q.id].value, s.peaks[q.id].value)});
  r.delta_omega_diff = std::abs(c.peaks[PeakId::kDeltaAngularVelocity].value - s.peaks[PeakId::kDeltaAngularVelocity].value);
  r.events_chain = static_cast<int>(c.contact_events.size());
  r.events_simbody = static_cast<int>(s.contact_events.size());
  const auto ec = significant_events(c, s.peaks[PeakId::kContactForce].value),
             es = significant_events(s, s.peaks[PeakId::kContactForce].value);
  r.significant_chain = static_cast<int>(ec.size());
  r.significant_simbody = static_cast<int>(es.size());
  for (size_t i = 0; i < std::min(ec.size(), es.size()); ++i) {
    EXPECT_EQ(ec[i].pair, es[i].pair);
    r.event_start_diff_s = std::max(r.event_start_diff_s, std::abs(ec[i].start_s - es[i].start_s));
    r.event_peak_rel = std::max(r.event_peak_rel, rel(ec[i].peak_force_N, es[i].peak_force_N));
  }
  if (s.series.find("head_imu_accel_x") >= 0) {
    double d = 0, peak = 0;
    for (const char* ax : {"head_imu_accel_x", "head_imu_accel_y"}) {
      const auto &a = column(c, ax), &b = column(s, ax);
      for (size_t i = 0; i < n; ++i)
        d = std::max(d, std::abs(a[i] - b[i])), peak = std::max(peak, std::abs(b[i]));
    }
    r.imu_accel_diff_rel = d / peak;
  }
  r.force_peak_rel = s.peaks[PeakId::kContactForce].value > 0
                         ? rel(c.peaks[PeakId::kContactForce].value, s.peaks[PeakId::kContactForce].value)
                         : std::abs(c.peaks[PeakId::kContactForce].value);
  return r;
}

void print(const char* what, const RunComparison& r, const RunResult& c, const RunResult& s) {
  std::printf(
      "[ %s ] grid: max |dq| %.4f deg, max |d omega| %.4f rad/s (%.3f %% of %.2f); peaks: omega "
      "%.3e, alpha %.3e, "
      "force %.3e (%.1f N), lin. acc. %.3e; IMU accel grid %.3e of peak; events %d/%d (significant "
      "%d/%d, start %.2e s, peak %.2e); wall chain %.3f s, simbody %.3f s\n",
      what, r.max_joint_angle_diff_rad / kDeg, r.max_omega_diff,
      100 * r.max_omega_diff / r.peak_omega, r.peak_omega, r.omega_peak_rel, r.alpha_peak_rel,
      r.force_peak_rel, r.force_peak_N, r.linear_peak_rel, r.imu_accel_diff_rel, r.events_chain,
      r.events_simbody, r.significant_chain, r.significant_simbody, r.event_start_diff_s,
      r.event_peak_rel, c.stats.wall_time_s, s.stats.wall_time_s);
  std::printf("[ %s ] criteria (chain / simbody, relative difference):", what);
  for (const auto& [id, d] : r.criteria_rel)
    std::printf(" %s %.6g / %.6g (%.2e)", peak_quantity(id).name, c.peaks[id].value, s.peaks[id].value, d);
  std::printf("\n");
}

// Tolerances. Both engines solve the same equations (tests/engine/chain/
// chain_dynamics_test.cpp: q̈ agrees to ~1e-12), so what differs is integration error at
// accuracy 1e-6 (SolverOptions' default, the converged accuracy of
// tests/engine/convergence_test.cpp), largest around impacts (a Hunt–Crossley impact
// lasts a few ms, and α peaks there). Measured worst over these 18 run pairs: joint angles
// 0.01°, head ω on the grid 0.33 % of its peak (newborn linear shake, an impact near
// t = 1.96 s; it shrinks to 0.07 % at accuracy 1e-7 and 0.002 % at 1e-8, so it is
// integration error, not a model difference), peaks ≤ 7e-4 relative, impact onsets ≤ 0.06 ms.
// What a model difference does (chain engine, 4.5-month arc shake, measured): head mass
// +1 % moves the joint angles by 0.45° and ω on the grid by 1.1 % of its peak; head COM
// +0.1 mm, damping +1 % or contact stiffness +1 % move the angles by 0.13–0.27°. Peaks are
// far less sensitive (≤ 0.7 % for all of these), so the grid is the discriminating check:
// joint angles to 0.05° (5× the measured noise, below every perturbation above), ω to 1 %
// of its peak (3× the worst noise), peaks to 0.5 %, each significant impact's peak force
// to 1 % and its onset to 0.5 ms.
constexpr double kJointAngleTol_rad = 0.05 * kDeg;
constexpr double kOmegaGridTol = 0.01;  // of the run's peak |ω|
constexpr double kPeakTol = 0.005;      // relative, every peak
constexpr double kImuGridTol = 0.01;    // of the run's peak |a| reading
constexpr double kEventPeakTol = 0.01;  // relative, each significant impact's peak force
constexpr double kEventStartTol_s = 5e-4;

void expect_agree(const RunComparison& r, const std::string& what, bool contact) {
  EXPECT_LT(r.max_joint_angle_diff_rad, kJointAngleTol_rad) << what;
  EXPECT_LT(r.max_omega_diff, kOmegaGridTol * r.peak_omega) << what;
  EXPECT_LT(r.omega_peak_rel, kPeakTol) << what;
  EXPECT_LT(r.alpha_peak_rel, kPeakTol) << what;
  EXPECT_LT(r.linear_peak_rel, kPeakTol) << what;
  // HIC, RIC (integrals) and BrIC (peaks) agree as peaks do (measured worst 4.3e-4 over
  // these runs). Δω takes |ω| at a window end inside a step from the linear interpolant
  // between step ends, whose error (≈ h²/8 · |dα/dt|, largest around impacts) depends on
  // where each engine's steps fall: measured worst 0.19 rad/s (0.9 % of Δω, newborn linear
  // shake) where ω on the grid differs by 0.028 rad/s. Bound: kOmegaGridTol of peak |ω| at
  // each of the window's two ends.
  for (const auto& [id, d] : r.criteria_rel)
    if (id != PeakId::kDeltaAngularVelocity) EXPECT_LT(d, kPeakTol) << what << " " << peak_quantity(id).name;
  EXPECT_LT(r.delta_omega_diff, 2 * kOmegaGridTol * r.peak_omega) << what;
  EXPECT_LT(r.imu_accel_diff_rel, kImuGridTol) << what;
  if (contact) {
    EXPECT_LT(r.force_peak_rel, kPeakTol) << what;
    EXPECT_GT(r.force_peak_N, 1.0) << what;
    EXPECT_EQ(r.significant_chain, r.significant_simbody) << what;
    EXPECT_LT(r.event_start_diff_s, kEventStartTol_s) << what;
    EXPECT_LT(r.event_peak_rel, kEventPeakTol) << what;
  }
}

// ---- Reference models, reference shakes, through the simulate tool.

/// The same simulate settings on the chain engine and on Simbody.
std::pair<tools::SimulateRun, tools::SimulateRun> run_both_engines(tools::SimulateOptions st) {
  st.engine = "chain";
  tools::SimulateRun c = tools::run_simulate(st);
  st.engine = "simbody";
  tools::SimulateRun s = tools::run_simulate(st);
  EXPECT_EQ(c.result.engine, "chain");
  EXPECT_EQ(s.result.engine, "simbody");
  return {std::move(c), std::move(s)};
}

void expect_reference_shake_agrees(const std::string& model, tools::ShakeKind shake) {
  tools::SimulateOptions st;
  st.model = model;
  st.shake = shake;
  st.duration_s = 2.0;  // settling (2 s) + 2 s of shaking: several chest and back impacts
  st.output_step_s = 0.001;
  const auto [c, s] = run_both_engines(st);
  const RunComparison r = compare_runs(c.model, c.result, s.result);
  print((model + (shake == tools::ShakeKind::kArc ? " arc" : " linear")).c_str(), r, c.result,
        s.result);
  // Settled on the chest identically (measured 1e-5°).
  EXPECT_LT(std::abs(c.result.settled_head_angle_rad - s.result.settled_head_angle_rad),
            0.01 * kDeg);
  expect_agree(r, model, true);
  // A real shake with impacts (the comparison is not of a head at rest).
  EXPECT_GT(s.result.peaks[PeakId::kAngularVelocity].value, 10.0);
  EXPECT_GE(r.significant_simbody, 5);
}

TEST(ChainVsSimbody, Infant4p5MonthsArcShake) {
  expect_reference_shake_agrees("infant-4.5mo", tools::ShakeKind::kArc);
}
TEST(ChainVsSimbody, Infant4p5MonthsLinearShake) {
  expect_reference_shake_agrees("infant-4.5mo", tools::ShakeKind::kLinear);
}
TEST(ChainVsSimbody, InfantNewbornArcShake) {
  expect_reference_shake_agrees("infant-newborn", tools::ShakeKind::kArc);
}
TEST(ChainVsSimbody, InfantNewbornLinearShake) {
  expect_reference_shake_agrees("infant-newborn", tools::ShakeKind::kLinear);
}
TEST(ChainVsSimbody, Infant12MonthsArcShake) {
  expect_reference_shake_agrees("infant-12mo", tools::ShakeKind::kArc);
}
TEST(ChainVsSimbody, Infant12MonthsLinearShake) {
  expect_reference_shake_agrees("infant-12mo", tools::ShakeKind::kLinear);
}

// ---- The lamb and phantom families under their shipped base motions (the synthetic
// recordings of examples/identify/, smoothed by the SPEC §5.1 spline as a measured base);
// every lamb under lamb1's recording (several chest and back impacts each).

void expect_measured_base_agrees(const std::string& model, const std::string& base_csv, bool contact,
                                 double accuracy = 1e-6) {
  tools::SimulateOptions st;
  st.solver.accuracy = accuracy;
  st.model = model;
  st.base_csv = std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/" + base_csv;
  st.duration_s = 3.0;
  st.output_step_s = 0.001;
  const auto [c, s] = run_both_engines(st);
  const RunComparison r = compare_runs(c.model, c.result, s.result);
  print((model + " measured base").c_str(), r, c.result, s.result);
  expect_agree(r, model, contact);
  EXPECT_GT(s.result.peaks[PeakId::kAngularVelocity].value, 1.0) << model << ": the head should move";
  if (contact) EXPECT_GE(r.significant_simbody, 2) << model;
}

// lamb2 and lamb6 (stiffer, more strongly damped necks) run at 1e-7: at 1e-6 their grids
// differ by 0.053° and 0.12° (peaks still ≤ 1e-3), which shrinks to 0.008° / 0.005° at 1e-7
// and 0.0008° / 0.003° at 1e-8 (measured): integration error around the impacts, not a
// model difference.
TEST(ChainVsSimbody, LambsUnderTheirBaseMotion) {
  for (const char* m : {"lamb1", "lamb5"}) expect_measured_base_agrees(m, "lamb1-base.csv", true);
  for (const char* m : {"lamb2", "lamb6"}) expect_measured_base_agrees(m, "lamb1-base.csv", true, 1e-7);
}
TEST(ChainVsSimbody, PhantomsUnderTheirBaseMotion) {
  expect_measured_base_agrees("phantom-200g", "phantom-200g-base.csv", false);
  expect_measured_base_agrees("phantom-400g", "phantom-400g-base.csv", false);
}

// ---- Randomised parameters and shakes.

TEST(ChainVsSimbody, RandomisedParameterSetsAndShakes) {
  std::mt19937_64 rng(0x5eed2024);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  const auto chain_engine = make_engine("chain"), simbody_engine = make_engine("simbody");
  const char* const scaled[] = {"k_flexion_lower",   "B_flexion_lower", "k_extension_lower",
                                "B_extension_lower", "k_flexion_C0C2",  "B_flexion_C0C2",
                                "k_extension_C0C2",  "B_extension_C0C2"};
  for (int draw = 0; draw < 6; ++draw) {
    Model m = io::load_model("infant-4.5mo");
    set_value(m, "damping", uniform(0.1, 0.3));
    for (const char* p : scaled) set_value(m, p, m.find_parameter(p)->value * uniform(0.8, 1.2));
    set_value(m, "head_mass", uniform(1.9, 2.7));
    set_value(m, "head_inertia", uniform(0.004, 0.010));
    set_value(m, "contact_stiffness", std::exp(uniform(std::log(2e6), std::log(80e6))));
    const bool contact_off = draw == 3;
    if (contact_off) m.pairs.clear();  // contact effectively off: the head folds through the chest
    validate(m, "randomised draw");
    shaker::ShakeSinusoids shake;
    shake.frequency_hz = uniform(1.5, 4.0);
    shake.amplitude_rad = {uniform(0, M_PI / 6), uniform(0, M_PI / 4), uniform(0, 5 * M_PI / 36)};
    for (double phase : {0.0, M_PI}) {
      shake.phase_rad = phase;
      const shaker::ShakerArmMotion motion(arm, shake);
      const Protocol p = Protocol::for_model(m, 1.5);
      SolverOptions o;
      const RunResult c = chain_engine->run(m, motion, p, o);
      const RunResult s = simbody_engine->run(m, motion, p, o);
      const RunComparison r = compare_runs(m, c, s);
      char what[160];
      std::snprintf(what, sizeof what, "draw %d%s f %.2f Hz A (%.2f %.2f %.2f) phase %.2f", draw,
                    contact_off ? " (no contact)" : "", shake.frequency_hz, shake.amplitude_rad[0],
                    shake.amplitude_rad[1], shake.amplitude_rad[2], phase);
      print(what, r, c, s);
      expect_agree(r, what, !contact_off);
      if (contact_off) {
        EXPECT_EQ(c.peaks[PeakId::kContactForce].value, 0.0) << what;
        EXPECT_EQ(s.peaks[PeakId::kContactForce].value, 0.0) << what;
      }
    }
  }
}

}  // namespace
}  // namespace ahtsim
