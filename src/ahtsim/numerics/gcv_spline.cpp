#include "ahtsim/numerics/gcv_spline.h"

#include <fmt/format.h>

#include <cmath>

#include <SimTKmath.h>

#include "ahtsim/error.h"

namespace ahtsim {

struct GcvSpline::Impl {
  SimTK::Spline_<SimTK::Real> spline;
};

GcvSpline::GcvSpline(const std::vector<double>& t, const std::vector<double>& y, int degree,
                     double error_variance) {
  if (degree < 1 || degree % 2 == 0)
    throw Error(fmt::format("GCV spline: degree {} must be a positive odd number", degree));
  if (t.size() != y.size())
    throw Error(fmt::format("GCV spline: {} times for {} values", t.size(), y.size()));
  if (t.size() < static_cast<size_t>(degree) + 1)
    throw Error(fmt::format("GCV spline: {} points, at least {} needed for degree {}", t.size(), degree + 1, degree));
  if (!(error_variance >= 0) || !std::isfinite(error_variance))
    throw Error(fmt::format("GCV spline: error variance {} must be ≥ 0", error_variance));
  SimTK::Vector x(static_cast<int>(t.size())), v(static_cast<int>(t.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      throw Error(fmt::format("GCV spline: point {} ({}, {}) is not finite", i + 1, t[i], y[i]));
    if (i > 0 && !(t[i] > t[i - 1]))
      throw Error(fmt::format("GCV spline: time {} at point {} does not increase", t[i], i + 1));
    x[static_cast<int>(i)] = t[i];
    v[static_cast<int>(i)] = y[i];
  }
  impl_ = std::make_unique<Impl>(
      Impl{SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(degree, x, v, error_variance).getSpline()});
  first_ = t.front();
  last_ = t.back();
}

GcvSpline::~GcvSpline() = default;
GcvSpline::GcvSpline(GcvSpline&&) noexcept = default;
GcvSpline& GcvSpline::operator=(GcvSpline&&) noexcept = default;

double GcvSpline::value(double t) const { return impl_->spline.calcValue(t); }
double GcvSpline::derivative(double t, int order) const { return impl_->spline.calcDerivative(order, t); }

Resampled resample_uniform(const std::vector<double>& times, const std::vector<std::vector<double>>& columns,
                           double step_s) {
  if (!(step_s > 0)) throw Error(fmt::format("resampling: step {} s must be positive", step_s));
  Resampled out;
  const double t0 = times.front(), t1 = times.back();
  const size_t n = static_cast<size_t>(std::floor((t1 - t0) / step_s * (1 + 1e-12))) + 1;
  for (size_t k = 0; k < n; ++k) out.times.push_back(t0 + static_cast<double>(k) * step_s);
  for (const auto& c : columns) {
    const GcvSpline s(times, c);
    std::vector<double> v;
    for (double t : out.times) v.push_back(s.value(t));
    out.columns.push_back(std::move(v));
  }
  return out;
}

}  // namespace ahtsim
