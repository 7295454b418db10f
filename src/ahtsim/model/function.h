#pragma once
// A function of one argument as OpenSim's model files give them (the TransformAxis function
// of a CustomJoint, a coordinate's prescribed_function). Plain data; the evaluator is
// numerics/scalar_function.h.
#include <vector>

namespace ahtsim {

enum class FunctionKind {
  kConstant,            ///< coefficients = {value}
  kLinear,              ///< coefficients = {slope, intercept} (OpenSim LinearFunction order)
  kPolynomial,          ///< coefficients from the highest power down (OpenSim/Simbody order)
  kSimmSpline,          ///< x, y: OpenSim's SimmSpline (cubic, Forsythe–Malcolm–Moler end conditions)
  kNaturalCubicSpline,  ///< x, y: OpenSim's NaturalCubicSpline (same end conditions as SimmSpline in OpenSim's code)
  kMultiplier,          ///< coefficients = {scale}, inner = {function}: scale · f(x)
  kSine,                ///< coefficients = {amplitude, omega (rad per unit), phase (rad), offset}
};

struct ScalarFunction {
  FunctionKind kind = FunctionKind::kConstant;
  std::vector<double> coefficients{0.0};
  std::vector<double> x;  ///< spline abscissae (strictly increasing)
  std::vector<double> y;  ///< spline ordinates
  std::vector<ScalarFunction> inner;  ///< the scaled function of a multiplier (one element)

  static ScalarFunction constant(double value) { return {FunctionKind::kConstant, {value}, {}, {}, {}}; }
  static ScalarFunction linear(double slope, double intercept) {
    return {FunctionKind::kLinear, {slope, intercept}, {}, {}, {}};
  }
};

bool operator==(const ScalarFunction& a, const ScalarFunction& b);
inline bool operator!=(const ScalarFunction& a, const ScalarFunction& b) { return !(a == b); }

}  // namespace ahtsim
