#include "ahtsim/numerics/scalar_function.h"

#include <algorithm>
#include <cmath>

#include "ahtsim/error.h"
#include "ahtsim/numerics/gcv_spline.h"

namespace ahtsim::numerics {
namespace {

// Cubic spline coefficients of Forsythe, Malcolm & Moler (1977), "Computer Methods for
// Mathematical Computations", routine SPLINE: on [x_i, x_{i+1}],
// s(x) = y_i + b_i dx + c_i dx² + d_i dx³, with the third derivative at each end matched
// to that of the cubic through the four end points (OpenSim's SimmSpline end conditions).
// Written here because OpenSim's function classes are not packaged in Debian.
void fmm_spline(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& b,
                std::vector<double>& c, std::vector<double>& d) {
  const size_t n = x.size();
  b.assign(n, 0.0), c.assign(n, 0.0), d.assign(n, 0.0);
  if (n == 2) {
    b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0]);
    return;
  }
  const size_t last = n - 1;
  // Tridiagonal system: b diagonal, d off-diagonal, c right-hand side.
  d[0] = x[1] - x[0];
  c[1] = (y[1] - y[0]) / d[0];
  for (size_t i = 1; i < last; ++i) {
    d[i] = x[i + 1] - x[i];
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (y[i + 1] - y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }
  b[0] = -d[0];
  b[last] = -d[last - 1];
  c[0] = c[last] = 0.0;
  if (n > 3) {
    c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
    c[last] = c[last - 1] / (x[last] - x[n - 3]) - c[n - 3] / (x[last - 1] - x[n - 4]);
    c[0] = c[0] * d[0] * d[0] / (x[3] - x[0]);
    c[last] = -c[last] * d[last - 1] * d[last - 1] / (x[last] - x[n - 4]);
  }
  for (size_t i = 1; i < n; ++i) {  // forward elimination
    const double t = d[i - 1] / b[i - 1];
    b[i] -= t * d[i - 1];
    c[i] -= t * c[i - 1];
  }
  c[last] /= b[last];  // back substitution
  for (size_t k = 0; k < last; ++k) {
    const size_t i = last - 1 - k;
    c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
  }
  b[last] = (y[last] - y[last - 1]) / d[last - 1] + d[last - 1] * (c[last - 1] + 2.0 * c[last]);
  for (size_t i = 0; i < last; ++i) {
    b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[last] *= 3.0;
  d[last] = d[last - 1];
}

double polynomial(const std::vector<double>& a, double x, int order) {
  // a[0] x^(n-1) + ... + a[n-1]; derivative of the requested order.
  const int n = static_cast<int>(a.size());
  double v = 0.0;
  for (int i = 0; i < n; ++i) {
    const int power = n - 1 - i;
    if (power < order) continue;
    double factor = 1.0;
    for (int k = 0; k < order; ++k) factor *= power - k;
    v += a[i] * factor * std::pow(x, power - order);
  }
  return v;
}

// OpenSim's GCVSpline as a Simbody spline (see the header for which properties define it).
GcvSpline gcv_spline(const ScalarFunction& f) {
  if (f.half_order < 1 || f.half_order > 4)
    throw Error("a GCV spline needs half_order 1 (linear), 2 (cubic), 3 (quintic) or 4 (heptic), not " +
                std::to_string(f.half_order));
  const int degree = 2 * f.half_order - 1;
  if (!f.y.empty()) {
    if (f.error_variance < 0) return GcvSpline::fit_by_cross_validation(f.x, f.y, degree);
    return GcvSpline(f.x, f.y, degree, f.error_variance);
  }
  if (f.coefficients.empty()) throw Error("a GCV spline needs its data points (y) or its fitted coefficients");
  return GcvSpline::from_control_points(f.x, f.coefficients, degree);
}

}  // namespace

FunctionEvaluator::FunctionEvaluator(const ScalarFunction& f) : f_(f) {
  auto need = [&](size_t n, const char* what) {
    if (f.coefficients.size() != n) throw Error(std::string(what) + " needs " + std::to_string(n) + " coefficients");
  };
  switch (f.kind) {
    case FunctionKind::kConstant: need(1, "a constant function"); break;
    case FunctionKind::kLinear: need(2, "a linear function"); break;
    case FunctionKind::kSine: need(4, "a sine function"); break;
    case FunctionKind::kPolynomial:
      if (f.coefficients.empty()) throw Error("a polynomial function needs at least one coefficient");
      break;
    case FunctionKind::kMultiplier:
      need(1, "a multiplier function");
      if (f.inner.size() != 1) throw Error("a multiplier function needs exactly one function to scale");
      inner_ = std::make_unique<FunctionEvaluator>(f.inner[0]);
      break;
    case FunctionKind::kSimmSpline:
    case FunctionKind::kNaturalCubicSpline:
      if (f.x.size() < 2 || f.x.size() != f.y.size())
        throw Error("a spline needs at least two points and as many x as y values (x: " + std::to_string(f.x.size()) +
                    ", y: " + std::to_string(f.y.size()) + ")");
      for (size_t i = 1; i < f.x.size(); ++i)
        if (!(f.x[i] > f.x[i - 1])) throw Error("spline abscissae must increase strictly (x[" + std::to_string(i) + "])");
      fmm_spline(f.x, f.y, b_, c_, d_);
      break;
    case FunctionKind::kGcvSpline: gcv_ = std::make_shared<const GcvSpline>(gcv_spline(f)); break;
  }
}

double FunctionEvaluator::spline(double x, int order) const {
  const auto& X = f_.x;
  const size_t n = X.size();
  if (x < X[0] || x > X[n - 1]) {  // linear extrapolation with the end slope
    const size_t e = x < X[0] ? 0 : n - 1;
    return order == 0 ? f_.y[e] + (x - X[e]) * b_[e] : order == 1 ? b_[e] : 0.0;
  }
  size_t k = std::upper_bound(X.begin(), X.end(), x) - X.begin();
  k = k == 0 ? 0 : std::min(k - 1, n - 2);
  const double dx = x - X[k];
  switch (order) {
    case 0: return f_.y[k] + dx * (b_[k] + dx * (c_[k] + dx * d_[k]));
    case 1: return b_[k] + dx * (2.0 * c_[k] + 3.0 * dx * d_[k]);
    case 2: return 2.0 * c_[k] + 6.0 * dx * d_[k];
    case 3: return 6.0 * d_[k];
    default: return 0.0;
  }
}

double FunctionEvaluator::operator()(double x, int order) const {
  const auto& a = f_.coefficients;
  switch (f_.kind) {
    case FunctionKind::kConstant: return order == 0 ? a[0] : 0.0;
    case FunctionKind::kLinear: return order == 0 ? a[0] * x + a[1] : order == 1 ? a[0] : 0.0;
    case FunctionKind::kPolynomial: return polynomial(a, x, order);
    case FunctionKind::kSine: {
      // A sin(ωx + φ) + offset; the k-th derivative is A ω^k sin(ωx + φ + kπ/2).
      const double v = a[0] * std::pow(a[1], order) * std::sin(a[1] * x + a[2] + order * M_PI / 2);
      return order == 0 ? v + a[3] : v;
    }
    case FunctionKind::kMultiplier: return a[0] * (*inner_)(x, order);
    case FunctionKind::kSimmSpline:
    case FunctionKind::kNaturalCubicSpline: return spline(x, order);
    case FunctionKind::kGcvSpline:
      return order == 0 ? gcv_->value(x) : order > gcv_->degree() ? 0.0 : gcv_->derivative(x, order);
  }
  return 0.0;
}

}  // namespace ahtsim::numerics
