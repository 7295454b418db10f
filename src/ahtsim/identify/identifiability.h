#pragma once
// Identifiability at the optimum (SPEC §9, thesis Eq. 5.3) and approximate confidence
// intervals, from the Jacobian J (m × p) of the residuals r (F = Σ r²):
//   H ≈ 2 JᵀJ (Gauss–Newton Hessian of F);
//   D-optimality det(H) (large = well determined);
//   condition measure λ_min/λ_max of H (0 = ill-conditioned, 1 = ideal);
//   M-optimality det(H̃), H̃_ij = H_ij / √(H_ii H_jj) (1 = no parameter interaction, 0 = two
//   parameters that act as one).
// det(H) and λ_min/λ_max depend on the parameters' units; they are also given for the
// relative parameters θ_j/θ̂_j (J scaled column-wise by |θ̂_j|), which compares parameters of
// different units on one footing. M-optimality is unit-free.
//
// Beyond the thesis: with s² = F / (m − p) the residual variance, the covariance of θ̂ is
// approximately C = s² (JᵀJ)⁻¹ (linearised least squares), its 95 % interval θ̂_j ± 1.96 √C_jj
// (normal approximation), and the correlation C_ij / √(C_ii C_jj). For the phantom's weighted
// objective, s² ≈ 1 when the weights σ are the true noise levels. A singular JᵀJ gives
// infinite intervals and NaN correlations (reported, not hidden).
#include <vector>

#include <Eigen/Core>

namespace ahtsim::identify {

struct Identifiability {
  double d_optimality = 0.0;
  double condition = 0.0;              ///< λ_min / λ_max
  double m_optimality = 0.0;
  double d_optimality_relative = 0.0;  ///< with θ scaled by |θ̂|
  double condition_relative = 0.0;
  std::vector<double> eigenvalues;     ///< of H, ascending
  double residual_variance = 0.0;      ///< s² = F / (m − p)
  std::vector<double> standard_errors;
  std::vector<double> ci95_lower, ci95_upper;
  Eigen::MatrixXd correlation;         ///< p × p
};

/// Throws ahtsim::Error when J is empty or m ≤ p.
Identifiability assess_identifiability(const Eigen::MatrixXd& jacobian, const std::vector<double>& residuals,
                                       const std::vector<double>& theta);

}  // namespace ahtsim::identify
