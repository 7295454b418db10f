#include "ahtsim/identify/finite_difference.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "ahtsim/identify/parallel.h"

namespace ahtsim::identify {

bool finite_difference_jacobian(const ResidualFunction& f, const std::vector<double>& theta,
                                const std::vector<double>& r0, const FiniteDifferenceOptions& o,
                                Eigen::MatrixXd& J) {
  const int p = f.parameter_count(), m = f.residual_count();
  const bool bounded = o.lower.size() == theta.size() && o.upper.size() == theta.size();
  // Per parameter: derivative (r(a) − r(b)) / (a − b), a > b; a point equal to θ reuses r0.
  struct Plan { double a, b; };
  std::vector<Plan> plan(p);
  for (int j = 0; j < p; ++j) {
    const double scale = bounded ? 1e-3 * (o.upper[j] - o.lower[j]) : 1e-3;
    const double h = o.relative_step * std::max(std::abs(theta[j]), scale);
    Plan& q = plan[j];
    q = o.central ? Plan{theta[j] + h, theta[j] - h} : Plan{theta[j] + h, theta[j]};
    if (bounded && q.a > o.upper[j]) q = {theta[j], theta[j] - h};             // backward
    else if (bounded && q.b < o.lower[j]) q = {theta[j] + h, theta[j]};        // forward
  }
  // Two evaluation slots per parameter (a, b); a slot at θ is skipped.
  std::vector<std::vector<double>> r(static_cast<size_t>(2 * p));
  std::atomic<bool> ok{true};
  parallel_for(2 * p, o.threads, [&](int k) {
    const int j = k / 2;
    const double at = k % 2 == 0 ? plan[j].a : plan[j].b;
    if (at == theta[j]) return;
    std::vector<double> t = theta;
    t[j] = at;
    r[k].resize(m);
    if (!f.evaluate(t, r[k])) ok = false;
  });
  if (!ok) return false;
  J.resize(m, p);
  for (int j = 0; j < p; ++j) {
    const std::vector<double>& ra = plan[j].a == theta[j] ? r0 : r[2 * j];
    const std::vector<double>& rb = plan[j].b == theta[j] ? r0 : r[2 * j + 1];
    const double dt = plan[j].a - plan[j].b;
    for (int i = 0; i < m; ++i) J(i, j) = (ra[i] - rb[i]) / dt;
  }
  return true;
}

}  // namespace ahtsim::identify
