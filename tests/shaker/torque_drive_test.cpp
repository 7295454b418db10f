// The torque-driven shaker coupled to the infant on Simbody (SPEC §14.1):
//  (a) SPEC §14.1's limit: the joint torques that the existing inverse dynamics (SPEC §5.3,
//      neck-load variant, impacts included) computes for a prescribed shake, fed back as a
//      knot spline, reproduce that shake's head peaks;
//  (b) the static solve: τ^static equals the neck-load inverse dynamics of the settled,
//      still infant (a second, closed-form computation) and holds the base still;
//  (c) the arm alone carrying a rigid load: the work of the joint torques equals the change
//      of kinetic plus potential energy computed by hand from the recorded angles and rates;
//  (d) bad torque profiles are refused, naming file, field and value.
#include "ahtsim/shaker/torque_drive.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/embedded_files.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/arm_motion.h"
#include "ahtsim/tools/simulate_tool.h"
#include "io/temp_file.h"

namespace ahtsim::shaker {
namespace {

constexpr double kG = 9.80665;

const std::vector<double>& column(const TimeSeries& s, const std::string& name) {
  const int i = s.find(name);
  if (i < 0) throw std::runtime_error("no column " + name);
  return s.columns[i].values;
}

ArmTorqueProfile zero_profile() { return ArmTorqueProfile{}; }

// ---------------------------------------------------------------------------------------
// (b) Static solve on the 4.5-month infant: the arm is held while the infant settles (the
// head falls onto the chest), τ^static is read from the held pins, the pins are released
// with no other torque, and the base must stay where it was.
TEST(TorqueDrive, StaticTorqueEqualsInverseDynamicsOfTheSettledInfantAndHoldsTheBase) {
  const Model model = io::load_model("infant-4.5mo");
  const ShakerArm arm = io::load_shaker("adult-male-50th");
  Protocol p = Protocol::for_model(model, 1.0);
  SolverOptions o;
  o.accuracy = 1e-8;
  const ArmDrive drive = make_arm_drive(arm, zero_profile(), 1.0);
  const RunResult r = SimbodyEngine().run_arm_driven(model, drive, p, o);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(r.arm_drive);
  // Second computation: the prescribed run with the base still at the neutral pose (the same
  // settled infant) and the arm's Newton–Euler inverse dynamics with the neck's load (per arm).
  const ShakeSinusoids still{2.0, {0, 0, 0}, 0.0};
  const RunResult pr = SimbodyEngine().run(model, ShakerArmMotion(arm, still), p, o);
  ASSERT_TRUE(pr.ok) << pr.failure;
  const std::vector<BaseLoadSample> samples = base_load_samples(pr.series);
  const ArmTorqueProfile id = inverse_dynamics_profile(arm, still, base_rigid_load(model), samples);
  for (int j = 0; j < 3; ++j) {
    std::cout << fmt::format("joint {}: static solve {:.5f} N·m, inverse dynamics {:.5f} N·m (per arm)\n", j,
                             r.arm_drive->static_torque_Nm[j], id.joints[j].knot_torque_Nm[0]);
    EXPECT_NEAR(r.arm_drive->static_torque_Nm[j], id.joints[j].knot_torque_Nm[0],
                1e-4 * std::abs(id.joints[j].knot_torque_Nm[0]) + 1e-5);
  }
  // The settled infant pulls the shoulder forward: a positive (flexion) holding torque of
  // the order of (arm + half the infant) × g × lever arm ≈ 20–40 N·m.
  EXPECT_GT(r.arm_drive->static_torque_Nm[0], 20.0);
  EXPECT_LT(r.arm_drive->static_torque_Nm[0], 40.0);
  // While settling the arm is held, so the base is exactly still. Released with τ^static
  // only, the base stays within a fraction of a millimetre for half a second: not exactly
  // still, because the arm held by constant torques is unstable (the infant above the wrist,
  // the raised forearm above the elbow) and the settled infant is not perfectly at rest, so
  // the drift grows (measured: 0.02 mm at 0.1 s, 0.35 mm at 0.5 s, 2 mm at 1 s). A shoulder
  // torque 1 % off τ^static moves it several times as far in that time.
  auto drift_over = [](const RunResult& run, double until_s) {
    const auto &x = column(run.series, "base_x"), &y = column(run.series, "base_y");
    double d = 0.0;
    for (size_t k = 0; k < x.size() && run.series.time_s[k] <= until_s; ++k) d = std::max(d, std::hypot(x[k] - x[0], y[k] - y[0]));
    return d;
  };
  const double drift = drift_over(r, 0.5);
  ArmTorqueProfile off;
  off.joints[0].knot_time_s = {0.0, 1.0};
  off.joints[0].knot_torque_Nm = {0.01 * r.arm_drive->static_torque_Nm[0], 0.01 * r.arm_drive->static_torque_Nm[0]};
  const RunResult ro = SimbodyEngine().run_arm_driven(model, make_arm_drive(arm, off, 1.0), p, o);
  ASSERT_TRUE(ro.ok) << ro.failure;
  const double drift_off = drift_over(ro, 0.5);
  std::cout << fmt::format("base drift over 0.5 s after release: {:.3e} m; with the shoulder 1 % off τ^static {:.3e} m\n",
                           drift, drift_off);
  EXPECT_LT(drift, 5e-4);
  EXPECT_GT(drift_off, 3 * drift);
  for (int j = 0; j < 3; ++j) EXPECT_FALSE(r.arm_drive->limit_bound[j]);
}

// ---------------------------------------------------------------------------------------
// (c) The arm carrying a rigid "infant" (one body, no neck, no contact, no damping; the
// ranges of motion not reached): work of the torques = Δ(kinetic + potential energy), both
// computed here from the recorded arm angles, rates and torques with shaker/arm.h's
// kinematics, not by the engine.
TEST(TorqueDrive, WorkOfTheJointTorquesEqualsTheChangeOfEnergy) {
  Model m;
  m.name = "rigid-torso";
  m.base_body = "torso";
  m.head_body = "torso";
  const double mass = 5.2, izz = 0.05, cx = 0.02, cy = -0.10;
  m.bodies.push_back({"torso", mass, {cx, cy, 0}, {izz, izz, izz, 0, 0, 0}});
  validate(m, "test model");
  const ShakerArm arm = io::load_shaker("adult-male-50th");
  ArmTorqueProfile prof;
  prof.ramp_s = 0.3;
  prof.joints[0].harmonics = {{2.0, 8.0, 0.0}, {4.0, 2.0, 1.0}};
  prof.joints[1].harmonics = {{2.0, 4.0, 0.5}};
  prof.joints[2].harmonics = {{3.0, 0.5, 0.0}};
  ArmDrive drive = make_arm_drive(arm, prof, 1.0);
  // The ranges of motion (damped limit forces) moved out of reach: the balance is that of
  // the torques alone.
  for (ArmRange& rg : drive.ranges) rg.lower_rad = -10.0, rg.upper_rad = 10.0;
  Protocol p = Protocol::for_model(m, 2.0);
  p.output_step_s = 1e-4;
  SolverOptions o;
  o.accuracy = 1e-9;
  const RunResult r = SimbodyEngine().run_arm_driven(m, drive, p, o);
  ASSERT_TRUE(r.ok) << r.failure;
  const char* names[3] = {"shoulder", "elbow", "wrist"};
  std::array<const std::vector<double>*, 3> q, u, tau;
  for (int j = 0; j < 3; ++j) {
    q[j] = &column(r.series, std::string("arm_") + names[j] + "_angle");
    u[j] = &column(r.series, std::string("arm_") + names[j] + "_rate");
    tau[j] = &column(r.series, std::string("arm_") + names[j] + "_torque");
  }
  const RigidLoad load{mass, cx, cy, izz};
  auto energy = [&](size_t k) {
    ArmAngles a{};
    for (int j = 0; j < 3; ++j) a.angle_rad[j] = (*q[j])[k], a.rate_rad_per_s[j] = (*u[j])[k], a.acceleration_rad_per_s2[j] = 0;
    double e = 0.0, w = 0.0;
    for (int i = 0; i < 3; ++i) {
      w += a.rate_rad_per_s[i];  // cumulative segment rate Θ̇_i
      const PlanarPoint c = segment_com(arm, a, i);
      const double mi = 2 * arm.segments[i].mass_kg, ii = 2 * arm.segments[i].inertia_zz_kgm2;  // both arms
      e += 0.5 * mi * (c.velocity_mps[0] * c.velocity_mps[0] + c.velocity_mps[1] * c.velocity_mps[1]) +
           0.5 * ii * w * w + mi * kG * c.position_m[1];
    }
    const PlanarPoint c = rigid_load_com(arm, a, load);
    e += 0.5 * mass * (c.velocity_mps[0] * c.velocity_mps[0] + c.velocity_mps[1] * c.velocity_mps[1]) + 0.5 * izz * w * w +
         mass * kG * c.position_m[1];
    return e;
  };
  double work = 0.0, worst = 0.0, scale = 0.0;
  const double e0 = energy(0);
  for (size_t k = 1; k < r.series.rows(); ++k) {
    const double dt = r.series.time_s[k] - r.series.time_s[k - 1];
    for (int j = 0; j < 3; ++j)  // both arms: the modelled arm's torque is twice the per-arm one
      work += 0.5 * dt * 2 * ((*tau[j])[k] * (*u[j])[k] + (*tau[j])[k - 1] * (*u[j])[k - 1]);
    worst = std::max(worst, std::abs(energy(k) - e0 - work));
    scale = std::max(scale, std::abs(work));
  }
  std::cout << fmt::format("largest |ΔE − W| {:.3e} J of max |W| {:.3f} J\n", worst, scale);
  EXPECT_GT(scale, 1.0);  // the torques did real work
  EXPECT_LT(worst, 1e-4 * scale);
  // The arm moved.
  double swing = 0.0;
  for (double v : *q[0]) swing = std::max(swing, std::abs(v - arm.neutral_pose_rad[0]));
  EXPECT_GT(swing, 0.05);
}

// ---------------------------------------------------------------------------------------
// The limits clamp: a shoulder harmonic beyond the flexion limit (80 N·m per arm, thesis
// Table 6.7) is cut at the limit, and the run says when it first bound: with τ^static + A
// sin(2π f t) and no ramp, at t* = asin((80 − τ^static) / A) / (2π f).
Model rigid_torso() {
  Model m;
  m.name = "rigid-torso";
  m.base_body = "torso";
  m.head_body = "torso";
  m.bodies.push_back({"torso", 5.2, {0.02, -0.10, 0}, {0.05, 0.05, 0.05, 0, 0, 0}});
  validate(m, "test model");
  return m;
}

TEST(TorqueDrive, LimitsClampTheTorqueAndTheRunSaysWhenTheyFirstBound) {
  const Model m = rigid_torso();
  const ShakerArm arm = io::load_shaker("adult-male-50th");
  ArmTorqueProfile prof;
  prof.joints[0].harmonics = {{2.0, 100.0, 0.0}};
  Protocol p = Protocol::for_model(m, 0.2);
  p.output_step_s = 1e-4;
  const RunResult r = SimbodyEngine().run_arm_driven(m, make_arm_drive(arm, prof, 1.0), p, SolverOptions{});
  ASSERT_TRUE(r.ok) << r.failure;
  const ArmDriveOutcome& a = *r.arm_drive;
  ASSERT_TRUE(a.limit_bound[0]);
  EXPECT_FALSE(a.limit_bound[1]);
  EXPECT_FALSE(a.limit_bound[2]);
  const double expected = std::asin((80.0 - a.static_torque_Nm[0]) / 100.0) / (2 * M_PI * 2.0);
  std::cout << fmt::format("static {:.3f} N·m; first bound at {:.5f} s, closed form {:.5f} s\n", a.static_torque_Nm[0],
                           a.first_bound_time_s[0], expected);
  EXPECT_NEAR(a.first_bound_time_s[0], expected, 2e-4);  // the output grid bounds the steps
  EXPECT_NEAR(a.peak_positive_Nm[0], 80.0, 1e-9);
  const auto& tau = column(r.series, "arm_shoulder_torque");
  EXPECT_LE(*std::max_element(tau.begin(), tau.end()), 80.0 + 1e-9);
  // Strength 2 doubles the limit: the same profile no longer binds.
  const RunResult r2 = SimbodyEngine().run_arm_driven(m, make_arm_drive(arm, prof, 2.0), p, SolverOptions{});
  ASSERT_TRUE(r2.ok) << r2.failure;
  EXPECT_FALSE(r2.arm_drive->limit_bound[0]);
}

// ---------------------------------------------------------------------------------------
// (a) SPEC §14.1's limit on the 4.5-month infant and the arc reference shake: the torques of
// the prescribed shake by inverse dynamics (neck-load variant, impacts included), sampled at
// 0.1 ms and fed back as a knot spline with the shake's initial rates, reproduce the head's
// peak |ω| and |α| within 1 % (measured: 0.0001 % and 0.0003 %). The attachment is rigid in
// both systems (the torso welded at the grip), so the rigid-attachment assumption costs
// nothing here; what remains is the spline's interpolation of the torques and the
// integrator's error, which the open-loop arm amplifies: driven by torques alone the arm is
// unstable (the settled infant sits above the wrist, the raised forearm above the elbow).
// Measured: the arm angles follow the prescribed ones within 2.5e-6 rad over the first
// second and within 8.6e-3 rad (the wrist) by 5 s; the peaks fall in the first second.
TEST(TorqueDrive, InverseDynamicsTorquesReproduceThePrescribedShake) {
  const Model model = io::load_model("infant-4.5mo");
  const ShakerArm arm = io::load_shaker("adult-male-50th");
  const double duration = 5.0;
  Protocol p = Protocol::for_model(model, duration);
  p.output_step_s = 1e-4;
  SolverOptions o;
  o.accuracy = 1e-8;
  const RunResult pr = SimbodyEngine().run(model, ShakerArmMotion(arm, arm.arc_shake), p, o);
  ASSERT_TRUE(pr.ok) << pr.failure;
  const ArmTorqueProfile prof =
      inverse_dynamics_profile(arm, arm.arc_shake, base_rigid_load(model), base_load_samples(pr.series));
  // The reference shake is beyond a real shaker's strength (its head impacts need wrist
  // torques far above Table 6.7's); the limits must not clamp the torques being checked.
  for (int j = 0; j < 3; ++j) {
    const auto& v = prof.joints[j].knot_torque_Nm;
    std::cout << fmt::format("joint {}: inverse-dynamics torque {:.1f} … {:.1f} N·m per arm\n", j,
                             *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
  }
  const ArmDrive drive = make_arm_drive(arm, prof, 1e3);
  const RunResult tr = SimbodyEngine().run_arm_driven(model, drive, p, o);
  ASSERT_TRUE(tr.ok) << tr.failure;
  for (int j = 0; j < 3; ++j) EXPECT_FALSE(tr.arm_drive->limit_bound[j]) << j << " at " << tr.arm_drive->first_bound_time_s[j];
  for (PeakId id : {PeakId::kAngularVelocity, PeakId::kAngularAcceleration}) {
    const double a = pr.peaks[id].value, b = tr.peaks[id].value;
    std::cout << fmt::format("{}: prescribed {:.4f} at {:.4f} s, torque-driven {:.4f} at {:.4f} s, {:+.4f} %\n",
                             peak_quantities()[static_cast<int>(id)].name, a, pr.peaks[id].time_s, b, tr.peaks[id].time_s,
                             100 * (b - a) / a);
    EXPECT_NEAR(b, a, 0.01 * a);
  }
  // The arm follows the prescribed angles.
  const char* names[3] = {"shoulder", "elbow", "wrist"};
  for (int j = 0; j < 3; ++j) {
    const auto& q = column(tr.series, std::string("arm_") + names[j] + "_angle");
    double worst = 0.0;
    for (size_t k = 0; k < q.size(); ++k)
      worst = std::max(worst, std::abs(q[k] - arm_angles(arm, arm.arc_shake, tr.series.time_s[k]).angle_rad[j]));
    std::cout << fmt::format("{}: largest angle difference {:.3e} rad over {} s\n", names[j], worst, duration);
    for (double t : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0}) {
      const size_t k = static_cast<size_t>(std::lround(t / p.output_step_s));
      std::cout << fmt::format("    t = {} s: {:+.3e} rad\n", t, q[k] - arm_angles(arm, arm.arc_shake, tr.series.time_s[k]).angle_rad[j]);
    }
    EXPECT_LT(worst, 0.02);
  }
}

// ---------------------------------------------------------------------------------------
// (d) Bad torque profiles: refused while parsing, with file, line, field and value.
std::string shaker_text(const std::string& drive) {
  return "format = \"ahtsim-shaker/1\"\nname = \"t\"\narm = \"adult-male-50th\"\n[torque_drive]\n" + drive;
}

void expect_refused(const std::string& drive, const std::vector<std::string>& parts) {
  try {
    io::parse_shaker(shaker_text(drive), "bad.toml");
    ADD_FAILURE() << "accepted:\n" << drive;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.toml:"), std::string::npos) << what;
    for (const auto& s : parts) EXPECT_NE(what.find(s), std::string::npos) << "'" << s << "' not in: " << what;
  }
}

TEST(TorqueDrive, BadProfilesAreRefusedNamingFieldAndValue) {
  expect_refused("[torque_drive.shoulder]\nharmonics = [{ frequency_hz = -2.0, amplitude_Nm = 1.0, phase_rad = 0.0 }]\n",
                 {"frequency_hz", "-2", "positive"});
  expect_refused("[torque_drive.shoulder]\nharmonics = [{ frequency_hz = 2.0, amplitude_Nm = nan, phase_rad = 0.0 }]\n",
                 {"amplitude_Nm", "nan", "finite"});
  expect_refused("[torque_drive.shoulder]\nharmonics = [{ frequency_hz = 2.0, amplitude_Nm = -1.0, phase_rad = 0.0 }]\n",
                 {"amplitude_Nm", "-1", "negative"});
  expect_refused("[torque_drive.shoulder]\nharmonics = [{ frequency_hz = 2.0, amplitude_Nm = 1.0 }]\n", {"phase_rad", "required"});
  expect_refused("[torque_drive.shoulder]\nharmonics = [{ frequency_hz = 2.0, amplitude_Nm = 1.0, phase_rad = 0.0, gain = 2 }]\n",
                 {"gain"});
  expect_refused("[torque_drive.elbow]\nknots_time_s = [0.0, 1.0, 1.0]\nknots_Nm = [0.0, 1.0, 2.0]\n",
                 {"torque_drive.elbow.knots_time_s", "[2] = 1", "increase"});
  expect_refused("[torque_drive.elbow]\nknots_time_s = [0.0, 1.0]\nknots_Nm = [0.0, 1.0, 2.0]\n",
                 {"knots_Nm", "3 values", "2"});
  expect_refused("[torque_drive.elbow]\nknots_time_s = [0.5, 1.0]\nknots_Nm = [0.0, 1.0]\n", {"knots_time_s", "0.5", "t = 0"});
  expect_refused("[torque_drive.wrist]\nknots_time_s = [0.0, 1.0]\nknots_Nm = [0.0, 1.0]\n"
                 "harmonics = [{ frequency_hz = 2.0, amplitude_Nm = 1.0, phase_rad = 0.0 }]\n",
                 {"harmonics", "exclude"});
  expect_refused("ramp_s = -1\n[torque_drive.wrist]\nknots_time_s = [0.0, 1.0]\nknots_Nm = [0.0, 1.0]\n", {"ramp_s", "-1"});
  expect_refused("ramp_s = 1\n", {"torque_drive.shoulder", "at least one joint"});
  expect_refused("[torque_drive.knee]\nharmonics = []\n[torque_drive.wrist]\nknots_time_s = [0.0, 1.0]\nknots_Nm = [0.0, 1.0]\n",
                 {"knee"});
  expect_refused("initial_rates_rad_per_s = [1, 2]\n[torque_drive.wrist]\nknots_time_s = [0.0, 1.0]\nknots_Nm = [0.0, 1.0]\n",
                 {"initial_rates_rad_per_s", "three"});
  // The arm comes from `arm`: its tables may not be repeated, and it must exist.
  try {
    io::parse_shaker("format = \"ahtsim-shaker/1\"\nname = \"t\"\narm = \"no-such-arm\"\n", "bad.toml");
    ADD_FAILURE();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.toml:3: arm"), std::string::npos) << what;
    EXPECT_NE(what.find("no-such-arm"), std::string::npos) << what;
    EXPECT_EQ(what.find("--shaker"), std::string::npos) << what;
  }
  try {
    io::parse_shaker("format = \"ahtsim-shaker/1\"\nname = \"t\"\narm = \"adult-male-50th\"\n[hand]\nlength_m = 0.1\n", "bad.toml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hand"), std::string::npos) << e.what();
  }
}

TEST(TorqueDrive, RangesOfMotionAreRefusedWhenIllFormed) {
  const std::string arm_text = io::read_shipped_or_file("shakers", "adult-male-50th", "--shaker").text;
  std::string bad = arm_text;
  const std::string from = "elbow = { lower_rad = 0.0, upper_rad = 2.6179938779914944";
  const size_t at = bad.find(from);
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, from.size(), "elbow = { lower_rad = 3.0, upper_rad = 2.6179938779914944");
  try {
    io::parse_shaker(bad, "arm.toml");
    ADD_FAILURE();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("range_of_motion.elbow.upper_rad"), std::string::npos) << what;
    EXPECT_NE(what.find("lower_rad = 3"), std::string::npos) << what;
  }
}

// The simulate tool: a spline shorter than the run is refused before any work; --engine
// picks the engine of the coupled system (auto: Simbody); the shipped example runs and says
// whether a limit bound.
TEST(TorqueDrive, SimulateRefusesASplineShorterThanTheRunAndRunsOnEitherEngine) {
  ahtsim_test::TempFile f("short.toml", shaker_text("[torque_drive.wrist]\nknots_time_s = [0.0, 1.0]\nknots_Nm = [0.0, 1.0]\n"));
  tools::SimulateOptions st;
  st.shaker = f.path();
  try {
    tools::run_simulate(st);
    ADD_FAILURE();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("torque_drive.wrist.knots_time_s ends at 1 s"), std::string::npos) << what;
    EXPECT_NE(what.find("--duration 1"), std::string::npos) << what;
  }
  st.duration_s = 1.0;
  for (const char* engine : {"auto", "chain", "simbody"}) {
    st.engine = engine;
    const tools::SimulateRun run = tools::run_simulate(st);
    ASSERT_TRUE(run.result.ok) << run.result.failure;
    EXPECT_EQ(run.result.engine, std::string(engine) == "chain" ? "chain" : "simbody") << engine;
    ASSERT_TRUE(run.result.arm_drive) << engine;
  }
  st.engine = "chain";
  st.solver.integrator = IntegratorKind::kRungeKuttaMerson;
  EXPECT_THROW(tools::run_simulate(st), Error);  // the chain engine's integrator is CVODE's BDF
}

TEST(TorqueDrive, ShippedExampleRunsAndReportsTheArm) {
  tools::SimulateOptions st;
  st.shaker = std::string(AHTSIM_SOURCE_DIR) + "/examples/shakers/torque-harmonic-4.5mo.toml";
  const tools::SimulateRun run = tools::run_simulate(st);
  ASSERT_TRUE(run.result.ok) << run.result.failure;
  ASSERT_TRUE(run.result.arm_drive);
  const std::string json = tools::format_summary_json(run);
  EXPECT_NE(json.find("\"torque_drive\""), std::string::npos);
  EXPECT_NE(json.find("\"any_limit_bound\""), std::string::npos);
  EXPECT_GE(run.result.series.find("arm_elbow_torque"), 0);
  std::cout << fmt::format("example: peak |ω| {:.3f} rad/s at {:.4f} s, peak |α| {:.1f} rad/s² at {:.4f} s, {:.2f} s wall\n",
                           run.result.peaks[PeakId::kAngularVelocity].value, run.result.peaks[PeakId::kAngularVelocity].time_s,
                           run.result.peaks[PeakId::kAngularAcceleration].value,
                           run.result.peaks[PeakId::kAngularAcceleration].time_s, run.result.stats.wall_time_s);
  for (int j = 0; j < 3; ++j)
    std::cout << fmt::format("  joint {}: static {:.2f}, +{:.2f} / -{:.2f} N·m per arm, bound {}\n", j,
                             run.result.arm_drive->static_torque_Nm[j], run.result.arm_drive->peak_positive_Nm[j],
                             run.result.arm_drive->peak_negative_Nm[j], run.result.arm_drive->limit_bound[j]);
}

}  // namespace
}  // namespace ahtsim::shaker
