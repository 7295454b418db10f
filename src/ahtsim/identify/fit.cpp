#include "ahtsim/identify/fit.h"

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>

#include <ceres/ceres.h>

#include "ahtsim/error.h"
#include "ahtsim/identify/finite_difference.h"
#include "ahtsim/identify/parallel.h"

namespace ahtsim::identify {
namespace {

// One parameter block of size p, m residuals; Jacobians by parallel finite differences.
class FiniteDifferenceCost final : public ceres::CostFunction {
 public:
  FiniteDifferenceCost(const ResidualFunction& f, FiniteDifferenceOptions fd, std::atomic<long>& evaluations)
      : f_(f), fd_(std::move(fd)), evaluations_(evaluations) {
    set_num_residuals(f.residual_count());
    mutable_parameter_block_sizes()->push_back(f.parameter_count());
  }

  // Ceres evaluates an accepted point twice (residuals, then with the Jacobian) and may ask
  // for the Jacobian at the same point again after a rejected step: the last point's
  // residuals and Jacobian are kept, so no simulation runs twice.
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int p = f_.parameter_count(), m = f_.residual_count();
    const std::vector<double> theta(parameters[0], parameters[0] + p);
    std::lock_guard<std::mutex> lock(cache_mutex_);
    if (theta != cached_theta_) {
      cached_theta_ = theta;
      cached_ok_ = false;
      cached_jacobian_ok_ = false;
      cached_r_.assign(m, 0.0);
      ++evaluations_;
      cached_ok_ = f_.evaluate(theta, cached_r_);
    }
    if (!cached_ok_) return false;
    std::copy(cached_r_.begin(), cached_r_.end(), residuals);
    if (jacobians && jacobians[0]) {
      if (!cached_jacobian_ok_) {
        evaluations_ += fd_.central ? 2 * p : p;
        if (!finite_difference_jacobian(f_, theta, cached_r_, fd_, cached_J_)) return false;
        cached_jacobian_ok_ = true;
      }
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], m, p) = cached_J_;
    }
    return true;
  }

 private:
  const ResidualFunction& f_;
  FiniteDifferenceOptions fd_;
  std::atomic<long>& evaluations_;
  mutable std::mutex cache_mutex_;
  mutable std::vector<double> cached_theta_, cached_r_;
  mutable Eigen::MatrixXd cached_J_;
  mutable bool cached_ok_ = false, cached_jacobian_ok_ = false;
};

class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(const FitProgress& progress, int start) : progress_(progress), start_(start) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (progress_) progress_(start_, s.iteration, 2 * s.cost);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FitProgress& progress_;
  int start_;
};

StartResult fit_one(const ResidualFunction& f, const std::vector<double>& start, const std::vector<double>& lower,
                    const std::vector<double>& upper, const FitOptions& s, ThreadBudget& budget, int index,
                    const FitProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  StartResult out;
  out.start = start;
  std::vector<double> theta = start;
  std::atomic<long> evaluations{0};
  FiniteDifferenceOptions fd{s.central_differences, s.relative_step, lower, upper, 1, &budget};
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(new FiniteDifferenceCost(f, fd, evaluations), nullptr, theta.data());
  for (size_t j = 0; j < theta.size(); ++j) {
    problem.SetParameterLowerBound(theta.data(), static_cast<int>(j), lower[j]);
    problem.SetParameterUpperBound(theta.data(), static_cast<int>(j), upper[j]);
  }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = s.max_iterations;
  so.function_tolerance = s.function_tolerance;
  so.parameter_tolerance = s.parameter_tolerance;
  so.gradient_tolerance = s.gradient_tolerance;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ProgressCallback cb(progress, index);
  so.callbacks.push_back(&cb);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.fitted = theta;
  out.initial_objective = 2 * summary.initial_cost;
  out.objective = 2 * summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.termination = summary.message;
  if (summary.termination_type == ceres::FAILURE) out.objective = std::numeric_limits<double>::infinity();
  out.evaluations = evaluations;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

FitResult fit_least_squares(const ResidualFunction& f, const std::vector<std::vector<double>>& starts,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const FitOptions& settings, const FitProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  FitResult out;
  out.threads = resolve_threads(settings.threads);
  const int n = static_cast<int>(starts.size());
  // The starts take min(starts, threads) threads; the rest, and every thread whose worker has
  // run out of starts, are lent to the running starts' Jacobians (identify/parallel.h).
  const int concurrent = std::max(1, std::min(n, out.threads));
  ThreadBudget budget(out.threads, out.threads - concurrent);
  out.starts.resize(n);
  std::mutex progress_mutex;
  FitProgress locked = progress ? FitProgress([&](int s, int i, double F) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(s, i, F);
  }) : FitProgress();
  parallel_for(n, concurrent, [&](int s) {
    out.starts[s] = fit_one(f, starts[s], lower, upper, settings, budget, s, locked);
  }, &budget);
  for (int s = 1; s < n; ++s)
    if (out.starts[s].objective < out.starts[out.best].objective) out.best = s;
  const std::vector<double>& best = out.starts[out.best].fitted;
  out.residuals.resize(f.residual_count());
  if (!std::isfinite(out.starts[out.best].objective) || !f.evaluate(best, out.residuals))
    throw Error("identification: no start could be evaluated (" + out.starts[out.best].termination + ")");
  FiniteDifferenceOptions fd{settings.central_differences, settings.relative_step, lower, upper, out.threads};
  if (!finite_difference_jacobian(f, best, out.residuals, fd, out.jacobian))
    throw Error("identification: the Jacobian at the optimum could not be evaluated");
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ahtsim::identify
