#include "ahtsim/identify/identifiability.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "ahtsim/error.h"

namespace ahtsim::identify {
namespace {

struct Conditioning {
  double det, condition;
  std::vector<double> eigenvalues;
};

Conditioning conditioning(const Eigen::MatrixXd& H) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  const Eigen::VectorXd ev = es.eigenvalues();  // ascending
  Conditioning c;
  c.det = H.determinant();
  c.condition = ev(ev.size() - 1) > 0 ? std::max(0.0, ev(0)) / ev(ev.size() - 1) : 0.0;
  c.eigenvalues.assign(ev.data(), ev.data() + ev.size());
  return c;
}

}  // namespace

Identifiability assess_identifiability(const Eigen::MatrixXd& J, const std::vector<double>& r,
                                       const std::vector<double>& theta) {
  const long m = J.rows(), p = J.cols();
  if (p == 0 || m <= p || static_cast<long>(r.size()) != m || static_cast<long>(theta.size()) != p)
    throw Error("identifiability: need more residuals than parameters and matching sizes (m = " + std::to_string(m) +
                ", p = " + std::to_string(p) + ")");
  Identifiability out;
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::MatrixXd H = 2.0 * JtJ;
  const Conditioning raw = conditioning(H);
  out.d_optimality = raw.det;
  out.condition = raw.condition;
  out.eigenvalues = raw.eigenvalues;
  Eigen::MatrixXd Hn(p, p);
  for (long i = 0; i < p; ++i)
    for (long j = 0; j < p; ++j) Hn(i, j) = H(i, j) / std::sqrt(H(i, i) * H(j, j));
  out.m_optimality = Hn.determinant();
  Eigen::VectorXd scale(p);
  for (long j = 0; j < p; ++j) scale(j) = std::abs(theta[j]) > 0 ? std::abs(theta[j]) : 1.0;
  const Conditioning rel = conditioning(scale.asDiagonal() * H * scale.asDiagonal());
  out.d_optimality_relative = rel.det;
  out.condition_relative = rel.condition;

  double F = 0;
  for (double v : r) F += v * v;
  out.residual_variance = F / static_cast<double>(m - p);
  // (JᵀJ)⁻¹ through the eigen-decomposition of the relative-parameter matrix D JᵀJ D
  // (D = diag |θ̂|), so that parameters of very different magnitude (K_cont ~ 1e5 Pa beside
  // k ~ 0.3 N·m) do not look singular, and a truly rank-deficient JᵀJ shows as infinite
  // variance along its null direction instead of garbage.
  const Eigen::MatrixXd JtJs = scale.asDiagonal() * JtJ * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJs);
  const double tiny = es.eigenvalues().maxCoeff() * 1e-12;
  Eigen::MatrixXd Cs = Eigen::MatrixXd::Zero(p, p);
  bool singular = false;
  for (long k = 0; k < p; ++k) {
    if (es.eigenvalues()(k) <= tiny) { singular = true; continue; }
    Cs += es.eigenvectors().col(k) * es.eigenvectors().col(k).transpose() / es.eigenvalues()(k);
  }
  const Eigen::MatrixXd C = out.residual_variance * (scale.asDiagonal() * Cs * scale.asDiagonal());
  const double inf = std::numeric_limits<double>::infinity();
  out.correlation.resize(p, p);
  for (long j = 0; j < p; ++j) {
    const double se = singular ? inf : std::sqrt(C(j, j));
    out.standard_errors.push_back(se);
    out.ci95_lower.push_back(theta[j] - 1.96 * se);
    out.ci95_upper.push_back(theta[j] + 1.96 * se);
    for (long i = 0; i < p; ++i)
      out.correlation(i, j) = singular ? std::nan("") : C(i, j) / std::sqrt(C(i, i) * C(j, j));
  }
  return out;
}

}  // namespace ahtsim::identify
