// The fit machinery on functions with known answers: the parallel finite-difference Jacobian
// against analytic derivatives, the bounded Ceres fit from several starts, and the
// identifiability measures flagging a model built to be unidentifiable (two parameters that
// enter only as a product).
#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/identify/finite_difference.h"
#include "ahtsim/identify/fit.h"
#include "ahtsim/identify/identifiability.h"
#include "ahtsim/tools/synthetic.h"

namespace ahtsim::identify {
namespace {

// r_i = exp(−a t_i) sin(b t_i) − y_i: a damped oscillation, derivatives in closed form.
class DampedSine final : public ResidualFunction {
 public:
  explicit DampedSine(std::vector<double> y = {}) : y_(std::move(y)) {
    for (int i = 0; i < 40; ++i) t_.push_back(0.05 * i);
    if (y_.empty()) y_.assign(t_.size(), 0.0);
  }
  int parameter_count() const override { return 2; }
  int residual_count() const override { return static_cast<int>(t_.size()); }
  bool evaluate(const std::vector<double>& th, std::vector<double>& r) const override {
    r.resize(t_.size());
    for (size_t i = 0; i < t_.size(); ++i) r[i] = std::exp(-th[0] * t_[i]) * std::sin(th[1] * t_[i]) - y_[i];
    return true;
  }
  Eigen::MatrixXd jacobian(const std::vector<double>& th) const {
    Eigen::MatrixXd J(t_.size(), 2);
    for (size_t i = 0; i < t_.size(); ++i) {
      const double e = std::exp(-th[0] * t_[i]);
      J(i, 0) = -t_[i] * e * std::sin(th[1] * t_[i]);
      J(i, 1) = t_[i] * e * std::cos(th[1] * t_[i]);
    }
    return J;
  }
  std::vector<double> t_, y_;
};

// r_i = a b x_i − y_i: only the product a·b is determined.
class Product final : public ResidualFunction {
 public:
  int parameter_count() const override { return 2; }
  int residual_count() const override { return 30; }
  bool evaluate(const std::vector<double>& th, std::vector<double>& r) const override {
    const std::vector<double> noise = tools::gaussian_noise(7, 0, 30, 0.01);
    r.resize(30);
    for (int i = 0; i < 30; ++i) r[i] = th[0] * th[1] * 0.1 * i - (6.0 * 0.1 * i + noise[i]);
    return true;
  }
};

TEST(FiniteDifference, MatchesAnalyticJacobian) {
  const DampedSine f;
  const std::vector<double> th = {0.7, 3.0};
  std::vector<double> r0;
  f.evaluate(th, r0);
  const Eigen::MatrixXd exact = f.jacobian(th);
  for (bool central : {false, true})
    for (int threads : {1, 2}) {
      FiniteDifferenceOptions o{central, central ? 1e-4 : 1e-7, {}, {}, threads};
      Eigen::MatrixXd J;
      ASSERT_TRUE(finite_difference_jacobian(f, th, r0, o, J));
      const double err = (J - exact).norm() / exact.norm();
      EXPECT_LT(err, central ? 1e-7 : 1e-5) << "central " << central << " threads " << threads;
    }
}

TEST(FiniteDifference, StaysInsideTheBounds) {
  // A function that cannot be evaluated outside [0, 1] for θ_0: at θ_0 = 1 (the upper bound)
  // the difference must be taken backward.
  class Bounded final : public ResidualFunction {
   public:
    int parameter_count() const override { return 1; }
    int residual_count() const override { return 2; }
    bool evaluate(const std::vector<double>& th, std::vector<double>& r) const override {
      if (th[0] > 1.0 || th[0] < 0.0) return false;
      r = {th[0] * th[0], 3 * th[0]};
      return true;
    }
  } f;
  for (double at : {1.0, 0.0}) {
    std::vector<double> r0;
    f.evaluate({at}, r0);
    Eigen::MatrixXd J;
    ASSERT_TRUE(finite_difference_jacobian(f, {at}, r0, {true, 1e-6, {0.0}, {1.0}, 2}, J)) << at;
    EXPECT_NEAR(J(0, 0), 2 * at, 1e-5);
    EXPECT_NEAR(J(1, 0), 3.0, 1e-9);
  }
}

TEST(LeastSquares, RecoversFromEveryStartWithinBounds) {
  const DampedSine truth;
  std::vector<double> y;
  truth.evaluate({0.7, 3.0}, y);  // y = model at the truth (residuals of zero data)
  const DampedSine f(y);
  FitOptions s;
  s.threads = 2;
  s.function_tolerance = 1e-14;  // exact data: no simulation noise to stop above
  s.parameter_tolerance = 1e-12;
  s.central_differences = true;
  s.relative_step = 1e-5;
  const FitResult r = fit_least_squares(f, {{0.2, 2.5}, {1.5, 3.5}, {1.0, 2.0}}, {0.0, 1.0}, {2.0, 5.0}, s);
  for (const auto& st : r.starts) {
    EXPECT_NEAR(st.fitted[0], 0.7, 1e-6);
    EXPECT_NEAR(st.fitted[1], 3.0, 1e-6);
    EXPECT_LT(st.objective, 1e-12);
  }
  // A bound that excludes the truth: the fit ends on the bound.
  const FitResult b = fit_least_squares(f, {{0.2, 2.5}}, {0.0, 1.0}, {0.5, 5.0}, s);
  EXPECT_NEAR(b.best_start().fitted[0], 0.5, 1e-9);
}

TEST(LeastSquares, IdentifiabilityFlagsAProductOfTwoParameters) {
  FitOptions s;
  s.threads = 2;
  const Product product;
  const FitResult r = fit_least_squares(product, {{1.0, 1.0}, {4.0, 3.0}}, {0.1, 0.1}, {10.0, 10.0}, s);
  for (const auto& st : r.starts) EXPECT_NEAR(st.fitted[0] * st.fitted[1], 6.0, 0.01);  // the product is found
  const Identifiability bad = assess_identifiability(r.jacobian, r.residuals, r.best_start().fitted);
  EXPECT_LT(bad.condition_relative, 1e-6);
  EXPECT_LT(std::abs(bad.m_optimality), 1e-6);
  // The same data with two parameters that act differently are well conditioned.
  const DampedSine truth;
  std::vector<double> y;
  truth.evaluate({0.7, 3.0}, y);
  const std::vector<double> noise = tools::gaussian_noise(3, 0, y.size(), 0.01);
  for (size_t i = 0; i < y.size(); ++i) y[i] += noise[i];
  const DampedSine f(y);
  const FitResult g = fit_least_squares(f, {{1.0, 2.8}}, {0.0, 1.0}, {2.0, 5.0}, s);
  const Identifiability good = assess_identifiability(g.jacobian, g.residuals, g.best_start().fitted);
  EXPECT_GT(good.condition_relative, 1e-3);
  EXPECT_GT(good.m_optimality, 0.1);
  EXPECT_NEAR(good.residual_variance, 1e-4, 0.6e-4);  // s² ≈ σ² of the added noise
  EXPECT_LT(std::abs(g.best_start().fitted[0] - 0.7), 4 * good.standard_errors[0]);
}

TEST(SyntheticNoise, GaussianMomentsAndReproducible) {
  const std::vector<double> a = tools::gaussian_noise(11, 2, 20000, 0.5), b = tools::gaussian_noise(11, 2, 20000, 0.5);
  EXPECT_EQ(a, b);
  double m = 0, v = 0;
  for (double x : a) m += x;
  m /= a.size();
  for (double x : a) v += (x - m) * (x - m);
  v /= a.size() - 1;
  EXPECT_NEAR(m, 0.0, 4 * 0.5 / std::sqrt(20000.0));
  EXPECT_NEAR(std::sqrt(v), 0.5, 0.01);
  EXPECT_NE(tools::gaussian_noise(11, 3, 5, 0.5), tools::gaussian_noise(11, 2, 5, 0.5));
}

}  // namespace
}  // namespace ahtsim::identify
