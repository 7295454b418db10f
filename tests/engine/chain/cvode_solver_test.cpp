// The chain engine's CVODE glue (cvode_solver.h): the acceleration Jacobian it hands to the
// structured Newton system, against closed forms and against central differences of the
// chain's own dynamics; and whole integrations, through that Newton system, of second-order
// systems with closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "ahtsim/engine/chain/chain_dynamics.h"
#include "ahtsim/engine/chain/cvode_solver.h"
#include "ahtsim/io/model_file.h"

namespace ahtsim::chain {
namespace {

// M q̈ = −K q − C q̇ with dense K and C. Without M (M = I), the solver gets the A-form by
// forward differences: A_q = −K, A_v = −C exactly. With M, the mass-matrix form
// (mass_matrix_jacobian): M, R_q = −K, R_v = −C.
class LinearSecondOrder final : public OdeSystem {
 public:
  LinearSecondOrder(Eigen::MatrixXd K, Eigen::MatrixXd C) : K_(std::move(K)), C_(std::move(C)) {}
  LinearSecondOrder(Eigen::MatrixXd M, Eigen::MatrixXd K, Eigen::MatrixXd C)
      : K_(std::move(K)), C_(std::move(C)), M_(std::move(M)), M_lu_(M_) {}
  int dimension() const override { return 2 * static_cast<int>(K_.rows()); }
  bool is_second_order() const override { return true; }
  int rhs(double, const double* y, double* ydot) override {
    const int n = static_cast<int>(K_.rows());
    const Eigen::Map<const Eigen::VectorXd> q(y, n), v(y + n, n);
    Eigen::Map<Eigen::VectorXd>(ydot, n) = v;
    const Eigen::VectorXd force = -K_ * q - C_ * v;
    Eigen::Map<Eigen::VectorXd>(ydot + n, n) = M_.size() ? Eigen::VectorXd(M_lu_.solve(force)) : force;
    return 0;
  }
  bool jacobian_in_mass_matrix_form() const override { return M_.size() > 0; }
  int mass_matrix_jacobian(double, const double*, const double*, double* M, double* R_q, double* R_v, int ld) override {
    ++jacobians;
    for (int j = 0; j < K_.cols(); ++j)
      for (int i = 0; i < K_.rows(); ++i) M[i + ld * j] = M_(i, j), R_q[i + ld * j] = -K_(i, j), R_v[i + ld * j] = -C_(i, j);
    return 0;
  }
  int jacobians = 0;  ///< mass_matrix_jacobian calls

 private:
  Eigen::MatrixXd K_, C_, M_;
  Eigen::PartialPivLU<Eigen::MatrixXd> M_lu_;
};

// The 4.5-month infant's chain dynamics at a fixed base state, as an OdeSystem.
class InfantChain final : public OdeSystem {
 public:
  InfantChain() : c_(compile_chain(io::load_model("infant-4.5mo"))), w_(c_.dof) {}
  int dimension() const override { return 2 * c_.dof; }
  bool is_second_order() const override { return true; }
  int rhs(double, const double* y, double* ydot) override {
    compute_forward_dynamics(c_, base_, y, y + c_.dof, w_);
    for (int k = 0; k < c_.dof; ++k) ydot[k] = y[c_.dof + k], ydot[c_.dof + k] = w_.qdd[k];
    return 0;
  }
  const ChainWorkspace& workspace() const { return w_; }
  int dof() const { return c_.dof; }

 private:
  ChainModel c_;
  ChainWorkspace w_;
  BaseKinematics base_{{0.1, 0.2, 0.1}, {0.5, 0.3, 2.0}, {10, 5, 30}};
};

constexpr int kLd = 16;  // leading dimension handed to acceleration_jacobian

struct Jacobians {
  Eigen::MatrixXd A_q, A_v;
};

Jacobians jacobian_of(OdeSystem& s, std::vector<double> y) {
  const int N = s.dimension(), n = N / 2;
  std::vector<double> f(N), yw(N), fw(N), Aq(kLd * n), Av(kLd * n);
  s.rhs(0.0, y.data(), f.data());
  EXPECT_EQ(s.acceleration_jacobian(0.0, y.data(), f.data(), Aq.data(), Av.data(), kLd, yw.data(), fw.data()), 0);
  Jacobians J{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) J.A_q(i, j) = Aq[i + kLd * j], J.A_v(i, j) = Av[i + kLd * j];
  return J;
}

// Central differences with step h (error O(h²)), column j of ∂a/∂y.
Eigen::VectorXd central_column(OdeSystem& s, std::vector<double> y, int j, double h) {
  const int N = s.dimension(), n = N / 2;
  std::vector<double> fp(N), fm(N);
  const double y0 = y[j];
  y[j] = y0 + h;
  s.rhs(0.0, y.data(), fp.data());
  y[j] = y0 - h;
  s.rhs(0.0, y.data(), fm.data());
  Eigen::VectorXd col(n);
  for (int i = 0; i < n; ++i) col[i] = (fp[n + i] - fm[n + i]) / (2 * h);
  return col;
}

TEST(CvodeSolverJacobian, LinearSystemGivesItsMatrices) {
  Eigen::MatrixXd K(3, 3), C(3, 3);
  K << 40, -3, 1, 2, 25, -4, 0.5, 1, 60;
  C << 0.4, 0.1, 0, -0.2, 0.3, 0.05, 0, 0.1, 0.6;
  LinearSecondOrder s(K, C);
  const Jacobians J = jacobian_of(s, {0.1, -0.2, 0.3, 1.0, -2.0, 0.5});
  // Forward differences of a linear function: exact up to the increment's rounding.
  EXPECT_LT((J.A_q + K).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((J.A_v + C).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(CvodeSolverJacobian, ChainJacobianMatchesCentralDifferencesInAndOutOfContact) {
  InfantChain s;
  const int n = s.dof();
  for (double flexion : {-0.118, 0.0}) {  // −6.8° per joint: the head 1 mm into the chest; neutral
    std::vector<double> y(2 * n);
    for (int k = 0; k < n; ++k) y[k] = flexion, y[n + k] = 0.5 - 0.1 * k;
    const Jacobians J = jacobian_of(s, y);
    std::vector<double> f(2 * n);
    s.rhs(0.0, y.data(), f.data());
    EXPECT_EQ(s.workspace().contact_force_N[0] > 0, flexion < 0) << "the state should (not) be in contact";
    double worst = 0;
    for (int j = 0; j < 2 * n; ++j) {
      const Eigen::VectorXd ref = central_column(s, y, j, 1e-6);
      const Eigen::VectorXd got = j < n ? Eigen::VectorXd(J.A_q.col(j)) : Eigen::VectorXd(J.A_v.col(j - n));
      const double scale = std::max(ref.cwiseAbs().maxCoeff(), 1.0);
      worst = std::max(worst, (got - ref).cwiseAbs().maxCoeff() / scale);
    }
    // Forward differences with CVODE's √ε increment: O(√ε · |∂²a|) ≈ 1e-6 relative.
    EXPECT_LT(worst, 1e-4) << "flexion " << flexion;
    RecordProperty(flexion < 0 ? "worst_rel_in_contact" : "worst_rel_free", std::to_string(worst));
  }
}

// x(t) of a damped oscillator ẍ = −ω₀² x − 2ζω₀ ẋ from x(0) = 1, ẋ(0) = 0 (ζ < 1).
double damped_oscillator(double w0, double zeta, double t) {
  const double wd = w0 * std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t));
}

TEST(CvodeSolverIntegration, DecoupledDampedOscillatorsFollowTheirClosedForms) {
  // Three modes from slow to stiff (ω₀ = 2, 50 and 2000 rad/s): the stiff one decays within
  // milliseconds and is what makes BDF with a Newton solve the right integrator.
  const Eigen::Vector3d w0(2.0, 50.0, 2000.0), zeta(0.05, 0.2, 0.9);
  const Eigen::MatrixXd K = w0.cwiseProduct(w0).asDiagonal(), C = (2 * zeta.cwiseProduct(w0)).asDiagonal();
  LinearSecondOrder s(K, C);
  for (double accuracy : {1e-4, 1e-6, 1e-8}) {
    CvodeSolver solver(s, accuracy, 100000);
    const std::vector<double> y0{1, 1, 1, 0, 0, 0};
    solver.start(0.0, y0.data(), 2.0);
    double worst = 0;
    while (solver.time() < 2.0) {
      const double t = solver.step();
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(solver.state()[i] - damped_oscillator(w0[i], zeta[i], t)));
    }
    EXPECT_LT(worst, 20 * accuracy) << "accuracy " << accuracy;  // global error: a few times the tolerance (measured 3.3×, 8×)
    const CvodeStats st = solver.stats();
    EXPECT_GT(st.jacobian_evaluations, 0);
    EXPECT_EQ(st.jacobian_rhs_evaluations, 6 * st.jacobian_evaluations);  // 2n f calls per Jacobian
    RecordProperty("max_error_over_accuracy_" + std::to_string(accuracy), std::to_string(worst / accuracy));
  }
}

// M ẍ + C ẋ + K x = 0 given to the solver in mass-matrix form (M, R_q = −K, R_v = −C):
// the decoupled oscillators z of the test above seen through x = P z with a non-orthogonal
// P, so M = P⁻ᵀP⁻¹, K = P⁻ᵀ diag(ω₀²) P⁻¹, C = P⁻ᵀ diag(2ζω₀) P⁻¹ (all symmetric, M positive
// definite) and x(t) = P z(t) in closed form.
TEST(CvodeSolverIntegration, CoupledOscillatorsInMassMatrixFormFollowTheirClosedForms) {
  const Eigen::Vector3d w0(2.0, 50.0, 2000.0), zeta(0.05, 0.2, 0.9);
  Eigen::Matrix3d P;
  P << 1.0, 0.5, 0.2, 0.0, 1.0, 0.3, 0.1, 0.0, 1.0;
  const Eigen::Matrix3d Pi = P.inverse();
  const Eigen::Matrix3d M = Pi.transpose() * Pi;
  const Eigen::Matrix3d K = Pi.transpose() * w0.cwiseProduct(w0).asDiagonal() * Pi;
  const Eigen::Matrix3d C = Pi.transpose() * (2 * zeta.cwiseProduct(w0)).asDiagonal() * Pi;
  LinearSecondOrder s(M, K, C);
  for (double accuracy : {1e-4, 1e-6, 1e-8}) {
    CvodeSolver solver(s, accuracy, 100000);
    const Eigen::Vector3d x0 = P * Eigen::Vector3d::Ones();  // z(0) = 1, ż(0) = 0
    const std::vector<double> y0{x0[0], x0[1], x0[2], 0, 0, 0};
    s.jacobians = 0;
    solver.start(0.0, y0.data(), 2.0);
    double worst = 0, scale = x0.cwiseAbs().maxCoeff();
    // At most 20 000 steps (measured 274 to 1041): a wrong Newton matrix stalls the steps.
    for (int k = 0; solver.time() < 2.0 && k < 20000; ++k) {
      const double t = solver.step();
      Eigen::Vector3d z;
      for (int i = 0; i < 3; ++i) z[i] = damped_oscillator(w0[i], zeta[i], t);
      const Eigen::Vector3d x = P * z;
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(solver.state()[i] - x[i]) / scale);
    }
    EXPECT_GE(solver.time(), 2.0) << "accuracy " << accuracy;
    EXPECT_LT(worst, 20 * accuracy) << "accuracy " << accuracy;
    EXPECT_GT(s.jacobians, 0);  // the mass-matrix form was used
    EXPECT_EQ(solver.stats().jacobian_evaluations, s.jacobians);
    RecordProperty("steps_" + std::to_string(accuracy), std::to_string(solver.stats().steps));
    RecordProperty("max_error_over_accuracy_" + std::to_string(accuracy), std::to_string(worst / accuracy));
  }
}

}  // namespace
}  // namespace ahtsim::chain
