#pragma once
// Bounded nonlinear least squares from several starts (SPEC §9; the thesis used MATLAB's
// trust-region-reflective lsqnonlin): Ceres Solver's trust-region Levenberg–Marquardt with
// parameter bounds (Problem::SetParameterLowerBound / UpperBound), the residuals given per
// sample so that Ceres sees the structure, and the Jacobian filled by parallel finite
// differences (identify/finite_difference.h) through Ceres's analytic-Jacobian interface
// (ceres::CostFunction). Ceres's own numeric differentiation would evaluate the parameters
// one after another on one thread; here each perturbed simulation runs on its own core.
//
// Threads: the starts run concurrently, min(starts, threads) at a time, and each start's
// finite-difference Jacobian borrows the threads no start is using — the spare ones from the
// outset and those of workers that have run out of starts — up to a fair share of
// ⌈threads / running starts⌉ per Jacobian (identify/parallel.h ThreadBudget). So the last
// starts' Jacobians use the threads the finished starts freed. The results do not depend
// on the number of threads: every evaluation is the same simulation wherever it runs.
//
// Stopping (Ceres): |ΔF|/F < function_tolerance, or |Δθ| < parameter_tolerance (|θ| +
// parameter_tolerance), or max|gradient| < gradient_tolerance, or max_iterations.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ahtsim/identify/identification.h"
#include "ahtsim/identify/residual_function.h"

namespace ahtsim::identify {

struct StartResult {
  std::vector<double> start;
  std::vector<double> fitted;
  double initial_objective = 0.0;  ///< F = Σ r² at the start
  double objective = 0.0;          ///< F = Σ r² at the fitted values
  int iterations = 0;
  long evaluations = 0;            ///< forward simulations (residuals and Jacobians)
  bool converged = false;          ///< Ceres reported CONVERGENCE
  std::string termination;         ///< Ceres's message
  double wall_time_s = 0.0;
};

struct FitResult {
  std::vector<StartResult> starts;
  int best = 0;                      ///< index of the start with the lowest objective
  std::vector<double> residuals;     ///< at the best fit
  Eigen::MatrixXd jacobian;          ///< m × p at the best fit (same finite differences)
  int threads = 1;
  double wall_time_s = 0.0;
  const StartResult& best_start() const { return starts[best]; }
};

/// Progress: (start index, iteration, objective) after each iteration of any start.
using FitProgress = std::function<void(int, int, double)>;

/// Fits from each start in `starts` (each of size p) within [lower, upper]. Throws
/// ahtsim::Error when no start could be evaluated.
FitResult fit_least_squares(const ResidualFunction& f, const std::vector<std::vector<double>>& starts,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const FitOptions& settings, const FitProgress& progress = nullptr);

}  // namespace ahtsim::identify
