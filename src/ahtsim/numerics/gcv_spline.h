#pragma once
// Woltring's generalized cross-validatory spline (GCVSPL; Woltring 1986, Adv. Eng. Softw.
// 8:104–113), through Simbody's own port of it (SimTK::SplineFitter / GCVSPLUtil, Debian
// libsimbody), as OpenSim's GCVSpline and GCVSplineSet use it.
//
// OpenSim's InverseDynamicsTool builds `GCVSplineSet(5, coordinates)`: a quintic (degree 5,
// half-order m = 3) spline per column with the default error variance 0, which OpenSim
// documents as "fit the data points exactly — no smoothing" (GCVSpline.cpp). Here:
// SplineFitter::fitFromErrorVariance(degree, t, y, variance) — GCVSPL mode 3 — with the same
// degree and variance. The natural spline of order 2m has its derivatives of order m … 2m − 2
// zero at both ends (s''' = s'''' = 0 for the quintic). Its first and second derivatives give
// q̇ and q̈.
//
// Storage::resample (used by Storage::lowpassIIR when the times are not exactly equally
// spaced) evaluates the same quintic spline on an equally spaced grid: see resample_uniform.
#include <memory>
#include <vector>

namespace ahtsim {

class GcvSpline {
 public:
  /// Throws ahtsim::Error for fewer than degree + 1 points, times not strictly increasing,
  /// non-finite data, an even or non-positive degree, or a negative variance.
  GcvSpline(const std::vector<double>& times, const std::vector<double>& values, int degree = 5,
            double error_variance = 0.0);
  ~GcvSpline();
  /// SplineFitter::fitFromGCV(degree, t, y) — GCVSPL mode 2, the smoothing chosen by
  /// minimising the generalized cross-validation function (OpenSim's GCVSpline with a
  /// negative error_variance). Same checks as the constructor.
  static GcvSpline fit_by_cross_validation(const std::vector<double>& times, const std::vector<double>& values,
                                           int degree);
  /// The spline SimTK::Spline_(degree, x, c) of already fitted GCVSPL coefficients c
  /// (Simbody's "control point values", which are what OpenSim's GCVSpline stores as
  /// <coefficients>). Throws ahtsim::Error for sizes that differ, fewer than degree + 1
  /// knots, knots not strictly increasing, non-finite numbers or a bad degree.
  static GcvSpline from_control_points(const std::vector<double>& knots, const std::vector<double>& control_values,
                                       int degree);
  GcvSpline(GcvSpline&&) noexcept;
  GcvSpline& operator=(GcvSpline&&) noexcept;

  /// s(t). Throws ahtsim::Error for t outside [first_time(), last_time()]: Simbody's GCVSPL
  /// evaluation (GCVSPLUtil::splder) is defined on the knots' span only and asserts — which
  /// aborts the process in Debian's build, assertions on — anywhere else.
  double value(double t) const;
  /// d^order s / dt^order (order ≥ 1); same domain.
  double derivative(double t, int order) const;
  /// The spline's GCVSPL coefficients (SimTK::Spline_::getControlPointValues).
  std::vector<double> control_point_values() const;
  int degree() const { return degree_; }
  double first_time() const { return first_; }
  double last_time() const { return last_; }

 private:
  struct Impl;
  GcvSpline() = default;
  void check_domain(double t) const;
  std::unique_ptr<Impl> impl_;
  double first_ = 0, last_ = 0;
  int degree_ = 0;
};

/// `times` and `columns` resampled on t_0 + k·step (k = 0 … while ≤ t_last) by the quintic
/// GCV spline of each column (OpenSim Storage::resample(step, 5)).
struct Resampled {
  std::vector<double> times;
  std::vector<std::vector<double>> columns;
};
Resampled resample_uniform(const std::vector<double>& times,
                           const std::vector<std::vector<double>>& columns, double step_s);

}  // namespace ahtsim
