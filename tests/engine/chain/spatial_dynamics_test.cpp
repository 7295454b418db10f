// The spatial chain engine's equations of motion (engine/chain/spatial_dynamics.h) against
// independent truth:
//   * Simbody (the reference engine) at random states (q, q̇, base kinematics) of 3-D necks
//     built from the shipped infants (tests/engine/spatial_test_model.h: Z-X-Y rotations
//     at every joint, an axial stretch at every second one, asymmetric inertias, COMs off the
//     sagittal plane), in and out of head contact: the accelerations q̈ of every coordinate;
//   * the planar chain engine (itself checked against Simbody) on the shipped planar models,
//     which the spatial engine takes as chains of z pins;
//   * a half-space on a moving body, friction and rotated joint frames, on a branched tree
//     with fixed-axis joints (translations then X-Y-Z rotations);
//   * energy conservation of the undamped, contact-free 3-D neck integrated by CVODE (total
//     energy constant to the integrator's tolerance, and converging as it tightens);
//   * which models the spatial engine takes, and how the engines are chosen.
#include "ahtsim/engine/chain/spatial_dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ahtsim/engine/chain/chain_dynamics.h"
#include "ahtsim/engine/chain/chain_model.h"
#include "ahtsim/engine/chain/cvode_solver.h"
#include "ahtsim/engine/chain/spatial_model.h"
#include "ahtsim/engine/engine.h"
#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/error.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "engine/spatial_test_model.h"
#include "engine/chain/constant_base_kinematics.h"
#include "engine/test_models.h"

namespace ahtsim {
namespace {

using chain::SpatialModel;
using chain::SpatialWorkspace;

const char* const kShippedModels[] = {"infant-4.5mo", "infant-newborn", "infant-12mo"};

using testing::ConstantBaseKinematics;

BaseKinematics random_base(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BaseKinematics k;
  k.position = {0.2 * u(rng), 0.2 * u(rng), 0.5 * u(rng)};          // m, m, rad
  k.velocity = {1.0 * u(rng), 1.0 * u(rng), 5.0 * u(rng)};          // m/s, m/s, rad/s
  k.acceleration = {30.0 * u(rng), 30.0 * u(rng), 100.0 * u(rng)};  // m/s², rad/s² (shake-like)
  return k;
}

/// A base that leaves the sagittal plane too (an off-axis shake, a 6-DOF torso): lateral
/// translation and the roll and twist angles (motion/base_motion.h), with their rates and
/// accelerations, the twist kept well away from the X-Y-Z sequence's singularity at ±π/2.
BaseKinematics random_spatial_base(std::mt19937_64& rng) {
  BaseKinematics k = random_base(rng);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  k.out_of_plane_position = {0.1 * u(rng), 0.5 * u(rng), 0.5 * u(rng)};          // m, rad, rad
  k.out_of_plane_velocity = {1.0 * u(rng), 5.0 * u(rng), 5.0 * u(rng)};          // m/s, rad/s, rad/s
  k.out_of_plane_acceleration = {30.0 * u(rng), 100.0 * u(rng), 100.0 * u(rng)};  // m/s², rad/s²
  return k;
}

/// Per model coordinate (model order): its joint and index within the joint.
std::vector<std::pair<int, int>> coordinate_places(const Model& m) {
  std::vector<std::pair<int, int>> places;
  for (size_t ji = 0; ji < m.joints.size(); ++ji)
    for (size_t i = 0; i < m.joints[ji].coordinates.size(); ++i) places.emplace_back(static_cast<int>(ji), static_cast<int>(i));
  return places;
}

/// Simbody's u̇ for chain-ordered (q, q̇) under base kinematics k, in chain order.
Eigen::VectorXd simbody_accelerations(const Model& m, const SpatialModel& c, SimbodySystem& sys, ConstantBaseKinematics& base,
                                      const BaseKinematics& k, const std::vector<double>& q, const std::vector<double>& qd) {
  base.set(k);
  sys.phase->shaking = true;  // the Motion follows base.at(t) = k
  SimTK::State s = sys.make_state(m, 0.25);
  const auto places = coordinate_places(m);
  for (int a = 0; a < c.dof; ++a) {
    const auto [ji, i] = places[c.model_coordinate[a]];
    sys.joint_mobods[ji].setOneQ(s, i, q[a]);
    sys.joint_mobods[ji].setOneU(s, i, qd[a]);
  }
  sys.system.realize(s, SimTK::Stage::Time);
  sys.system.prescribe(s);
  sys.system.realize(s, SimTK::Stage::Acceleration);
  Eigen::VectorXd udot(c.dof);
  for (int a = 0; a < c.dof; ++a) {
    const auto [ji, i] = places[c.model_coordinate[a]];
    udot[a] = s.getUDot()[sys.joint_mobods[ji].getFirstUIndex(s) + i];
  }
  return udot;
}

double max_abs(const Eigen::Ref<const Eigen::VectorXd>& a) { return a.cwiseAbs().maxCoeff(); }

/// The 4.5-month infant's 3-D test neck with stretch and asymmetric inertias.
Model stretch_neck() {
  testing::SpatialNeckOptions o;
  o.stretch = true, o.asymmetric = true;
  return testing::spatial_neck(io::load_model("infant-4.5mo"), o);
}

/// Random (q, q̇): angles within ±0.3 rad and rates within ±5 rad/s; stretches within
/// ±3 mm and ±0.1 m/s.
void random_state(const Model& m, const SpatialModel& c, std::mt19937_64& rng, std::vector<double>& q, std::vector<double>& qd) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(c.dof), qd.resize(c.dof);
  for (int a = 0; a < c.dof; ++a) {
    const bool rotation = c.axis[a].rotation;
    q[a] = (rotation ? 0.3 : 0.003) * u(rng);
    qd[a] = (rotation ? 5.0 : 0.1) * u(rng);
  }
  (void)m;
}

// Both engines evaluate the same physics in double precision; q̈ goes through the
// articulated inertias of light vertebrae under a heavy head (condition ~1e6), so rounding
// reaches ~1e-12 relative. 1e-9 is far above that and far below any modelling error (a wrong
// axis order, lever arm or velocity-product term gives ≥ 1e-3; see the error-detection test).
constexpr double kRelTol = 1e-9;

// A random joint angle of the flexed pose in which the head sphere lies inside the chest
// sphere: ~7° of flexion per joint (the flexion axis), little about the other axes.
double head_on_chest_angle(const SpatialModel& c, int axis, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return c.axis[axis].principal == 2 ? -0.125 + 0.005 * u(rng) : 0.03 * u(rng);
}

// A random state in that pose, with joint rates up to 2 rad/s (per axis: its angle, then its rate).
void head_on_chest_state(const SpatialModel& c, std::mt19937_64& rng, std::vector<double>& q, std::vector<double>& qd) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.assign(c.dof, 0.0), qd.assign(c.dof, 0.0);
  for (int a = 0; a < c.dof; ++a) {
    q[a] = head_on_chest_angle(c, a, rng);
    qd[a] = 2.0 * u(rng);
  }
}

// q̈ at one state against Simbody's (relative to its largest element, checked below kRelTol):
// the relative difference; `contacts` counts the states with the head in contact.
double compare_with_simbody(const Model& m, const SpatialModel& c, SimbodySystem& sys, ConstantBaseKinematics& base,
                            const BaseKinematics& k, const std::vector<double>& q, const std::vector<double>& qd,
                            SpatialWorkspace& w, int& contacts, const std::string& label) {
  const Eigen::VectorXd ref = simbody_accelerations(m, c, sys, base, k, q, qd);
  compute_spatial_forward_dynamics(c, chain::spatial_base_state(k), q.data(), qd.data(), w);
  const double rel = max_abs(w.qdd - ref) / max_abs(ref);
  EXPECT_LT(rel, kRelTol) << label;
  contacts += w.contact_force_N[0] > 0 || w.contact_force_N[1] > 0;
  return rel;
}

struct Worst {
  double rel = 0;
  int in_contact = 0;
};

/// `spatial_base`: every trial's base leaves the sagittal plane (random_spatial_base), which
/// Simbody moves by a prescribed Bushing.
Worst compare_random_states(const Model& m, int trials, uint64_t seed, const char* what, bool spatial_base = false) {
  const SpatialModel c = chain::compile_spatial(m);
  ConstantBaseKinematics base({}, spatial_base);
  SimbodySystem sys(m, base);
  SpatialWorkspace w(c.dof);
  std::mt19937_64 rng(seed);
  Worst worst;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> q, qd;
    random_state(m, c, rng, q, qd);
    const BaseKinematics k = spatial_base ? random_spatial_base(rng) : trial % 2 ? random_base(rng) : FixedBaseMotion().at(0.0);
    const Eigen::VectorXd ref = simbody_accelerations(m, c, sys, base, k, q, qd);
    compute_spatial_forward_dynamics(c, chain::spatial_base_state(k), q.data(), qd.data(), w);
    const Eigen::VectorXd qdd = w.qdd;
    const double rel = max_abs(qdd - ref) / max_abs(ref);
    EXPECT_LT(rel, kRelTol) << what << " trial " << trial;
    worst.rel = std::max(worst.rel, rel);
    for (int i = 0; i < c.pairs; ++i) worst.in_contact += w.contact_force_N[i] > 0;
  }
  std::printf("[ %s ] %d random states, %d coordinates: worst rel. error of qdd %.2e (%d pair contacts)\n", what, trials, c.dof,
              worst.rel, worst.in_contact);
  return worst;
}

TEST(SpatialDynamics, ThreeDimensionalNeckAccelerationsMatchSimbodyAtRandomStates) {
  uint64_t seed = 20261221;
  for (const char* name : kShippedModels) {
    testing::SpatialNeckOptions o;
    o.stretch = true, o.asymmetric = true;
    const Model m = testing::spatial_neck(io::load_model(name), o);
    const SpatialModel c = chain::compile_spatial(m);
    ASSERT_EQ(c.dof, 8 * 3 + 4) << name;  // Z-X-Y at 8 joints, a stretch at 4
    compare_random_states(m, 30, seed++, (std::string(name) + " 3-D neck with stretch").c_str());
  }
}

TEST(SpatialDynamics, ThreeDimensionalNeckMatchesSimbodyInHeadContact) {
  // Flexed far enough that the head sphere is inside the chest sphere in every trial:
  // the contact force and its lever arms in 3-D.
  testing::SpatialNeckOptions o;
  o.asymmetric = true;
  const Model m = testing::spatial_neck(io::load_model("infant-4.5mo"), o);
  const SpatialModel c = chain::compile_spatial(m);
  ConstantBaseKinematics base({});
  SimbodySystem sys(m, base);
  SpatialWorkspace w(c.dof);
  std::mt19937_64 rng(7);
  int contacts = 0;
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q, qd;
    head_on_chest_state(c, rng, q, qd);
    const BaseKinematics k = random_base(rng);
    worst = std::max(worst, compare_with_simbody(m, c, sys, base, k, q, qd, w, contacts, "trial " + std::to_string(trial)));
  }
  std::printf("[ 4.5mo 3-D neck in contact ] worst rel. error of qdd %.2e, %d/20 states in contact\n", worst, contacts);
  EXPECT_GE(contacts, 15);
}

// A spatial base (SPEC §5.1: x, y, z in ground, then body-fixed X-Y-Z angles roll, twist,
// pitch) as Simbody's prescribed Bushing moves it: q̈ of every coordinate at random states
// and random base poses, rates and accelerations in all six directions, on the 3-D necks,
// the shipped 3-D models, a planar model and the head on the chest. The comparison sees the
// out-of-plane terms: flattening the base (out-of-plane part zeroed) moves q̈ by far more
// than the tolerance.
TEST(SpatialDynamics, SpatialBaseAccelerationsMatchSimbodysBushingAtRandomStates) {
  uint64_t seed = 20261222;
  testing::SpatialNeckOptions o;
  o.stretch = true, o.asymmetric = true;
  for (const char* name : kShippedModels) {
    compare_random_states(testing::spatial_neck(io::load_model(name), o), 20, seed++,
                          (std::string(name) + " 3-D neck with stretch, spatial base").c_str(), true);
    const std::string three_d = std::string(name) + "-3d";
    compare_random_states(io::load_model(three_d), 20, seed++, (three_d + ", spatial base").c_str(), true);
  }
  compare_random_states(io::load_model("infant-4.5mo"), 20, seed++, "infant-4.5mo planar, spatial base", true);
  // In head contact (the flexed pose of ThreeDimensionalNeckMatchesSimbodyInHeadContact).
  const Model m = io::load_model("infant-4.5mo-3d");
  const SpatialModel c = chain::compile_spatial(m);
  ConstantBaseKinematics base({}, true);
  SimbodySystem sys(m, base);
  SpatialWorkspace w(c.dof), flat(c.dof);
  std::mt19937_64 rng(11);
  int contacts = 0;
  double worst = 0, least_flattening = 1e300;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q, qd;
    head_on_chest_state(c, rng, q, qd);
    const BaseKinematics k = random_spatial_base(rng);
    worst = std::max(worst, compare_with_simbody(m, c, sys, base, k, q, qd, w, contacts, "contact trial " + std::to_string(trial)));
    BaseKinematics flattened = k;
    flattened.out_of_plane_position = flattened.out_of_plane_velocity = flattened.out_of_plane_acceleration = {};
    compute_spatial_forward_dynamics(c, chain::spatial_base_state(flattened), q.data(), qd.data(), flat);
    // Against the engine's q̈ with the full base (Simbody's to kRelTol).
    least_flattening = std::min(least_flattening, max_abs(flat.qdd - w.qdd) / max_abs(w.qdd));
  }
  std::printf("[ 4.5mo-3d in contact, spatial base ] worst rel. error of qdd %.2e, %d/20 in contact; flattening the base "
              "moves qdd by >= %.2e\n",
              worst, contacts, least_flattening);
  EXPECT_GE(contacts, 15);
  EXPECT_GT(least_flattening, 1e4 * kRelTol);  // measured ≥ 5.1e-4
}

// The Newton matrix's A_q = ∂q̈/∂q and A_v = ∂q̈/∂q̇ (compute_spatial_acceleration_jacobian)
// against central differences of the forward dynamics (O(h²) accurate), at random states of
// the 3-D neck with stretch in and out of head contact. Both come from the inverse-dynamics
// residual through M⁻¹ (a different algorithm), exact but for its forward difference: the
// bound is that of its truncation and rounding; a wrong term (a missing velocity product,
// M⁻¹ of another state, a contact damping term left out) gives ≥ 1e-3. A_q's difference
// also carries M(q)⁻¹ for M(q + h e_j)⁻¹ and the rounding of the position-dependent terms
// over h ≈ 1.5e-8: measured 4.0e-4 of a column (forward differences of q̈ itself: 1.5e-3).
TEST(SpatialDynamics, AccelerationJacobianMatchesCentralDifferencesOfTheForwardDynamics) {
  const Model m = stretch_neck();
  const SpatialModel c = chain::compile_spatial(m);
  const int n = c.dof;
  SpatialWorkspace w(n), scratch(n), probe(n);
  std::mt19937_64 rng(314);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst[2] = {0, 0};  // A_q, A_v
  int contacts = 0;
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<double> q, qd;
    random_state(m, c, rng, q, qd);
    if (trial % 2)  // the head on the chest (as in ThreeDimensionalNeckMatchesSimbodyInHeadContact)
      for (int a = 0; a < n; ++a)
        if (c.axis[a].rotation) q[a] = head_on_chest_angle(c, a, rng);
    const chain::SpatialBaseState base = chain::spatial_base_state(random_base(rng));
    compute_spatial_forward_dynamics(c, base, q.data(), qd.data(), w);
    contacts += w.contact_force_N[0] > 0 || w.contact_force_N[1] > 0;
    std::vector<double> A_q(n * n), A_v(n * n);
    compute_spatial_acceleration_jacobian(c, base, q.data(), qd.data(), w, scratch, A_q.data(), A_v.data(), n);
    for (int j = 0; j < 2 * n; ++j) {
      std::vector<double> x = j < n ? q : qd;
      const int i = j % n;
      const double h = 1e-6 * std::max(std::abs(x[i]), 1.0);
      Eigen::VectorXd d(n);
      x[i] += h;
      compute_spatial_forward_dynamics(c, base, j < n ? x.data() : q.data(), j < n ? qd.data() : x.data(), probe);
      d = probe.qdd;
      x[i] -= 2 * h;
      compute_spatial_forward_dynamics(c, base, j < n ? x.data() : q.data(), j < n ? qd.data() : x.data(), probe);
      d = (d - Eigen::VectorXd(probe.qdd)) / (2 * h);
      const Eigen::Map<const Eigen::VectorXd> column((j < n ? A_q.data() : A_v.data()) + n * i, n);
      const double rel = max_abs(column - d) / std::max(max_abs(d), 1.0);
      EXPECT_LT(rel, j < n ? 2e-3 : 1e-5) << "trial " << trial << (j < n ? " d/dq_" : " d/dqdot_") << i;
      worst[j >= n] = std::max(worst[j >= n], rel);
    }
  }
  std::printf("[ 4.5mo 3-D neck with stretch ] worst rel. error of the columns: A_q %.2e, A_v %.2e (%d/8 states in contact)\n",
              worst[0], worst[1], contacts);
  EXPECT_GE(contacts, 3);
}

// The mass matrix of the composite-rigid-body algorithm (compute_spatial_mass_matrix) against
// two independent truths at random states of the 3-D neck with stretch: twice the kinetic
// energy of the bodies' own motion, q̇ᵀ M q̇ (the base at rest, compute_spatial_energy), and
// the articulated-body recursion's M⁻¹ (a different algorithm): M A = R for the Newton
// matrix's blocks, A from compute_spatial_acceleration_jacobian, R from
// compute_spatial_residual_jacobian. A wrong or missing term (an inertia not shifted to O, a
// composite summed past a branch, one coupling left out) gives ≥ 1e-3.
TEST(SpatialDynamics, MassMatrixGivesTheKineticEnergyAndInvertsTheArticulatedBodyRecursion) {
  const Model m = stretch_neck();
  const SpatialModel c = chain::compile_spatial(m);
  const int n = c.dof;
  SpatialWorkspace w(n), scratch(n);
  std::mt19937_64 rng(2718);
  double worst_energy = 0, worst_product = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<double> q, qd;
    random_state(m, c, rng, q, qd);
    const chain::SpatialBaseState at_rest = chain::spatial_base_state(BaseKinematics{});
    compute_spatial_forward_dynamics(c, at_rest, q.data(), qd.data(), w);
    Eigen::MatrixXd M(n, n), A_q(n, n), A_v(n, n), R_q(n, n), R_v(n, n);
    compute_spatial_mass_matrix(c, w, M.data(), n);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15 * M.cwiseAbs().maxCoeff());
    const Eigen::Map<const Eigen::VectorXd> v(qd.data(), n);
    const double kinetic = compute_spatial_energy(c, q.data(), w).kinetic_J;
    const double rel_energy = std::abs(0.5 * v.dot(M * v) - kinetic) / kinetic;
    EXPECT_LT(rel_energy, 1e-12) << "trial " << trial;
    worst_energy = std::max(worst_energy, rel_energy);
    const chain::SpatialBaseState base = chain::spatial_base_state(random_base(rng));
    compute_spatial_forward_dynamics(c, base, q.data(), qd.data(), w);
    compute_spatial_mass_matrix(c, w, M.data(), n);
    compute_spatial_acceleration_jacobian(c, base, q.data(), qd.data(), w, scratch, A_q.data(), A_v.data(), n);
    compute_spatial_residual_jacobian(c, base, q.data(), qd.data(), w, scratch, R_q.data(), R_v.data(), n);
    for (const auto& [A, R] : {std::pair{&A_q, &R_q}, std::pair{&A_v, &R_v}}) {
      const double rel = (M * *A - *R).cwiseAbs().maxCoeff() / R->cwiseAbs().maxCoeff();
      EXPECT_LT(rel, 1e-10) << "trial " << trial;
      worst_product = std::max(worst_product, rel);
    }
  }
  std::printf("[ 4.5mo 3-D neck with stretch ] mass matrix: worst rel. error of the kinetic energy %.2e, of M A = R %.2e\n",
              worst_energy, worst_product);
}

TEST(SpatialDynamics, PlanarModelsMatchThePlanarChainEngineAndSimbody) {
  uint64_t seed = 99;
  for (const char* name : kShippedModels) {
    const Model m = io::load_model(name);
    const SpatialModel s = chain::compile_spatial(m);
    const chain::ChainModel p = chain::compile_chain(m);
    ASSERT_EQ(s.dof, p.dof);
    SpatialWorkspace ws(s.dof);
    chain::ChainWorkspace wp(p.dof);
    std::mt19937_64 rng(seed++);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> q(p.dof), qd(p.dof);
      for (int k = 0; k < p.dof; ++k) q[k] = 0.3 * u(rng), qd[k] = 5.0 * u(rng);
      const BaseKinematics k = random_base(rng);
      // Both compile joints in the model's topological order: the same coordinate order.
      for (int a = 0; a < p.dof; ++a) ASSERT_EQ(s.model_coordinate[a], p.model_coordinate[a]);
      compute_spatial_forward_dynamics(s, chain::spatial_base_state(k), q.data(), qd.data(), ws);
      chain::compute_forward_dynamics(p, k, q.data(), qd.data(), wp);
      const Eigen::VectorXd a = ws.qdd, b = wp.qdd;
      worst = std::max(worst, max_abs(a - b) / max_abs(b));
    }
    EXPECT_LT(worst, kRelTol) << name;
    std::printf("[ %s planar ] spatial vs planar chain engine: worst rel. error of qdd %.2e\n", name, worst);
    compare_random_states(m, 10, seed++, (std::string(name) + " planar, spatial vs Simbody").c_str());
  }
}

// A branched tree with what the neck models do not exercise: fixed-axis joints (a slide
// then X-Y-Z rotations), rotated joint frames, a general joint with non-principal axes and a
// constant offset, a half-space on a moving body, friction, exponential and linear laws.
Model branched_tree() {
  Model m = testing::hanging_chain(3, 0.4, 0.15, 0.002);
  // Joint 2: a slide along x then rotations about x and z, in rotated frames.
  Joint& j2 = m.joints[1];
  j2.frame_in_parent.orientation_rad = {0.2, -0.3, 0.4};
  j2.frame_in_child = {{0.01, 0.02, -0.01}, {-0.1, 0.2, 0.05}};
  using testing::free_coordinate;
  j2.coordinates = {free_coordinate("slide", Axis::kTranslationX), free_coordinate("tilt", Axis::kRotationX),
                    free_coordinate("turn", Axis::kRotationZ)};
  // Joint 3: general, rotations about skewed axes, a constant offset and a y stretch.
  Joint& j3 = m.joints[2];
  j3.coordinates = {free_coordinate("g1", Axis::kRotationZ), free_coordinate("g2", Axis::kRotationX),
                    free_coordinate("g3", Axis::kTranslationY)};
  auto axis = [](Vec3 a, const std::string& q, ScalarFunction f) {
    TransformAxis t;
    t.axis = a, t.coordinate = q, t.function = f;
    return t;
  };
  const ScalarFunction id = ScalarFunction::linear(1, 0);
  j3.spatial_transform = {axis({0.2, 0.1, 1.0}, "g1", id), axis({1.0, -0.3, 0.2}, "g2", id),
                          axis({0, 1, 0}, "", ScalarFunction::constant(0.0)), axis({1, 0, 0}, "", ScalarFunction::constant(0.004)),
                          axis({0, 1, 0}, "g3", id), axis({0, 0, 1}, "", ScalarFunction::constant(0.0))};
  // A fourth body branching off link1 on a z pin.
  m.bodies.push_back({"side", 0.3, {0.03, -0.05, 0.01}, {0.002, 0.0015, 0.0018, 0.0001, 0.0002, -0.0001}});
  Joint side;
  side.name = "side_pin", side.parent = "link1", side.child = "side";
  side.frame_in_parent = {{0.05, -0.1, 0.02}, {0.0, 0.3, 0.0}};
  side.coordinates.push_back(free_coordinate("side_angle", Axis::kRotationZ));
  m.joints.push_back(side);
  for (Body& b : m.bodies) b.inertia_kgm2 = {b.inertia_kgm2[0] * 1.2, b.inertia_kgm2[1] * 0.8, b.inertia_kgm2[2], 1e-5, -2e-5, 1e-5};
  ExponentialLaw e;
  e.k_extension_Nm = 0.03, e.B_extension_per_rad = 12, e.k_flexion_Nm = 0.004, e.B_flexion_per_rad = 20, e.damping_Nms_per_rad = 0.1;
  LinearLaw l;
  l.stiffness_Nm_per_rad = 200, l.damping_Nms_per_rad = 2;
  m.laws.push_back({"pin1_law", "q1", e});
  m.laws.push_back({"tilt_law", "tilt", e});
  m.laws.push_back({"slide_law", "slide", l});
  m.laws.push_back({"g3_law", "g3", l});
  // A half-space on link2 against a sphere on the side body, with friction; a sphere pair.
  auto surface = [](std::string name, std::string body, ShapeKind shape, double r, FrameOffset f) {
    ContactSurface s;
    s.name = name, s.body = body, s.shape = shape, s.radius_m = r, s.frame = f;
    s.stiffness_Pa = 1e6, s.dissipation_s_per_m = 0.5, s.static_friction = 0.6, s.dynamic_friction = 0.4, s.viscous_friction_s_per_m = 0.1;
    return s;
  };
  m.surfaces.push_back(surface("plane", "link2", ShapeKind::kHalfSpace, 0, {{0.0, -0.05, 0.0}, {0.0, 0.0, 0.4}}));
  m.surfaces.push_back(surface("ball", "side", ShapeKind::kSphere, 0.05, {{0.02, -0.06, 0.0}, {0, 0, 0}}));
  m.surfaces.push_back(surface("ball3", "link3", ShapeKind::kSphere, 0.04, {{0.0, -0.1, 0.01}, {0, 0, 0}}));
  m.surfaces.push_back(surface("ball_base", "base", ShapeKind::kSphere, 0.06, {{0.05, -0.3, 0.0}, {0, 0, 0}}));
  m.pairs.push_back({"plane_ball", "plane", "ball"});
  m.pairs.push_back({"ball3_base", "ball3", "ball_base"});
  validate(m, "branched test tree");
  return m;
}

TEST(SpatialDynamics, BranchedTreeWithFixedAxisAndSkewedGeneralJointsMatchesSimbody) {
  const Model m = branched_tree();
  ASSERT_FALSE(chain::spatial_disqualification(m).has_value()) << *chain::spatial_disqualification(m);
  const Worst w = compare_random_states(m, 60, 5, "branched tree");
  EXPECT_GT(w.in_contact, 0);  // some states touch (the half-space, with friction)
}

TEST(SpatialDynamics, ComparisonDetectsSmallModelErrors) {
  // The random-state comparison is sensitive: a 0.1-mm shift of one joint frame or a 1 %
  // change of one out-of-plane inertia moves q̈ far beyond kRelTol.
  testing::SpatialNeckOptions o;
  o.asymmetric = true;
  const Model m = testing::spatial_neck(io::load_model("infant-4.5mo"), o);
  SpatialModel shifted = chain::compile_spatial(m), heavier = shifted;
  shifted.axis[10].p_PF_m.z() += 1e-4;
  shifted.axis[10].p_PF_zero = false;  // compile_spatial's flag for the offset, kept true to the edit
  heavier.body[shifted.head].inertia_com_kgm2(0, 0) *= 1.01;
  heavier.body[shifted.head].isotropic_inertia = false;  // likewise
  ConstantBaseKinematics base({});
  SimbodySystem sys(m, base);
  std::mt19937_64 rng(3);
  const SpatialModel c = chain::compile_spatial(m);
  for (const SpatialModel* wrong : {&shifted, &heavier}) {
    double worst = 0;
    SpatialWorkspace w(c.dof);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> q, qd;
      random_state(m, c, rng, q, qd);
      const BaseKinematics k = random_base(rng);
      const Eigen::VectorXd ref = simbody_accelerations(m, c, sys, base, k, q, qd);
      compute_spatial_forward_dynamics(*wrong, chain::spatial_base_state(k), q.data(), qd.data(), w);
      worst = std::max(worst, max_abs(w.qdd - ref) / max_abs(ref));
    }
    EXPECT_GT(worst, 1000 * kRelTol);
  }
}

// y = (q, q̇) of the spatial chain on a still base: the energy test's system.
class FreeSpatialOde final : public chain::OdeSystem {
 public:
  explicit FreeSpatialOde(const SpatialModel& c) : c_(c), w_(c.dof) {}
  int dimension() const override { return 2 * c_.dof; }
  bool is_second_order() const override { return true; }
  int rhs(double, const double* y, double* ydot) override {
    compute_spatial_forward_dynamics(c_, chain::SpatialBaseState{}, y, y + c_.dof, w_);
    for (int k = 0; k < c_.dof; ++k) ydot[k] = y[c_.dof + k], ydot[c_.dof + k] = w_.qdd[k];
    return 0;
  }

 private:
  const SpatialModel& c_;
  SpatialWorkspace w_;
};

struct EnergyRun {
  double drift_J = 0, exchanged_J = 0, out_of_plane_max_rad = 0, lateral_max_rad = 0;
  long steps = 0;
};

// The undamped, contact-free 3-D neck (with stretch) released from a bent pose with
// out-of-plane rates, integrated 1 s at `accuracy`: its total energy's largest change.
EnergyRun undamped_energy_run(double accuracy) {
  testing::SpatialNeckOptions o;
  o.stretch = true, o.asymmetric = true, o.rotation_damping_Nms_per_rad = 0, o.stretch_damping_Ns_per_m = 0;
  o.lateral_k_Nm_per_rad = 1.0, o.axial_k_Nm_per_rad = 0.6;
  Model m = testing::spatial_neck(io::load_model("infant-4.5mo"), o);
  set_value(m, "damping", 0.0);
  m.pairs.clear();
  validate(m, "test");
  const SpatialModel c = chain::compile_spatial(m);
  EXPECT_EQ(c.pairs, 0);
  FreeSpatialOde ode(c);
  chain::CvodeSolver solver(ode, accuracy, 1000000);
  std::vector<double> y(2 * c.dof, 0.0);
  for (int k = 0; k < c.dof; ++k) {
    if (!c.axis[k].rotation) continue;
    if (c.axis[k].principal == 2) y[k] = 0.04;                 // extension
    else y[c.dof + k] = c.axis[k].principal == 0 ? 0.5 : -0.4;  // lateral and axial rates (rad/s)
  }
  SpatialWorkspace w(c.dof);
  auto energy = [&](const double* yy) {
    compute_spatial_kinematics(c, chain::SpatialBaseState{}, yy, yy + c.dof, w);
    return compute_spatial_energy(c, yy, w);
  };
  const chain::SpatialEnergy e0 = energy(y.data());
  EnergyRun r;
  double pe_min = e0.gravity_J + e0.elastic_J, pe_max = pe_min;
  solver.start(0.0, y.data(), 1.0);
  while (solver.time() < 1.0) {
    solver.step();
    ++r.steps;
    const chain::SpatialEnergy e = energy(solver.state());
    r.drift_J = std::max(r.drift_J, std::abs(e.total() - e0.total()));
    pe_min = std::min(pe_min, e.gravity_J + e.elastic_J);
    pe_max = std::max(pe_max, e.gravity_J + e.elastic_J);
    for (int k = 0; k < c.dof; ++k)
      if (c.axis[k].rotation && c.axis[k].principal != 2) {
        r.out_of_plane_max_rad = std::max(r.out_of_plane_max_rad, std::abs(solver.state()[k]));
        if (c.axis[k].principal == 0) r.lateral_max_rad = std::max(r.lateral_max_rad, std::abs(solver.state()[k]));
      }
  }
  r.exchanged_J = pe_max - pe_min;
  return r;
}

TEST(SpatialEnergy, UndampedContactFreeThreeDimensionalNeckConservesEnergy) {
  const EnergyRun loose = undamped_energy_run(1e-7), tight = undamped_energy_run(1e-9);
  for (const auto& [name, r] : {std::pair{"1e-7", loose}, std::pair{"1e-9", tight}})
    std::printf("[ 3-D energy, accuracy %s ] %ld steps, energy exchanged %.4f J, max drift %.3e J = %.2e of it, "
                "largest out-of-plane angle %.3f rad (lateral %.3f rad)\n",
                name, r.steps, r.exchanged_J, r.drift_J, r.drift_J / r.exchanged_J, r.out_of_plane_max_rad, r.lateral_max_rad);
  // Real 3-D motion: the head falls, and the lateral and axial coordinates swing.
  EXPECT_GT(tight.exchanged_J, 0.1);
  EXPECT_GT(tight.out_of_plane_max_rad, 0.05);
  // (The undamped light vertebrae swing laterally close to the Z-X-Y angles' singularity at
  // π/2, measured 1.568 rad, which CVODE resolves with small steps; energy still holds.)
  // The closed form: total energy is constant. A force inconsistent with the energy (a
  // wrong velocity-product term, lever arm or elastic integral) drifts by ≥ 1e-3 of the
  // energy exchanged whatever the tolerance; the integrator's drift shrinks as it tightens.
  // Measured: 7.0e-4 of the energy exchanged at 1e-7, 8.1e-6 at 1e-9.
  EXPECT_LT(tight.drift_J, 3e-5 * tight.exchanged_J);
  EXPECT_LT(tight.drift_J, 0.1 * loose.drift_J);
}

TEST(SpatialDisqualification, WhatTheSpatialEngineTakesAndHowTheEngineIsChosen) {
  testing::SpatialNeckOptions o;
  o.stretch = true;
  const Model three_d = testing::spatial_neck(io::load_model("infant-4.5mo"), o);
  ASSERT_TRUE(chain::chain_disqualification(three_d).has_value());
  ASSERT_FALSE(chain::spatial_disqualification(three_d).has_value());
  const EngineChoice automatic = choose_engine("auto", three_d, IntegratorKind::kCpodes);
  EXPECT_EQ(automatic.engine->name(), "spatial") << automatic.note;
  const EngineChoice chain_choice = choose_engine("chain", three_d, IntegratorKind::kCpodes);
  EXPECT_EQ(chain_choice.engine->name(), "spatial") << chain_choice.note;
  EXPECT_NE(chain_choice.note.find("planar"), std::string::npos) << chain_choice.note;
  EXPECT_EQ(choose_engine("auto", three_d, IntegratorKind::kRungeKuttaMerson).engine->name(), "simbody");
  for (const char* name : kShippedModels) {  // planar models stay on the planar engine
    const Model m = io::load_model(name);
    EXPECT_EQ(choose_engine("auto", m, IntegratorKind::kCpodes).engine->name(), "chain") << name;
    EXPECT_EQ(choose_engine("spatial", m, IntegratorKind::kCpodes).engine->name(), "spatial") << name;
  }
  // A coordinate through a non-identity function: refused with the joint and coordinate named.
  Model scaled = three_d;
  scaled.joints[2].spatial_transform[1].function = ScalarFunction::linear(2.0, 0.0);
  validate(scaled, "test");
  const auto why = chain::spatial_disqualification(scaled);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find(scaled.joints[2].name), std::string::npos) << *why;
  EXPECT_NE(why->find(scaled.joints[2].spatial_transform[1].coordinate), std::string::npos) << *why;
  const EngineChoice fallback = choose_engine("auto", scaled, IntegratorKind::kCpodes);
  EXPECT_EQ(fallback.engine->name(), "simbody");
  EXPECT_NE(fallback.note.find(*why), std::string::npos) << fallback.note;
  EXPECT_THROW(choose_engine("chain", scaled, IntegratorKind::kCpodes), Error);
  EXPECT_THROW(choose_engine("spatial", scaled, IntegratorKind::kCpodes), Error);
  EXPECT_THROW(chain::compile_spatial(scaled), Error);
  // Joints whose velocities Simbody's FunctionBased joint, the reference, does not compute
  // exactly (spatial_model.cpp) stay on Simbody: a constant non-zero rotation, and rotation
  // coordinates out of the rotations' order.
  Model turned = three_d;
  turned.joints[1].spatial_transform[2].coordinate.clear();
  turned.joints[1].spatial_transform[2].function = ScalarFunction::constant(0.2);
  const std::string axial = turned.joints[1].coordinates[2].name;
  turned.joints[1].coordinates.erase(turned.joints[1].coordinates.begin() + 2);
  turned.laws.erase(std::remove_if(turned.laws.begin(), turned.laws.end(), [&](const JointLaw& l) { return l.coordinate == axial; }),
                    turned.laws.end());
  validate(turned, "test");
  ASSERT_TRUE(chain::spatial_disqualification(turned).has_value());
  EXPECT_NE(chain::spatial_disqualification(turned)->find("constant non-zero rotation"), std::string::npos);
  Model reordered = three_d;
  std::swap(reordered.joints[3].coordinates[0], reordered.joints[3].coordinates[1]);
  validate(reordered, "test");
  ASSERT_TRUE(chain::spatial_disqualification(reordered).has_value());
  EXPECT_NE(chain::spatial_disqualification(reordered)->find(reordered.joints[3].name), std::string::npos);
  // Locked coordinates and limit forces stay on Simbody.
  Model locked = three_d;
  locked.joints[0].coordinates[1].locked = true;
  EXPECT_TRUE(chain::spatial_disqualification(locked).has_value());
}

}  // namespace
}  // namespace ahtsim
