#pragma once
// Evaluation of a ScalarFunction (model/function.h) and of its first and second
// derivatives, matching OpenSim's own classes: LinearFunction, PolynomialFunction, Sine,
// MultiplierFunction, Constant, and SimmSpline / NaturalCubicSpline — both of which OpenSim
// implements as the Forsythe–Malcolm–Moler cubic spline (end third derivatives from divided
// differences of the end points; OpenSim's NaturalCubicSpline.cpp uses the same end
// conditions as SimmSpline.cpp, so this is not a "natural" spline despite its name), with
// linear extrapolation by the end slopes outside [x₀, x_{n−1}] (second derivative 0 there).
// The spline's coefficients are computed once, at construction.
//
// GCVSpline is evaluated as OpenSim evaluates it, by Simbody's port of Woltring's GCVSPL
// (numerics/gcv_spline.h), never by code of ahtsim's own:
//  - with data points y (OpenSim 4 files): OpenSim 4's GCVSpline::createSimTKFunction refits
//    the spline of degree 2·half_order − 1 from x and y on every model build —
//    SplineFitter::fitFromErrorVariance(degree, x, y, error_variance), or fitFromGCV when
//    error_variance < 0 — and overwrites <coefficients> with the fit's control-point values;
//    the stored coefficients and weights are not used (SplineFitter takes no weights).
//  - without y (the layout of older OpenSim versions, whose GCVSpline kept only x and the
//    fitted coefficients and evaluated them with GCVSPL's SPLDER): the spline
//    SimTK::Spline_(degree, x, coefficients), which evaluates them with the same SPLDER.
// Outside [x₀, x_{n−1}] evaluation is an ahtsim::Error: Simbody's spline is defined on the
// knots' span only (it asserts elsewhere; OpenSim's release build evaluates it anyway, the
// pre-4 GCVSpline returned NaN there). Derivatives above the degree are 0.
#include <memory>
#include <vector>

#include "ahtsim/model/function.h"

namespace ahtsim::numerics {

}  // namespace ahtsim::numerics
namespace ahtsim {
class GcvSpline;
}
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
  std::shared_ptr<const GcvSpline> gcv_;
  double spline(double x, int order) const;
};

}  // namespace ahtsim::numerics
