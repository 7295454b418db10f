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
  // Two evaluation slots per parameter (a, b); a slot at θ reuses r0 and is not evaluated.
  std::vector<std::vector<double>> r(static_cast<size_t>(2 * p));
  std::vector<int> slots;
  for (int k = 0; k < 2 * p; ++k)
    if ((k % 2 == 0 ? plan[k / 2].a : plan[k / 2].b) != theta[k / 2]) slots.push_back(k);
  const int n = static_cast<int>(slots.size());
  const int borrowed = o.budget ? o.budget->borrow(n - std::max(1, o.threads)) : 0;
  std::atomic<bool> ok{true};
  parallel_for(n, std::max(1, o.threads) + borrowed, [&](int i) {
    const int k = slots[i], j = k / 2;
    std::vector<double> t = theta;
    t[j] = k % 2 == 0 ? plan[j].a : plan[j].b;
    r[k].resize(m);
    if (!f.evaluate(t, r[k])) ok = false;
  });
  if (o.budget) o.budget->give_back(borrowed);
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
