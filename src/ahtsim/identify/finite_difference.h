#pragma once
// The Jacobian J_ij = ∂r_i/∂θ_j of a ResidualFunction by finite differences, one
// evaluation (a full forward simulation) per perturbed parameter, the evaluations running in
// parallel (identify/parallel.h).
//
// Step: h_j = relative_step · max(|θ_j|, 1e-3 · (upper_j − lower_j)). Central differences
// (r(θ + h e_j) − r(θ − h e_j)) / 2h, error O(h²), cost 2p evaluations; forward differences
// (r(θ + h e_j) − r(θ)) / h, error O(h), cost p. A perturbation that would leave the bounds is
// mirrored to the other side (a one-sided difference), so no evaluation leaves [lower, upper].
// The evaluations run on `threads` threads plus those borrowed from `budget` for this call;
// the result does not depend on how many.
#include <Eigen/Core>
#include <vector>

#include "ahtsim/identify/residual_function.h"

namespace ahtsim::identify {

class ThreadBudget;

struct FiniteDifferenceOptions {
  bool central = true;
  double relative_step = 1e-3;
  std::vector<double> lower, upper;  ///< bounds (empty: unbounded, scale 1)
  int threads = 1;                   ///< threads of its own (the caller's included)
  ThreadBudget* budget = nullptr;    ///< idle threads to borrow besides (identify/parallel.h)
};

/// J (m × p) at θ with r0 = r(θ). Returns false when an evaluation failed.
bool finite_difference_jacobian(const ResidualFunction& f, const std::vector<double>& theta,
                                const std::vector<double>& r0, const FiniteDifferenceOptions& options,
                                Eigen::MatrixXd& jacobian);

}  // namespace ahtsim::identify
