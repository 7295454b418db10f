#include "ahtsim/numerics/gcv_spline.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <SimTKmath.h>

#include "ahtsim/error.h"

namespace ahtsim {

struct GcvSpline::Impl {
  SimTK::Spline_<SimTK::Real> spline;
};

namespace {

// The checks shared by every way of making the spline; returns the points as SimTK vectors.
std::pair<SimTK::Vector, SimTK::Vector> checked_points(const std::vector<double>& t, const std::vector<double>& y,
                                                       int degree, const char* what) {
  if (degree < 1 || degree % 2 == 0)
    throw Error(fmt::format("GCV spline: degree {} must be a positive odd number", degree));
  if (t.size() != y.size()) throw Error(fmt::format("GCV spline: {} times for {} {}", t.size(), y.size(), what));
  if (t.size() < static_cast<size_t>(degree) + 1)
    throw Error(fmt::format("GCV spline: {} points, at least {} needed for degree {}", t.size(), degree + 1, degree));
  SimTK::Vector x(static_cast<int>(t.size())), v(static_cast<int>(t.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i]))
      throw Error(fmt::format("GCV spline: point {} ({}, {}) is not finite", i + 1, t[i], y[i]));
    if (i > 0 && !(t[i] > t[i - 1]))
      throw Error(fmt::format("GCV spline: time {} at point {} does not increase", t[i], i + 1));
    x[static_cast<int>(i)] = t[i];
    v[static_cast<int>(i)] = y[i];
  }
  return {x, v};
}

}  // namespace

GcvSpline::GcvSpline(const std::vector<double>& t, const std::vector<double>& y, int degree,
                     double error_variance) {
  if (!(error_variance >= 0) || !std::isfinite(error_variance))
    throw Error(fmt::format("GCV spline: error variance {} must be ≥ 0", error_variance));
  const auto [x, v] = checked_points(t, y, degree, "values");
  impl_ = std::make_unique<Impl>(
      Impl{SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(degree, x, v, error_variance).getSpline()});
  first_ = t.front();
  last_ = t.back();
  degree_ = degree;
}

GcvSpline GcvSpline::fit_by_cross_validation(const std::vector<double>& t, const std::vector<double>& y, int degree) {
  const auto [x, v] = checked_points(t, y, degree, "values");
  GcvSpline s;
  s.impl_ = std::make_unique<Impl>(Impl{SimTK::SplineFitter<SimTK::Real>::fitFromGCV(degree, x, v).getSpline()});
  s.first_ = t.front();
  s.last_ = t.back();
  s.degree_ = degree;
  return s;
}

GcvSpline GcvSpline::from_control_points(const std::vector<double>& knots, const std::vector<double>& c, int degree) {
  const auto [x, v] = checked_points(knots, c, degree, "coefficients");
  GcvSpline s;
  s.impl_ = std::make_unique<Impl>(Impl{SimTK::Spline_<SimTK::Real>(degree, x, v)});
  s.first_ = knots.front();
  s.last_ = knots.back();
  s.degree_ = degree;
  return s;
}

std::vector<double> GcvSpline::control_point_values() const {
  const SimTK::Vector& c = impl_->spline.getControlPointValues();
  std::vector<double> out(static_cast<size_t>(c.size()));
  for (int i = 0; i < c.size(); ++i) out[static_cast<size_t>(i)] = c[i];
  return out;
}

GcvSpline::~GcvSpline() = default;
GcvSpline::GcvSpline(GcvSpline&&) noexcept = default;
GcvSpline& GcvSpline::operator=(GcvSpline&&) noexcept = default;

void GcvSpline::check_domain(double t) const {
  if (!(t >= first_ && t <= last_))
    throw Error(fmt::format("GCV spline evaluated at {} outside its knots [{}, {}] (Simbody's spline is defined there only)",
                            t, first_, last_));
}

double GcvSpline::value(double t) const {
  check_domain(t);
  return impl_->spline.calcValue(t);
}

double GcvSpline::derivative(double t, int order) const {
  check_domain(t);
  return impl_->spline.calcDerivative(order, t);
}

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
    for (double t : out.times) v.push_back(s.value(std::min(t, t1)));  // the last time may pass t1 by a rounding error
    out.columns.push_back(std::move(v));
  }
  return out;
}

}  // namespace ahtsim
