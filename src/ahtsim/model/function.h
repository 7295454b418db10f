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
  kGcvSpline,           ///< OpenSim's GCVSpline (Woltring's GCVSPL spline of degree 2·half_order − 1):
                        ///< x, y (data points), coefficients (the fitted spline's control-point
                        ///< values, as the file gives them; may be empty), half_order,
                        ///< error_variance, weights — see numerics/scalar_function.h for which
                        ///< of them define the function
};

struct ScalarFunction {
  FunctionKind kind = FunctionKind::kConstant;
  std::vector<double> coefficients{0.0};
  std::vector<double> x;  ///< spline abscissae (strictly increasing)
  std::vector<double> y;  ///< spline ordinates
  std::vector<ScalarFunction> inner;  ///< the scaled function of a multiplier (one element)
  // GCVSpline only (OpenSim's properties of the same names, kept for a lossless export):
  int half_order = 0;           ///< 1 linear, 2 cubic, 3 quintic, 4 heptic
  double error_variance = 0.0;  ///< 0: interpolate; > 0: smooth for that variance; < 0: by GCV
  std::vector<double> weights;  ///< as given (OpenSim 4 fits without them: SplineFitter takes none)

  static ScalarFunction constant(double value) {
    ScalarFunction f;
    f.coefficients = {value};
    return f;
  }
  static ScalarFunction linear(double slope, double intercept) {
    ScalarFunction f;
    f.kind = FunctionKind::kLinear;
    f.coefficients = {slope, intercept};
    return f;
  }
};

bool operator==(const ScalarFunction& a, const ScalarFunction& b);
inline bool operator!=(const ScalarFunction& a, const ScalarFunction& b) { return !(a == b); }

}  // namespace ahtsim
