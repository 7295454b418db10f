#pragma once
// Evaluation of a ScalarFunction (model/function.h) and of its first and second
// derivatives, matching OpenSim's own classes: LinearFunction, PolynomialFunction, Sine,
// MultiplierFunction, Constant, and SimmSpline / NaturalCubicSpline — both of which OpenSim
// implements as the Forsythe–Malcolm–Moler cubic spline (end third derivatives from divided
// differences of the end points; OpenSim's NaturalCubicSpline.cpp uses the same end
// conditions as SimmSpline.cpp, so this is not a "natural" spline despite its name), with
// linear extrapolation by the end slopes outside [x₀, x_{n−1}] (second derivative 0 there).
// The spline's coefficients are computed once, at construction.
#include <memory>
#include <vector>

#include "ahtsim/model/function.h"

namespace ahtsim::numerics {

class FunctionEvaluator {
 public:
  /// Throws ahtsim::Error for an ill-formed function (e.g. a spline with < 2 points,
  /// abscissae not increasing, a multiplier without its function).
  explicit FunctionEvaluator(const ScalarFunction& f);
  /// f(x) (order 0), f′(x) (order 1) or f″(x) (order 2); higher orders of a spline are 0.
  double operator()(double x, int derivative_order = 0) const;

 private:
  ScalarFunction f_;
  std::vector<double> b_, c_, d_;  ///< spline polynomial coefficients per interval
  std::unique_ptr<FunctionEvaluator> inner_;
  double spline(double x, int order) const;
};

}  // namespace ahtsim::numerics
