// Fit metrics (SPEC §9, Eqs. 3.3–3.5, 4.9) and identifiability (Eq. 5.3) on hand-computed
// small cases.
#include "ahtsim/identify/fit_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/identify/identifiability.h"

namespace ahtsim::identify {
namespace {

TEST(FitMetrics, HandComputedChannel) {
  // differences 0, 0, 0, 2 → MSE 1; measured range 3; peaks 5 vs 3.
  const ChannelMetrics m = channel_metrics({0, 1, 2, 5}, {0, 1, 2, 3});
  EXPECT_DOUBLE_EQ(m.rmse, 1.0);
  EXPECT_NEAR(m.nrmse_percent, 100.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.peak_difference_percent, 200.0 / 3.0, 1e-12);
  // Peaks are of |y|: a negative extreme counts.
  const ChannelMetrics n = channel_metrics({-4, 0}, {-2, 1});
  EXPECT_NEAR(n.peak_difference_percent, 100.0, 1e-12);
  EXPECT_NEAR(n.rmse, std::sqrt((4.0 + 1.0) / 2.0), 1e-12);
  EXPECT_THROW(channel_metrics({1, 2}, {1}), Error);
  EXPECT_THROW(channel_metrics({}, {}), Error);
}

TEST(FitMetrics, MarkerRmseIsEq49) {
  // F = 24 m² over 2 frames of 6 markers → √(24/12).
  EXPECT_DOUBLE_EQ(marker_rmse(24.0, 2), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(marker_rmse(8.0, 1, 2), 2.0);
}

TEST(Identifiability, DiagonalCase) {
  // J = [[1, 0], [0, 2], [0, 0]] → H = 2 JᵀJ = diag(2, 8): det 16, λmin/λmax 1/4, M-opt 1.
  Eigen::MatrixXd J(3, 2);
  J << 1, 0, 0, 2, 0, 0;
  const Identifiability a = assess_identifiability(J, {1, 1, 1}, {2.0, 0.5});
  EXPECT_NEAR(a.d_optimality, 16.0, 1e-12);
  EXPECT_NEAR(a.condition, 0.25, 1e-12);
  EXPECT_NEAR(a.m_optimality, 1.0, 1e-12);
  // Relative parameters: D H D = diag(2·4, 8·0.25) = diag(8, 2).
  EXPECT_NEAR(a.d_optimality_relative, 16.0, 1e-12);
  EXPECT_NEAR(a.condition_relative, 0.25, 1e-12);
  // s² = F/(m − p) = 3; C = 3 (JᵀJ)⁻¹ = diag(3, 3/4).
  EXPECT_NEAR(a.residual_variance, 3.0, 1e-12);
  EXPECT_NEAR(a.standard_errors[0], std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a.standard_errors[1], std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(a.ci95_upper[0] - a.ci95_lower[0], 2 * 1.96 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a.correlation(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(a.correlation(1, 1), 1.0, 1e-12);
}

TEST(Identifiability, CorrelatedCase) {
  // JᵀJ = [[1, 1], [1, 2]]: H = 2 JᵀJ, det H = 4, eigenvalues of JᵀJ (3 ± √5)/2,
  // H̃ = [[1, 1/√2], [1/√2, 1]] → det 1/2; (JᵀJ)⁻¹ = [[2, −1], [−1, 1]] → correlation −1/√2.
  Eigen::MatrixXd J(3, 2);
  J << 1, 1, 0, 1, 0, 0;
  const Identifiability a = assess_identifiability(J, {0.5, -0.5, 0.0}, {1.0, 1.0});
  EXPECT_NEAR(a.d_optimality, 4.0, 1e-12);
  EXPECT_NEAR(a.condition, (3 - std::sqrt(5.0)) / (3 + std::sqrt(5.0)), 1e-12);
  EXPECT_NEAR(a.m_optimality, 0.5, 1e-12);
  EXPECT_NEAR(a.correlation(0, 1), -1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(a.residual_variance, 0.5, 1e-12);
  EXPECT_NEAR(a.standard_errors[0], std::sqrt(0.5 * 2), 1e-12);
}

TEST(Identifiability, RankDeficientJacobianGivesInfiniteIntervals) {
  Eigen::MatrixXd J(3, 2);
  J << 1, 2, 2, 4, 3, 6;  // column 2 = 2 × column 1
  const Identifiability a = assess_identifiability(J, {0.1, 0.1, 0.1}, {1.0, 1.0});
  EXPECT_NEAR(a.condition, 0.0, 1e-12);
  EXPECT_NEAR(a.m_optimality, 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(a.standard_errors[0]));
  EXPECT_THROW(assess_identifiability(Eigen::MatrixXd(2, 2), {0, 0}, {1, 1}), Error);  // m ≤ p
}

}  // namespace
}  // namespace ahtsim::identify
