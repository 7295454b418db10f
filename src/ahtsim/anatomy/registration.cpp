#include "ahtsim/anatomy/registration.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/anatomy/nearest_vertex.h"
#include "ahtsim/error.h"
#include "ahtsim/numerics/euler_xyz.h"

namespace ahtsim::anatomy {

Eigen::Vector3d RegistrationResult::xyz_euler_rad() const {
  return numerics::xyz_body_fixed_from_rotation(transform.linear());
}

Eigen::Isometry3d placement_from_translation_euler(const Eigen::Vector3d& translation_m, const Eigen::Vector3d& xyz_euler_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = numerics::rotation_from_xyz_body_fixed(xyz_euler_rad);
  T.translation() = translation_m;
  return T;
}

void IcpOptions::validate() const {
  if (max_iterations < 1) throw Error(fmt::format("ICP: max_iterations {} must be at least 1", max_iterations));
  if (!(step_tolerance_m >= 0)) throw Error(fmt::format("ICP: step_tolerance_m {} must be >= 0", step_tolerance_m));
  if (!(keep_fraction > 0 && keep_fraction <= 1)) throw Error(fmt::format("ICP: keep_fraction {} must lie in (0, 1]", keep_fraction));
  if (!(max_pair_distance_m > 0)) throw Error(fmt::format("ICP: max_pair_distance_m {} must be > 0", max_pair_distance_m));
  if (!(std::isnan(acceptable_rms_m) || acceptable_rms_m > 0))
    throw Error(fmt::format("ICP: acceptable_rms_m {} must be > 0 (or NaN for the default)", acceptable_rms_m));
  if (!(min_normal_agreement >= -1 && min_normal_agreement <= 1))
    throw Error(fmt::format("ICP: min_normal_agreement {} must lie in [-1, 1]", min_normal_agreement));
  if (!initial_guess.matrix().allFinite()) throw Error("ICP: the initial guess is not finite");
}

namespace {

Eigen::Isometry3d kabsch(const Eigen::Matrix3Xd& moving, const Eigen::Matrix3Xd& fixed) {
  return Eigen::Isometry3d(Eigen::umeyama(moving, fixed, false));
}

// Pairs of the current iteration: moving vertex k → fixed vertex partner[k], kept or not.
struct Pairs {
  std::vector<Eigen::Index> moving, fixed;  // kept pairs only
  std::vector<double> distance_m;           // kept pairs only
  double rms_m = 0;
};

Pairs closest_pairs(const Eigen::Matrix3Xd& moved, const NearestVertex& tree, const IcpOptions& o) {
  const Eigen::Index n = moved.cols();
  std::vector<NearestVertex::Hit> hit(n);
  for (Eigen::Index k = 0; k < n; ++k) hit[k] = tree.nearest(moved.col(k));
  std::vector<Eigen::Index> order;
  for (Eigen::Index k = 0; k < n; ++k)
    if (hit[k].distance_m <= o.max_pair_distance_m) order.push_back(k);
  const auto keep = std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::ceil(o.keep_fraction * n)));
  if (keep < order.size()) {
    std::nth_element(order.begin(), order.begin() + keep, order.end(),
                     [&](Eigen::Index a, Eigen::Index b) { return hit[a].distance_m < hit[b].distance_m; });
    order.resize(keep);
    std::sort(order.begin(), order.end());
  }
  Pairs p;
  double sum = 0;
  for (Eigen::Index k : order) {
    p.moving.push_back(k);
    p.fixed.push_back(hit[k].index);
    p.distance_m.push_back(hit[k].distance_m);
    sum += hit[k].distance_m * hit[k].distance_m;
  }
  p.rms_m = order.empty() ? 0 : std::sqrt(sum / order.size());
  return p;
}

Eigen::Matrix3Xd columns(const Eigen::Matrix3Xd& m, const std::vector<Eigen::Index>& idx) {
  Eigen::Matrix3Xd out(3, idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i) out.col(i) = m.col(idx[i]);
  return out;
}

// Point-to-plane Gauss–Newton increment: linearised rotation ω about the centroid c of the
// moved points and translation δ, minimising Σ ((p − q)·n + ((p − c) × n)·ω + n·δ)².
Eigen::Isometry3d plane_increment(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& q, const Eigen::Matrix3Xd& n) {
  const Eigen::Vector3d c = p.rowwise().mean();
  Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> Atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (Eigen::Index k = 0; k < p.cols(); ++k) {
    Eigen::Matrix<double, 6, 1> a;
    a << (p.col(k) - c).cross(n.col(k)), n.col(k);
    const double b = -(p.col(k) - q.col(k)).dot(n.col(k));
    AtA += a * a.transpose();
    Atb += a * b;
  }
  // Minimum-norm solution: a direction the planes do not constrain (a sphere's rotations) stays put.
  const Eigen::Matrix<double, 6, 1> x = AtA.completeOrthogonalDecomposition().solve(Atb);
  const Eigen::Vector3d w = x.head<3>();
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  if (w.norm() > 0) R.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  return Eigen::Translation3d(c + x.tail<3>()) * R * Eigen::Translation3d(-c);
}

double bounding_box_diagonal(const Eigen::Matrix3Xd& v) {
  return (v.rowwise().maxCoeff() - v.rowwise().minCoeff()).norm();
}

// Final statistics and verdict at transform T.
void finish(RegistrationResult& r, const TriangleMesh& moving, const TriangleMesh& fixed, const NearestVertex& tree,
            const Eigen::Matrix3Xd& fixed_normals, const IcpOptions& o) {
  const Eigen::Matrix3Xd moved = r.transform * moving.vertices_m;
  const Pairs p = closest_pairs(moved, tree, o);
  r.pairs_kept = static_cast<Eigen::Index>(p.moving.size());
  r.rms_distance_m = p.rms_m;
  r.max_distance_m = p.distance_m.empty() ? 0 : *std::max_element(p.distance_m.begin(), p.distance_m.end());
  if (fixed_normals.cols() > 0) {
    double sum = 0;
    for (std::size_t k = 0; k < p.moving.size(); ++k) {
      const double d = (moved.col(p.moving[k]) - fixed.vertices_m.col(p.fixed[k])).dot(fixed_normals.col(p.fixed[k]));
      sum += d * d;
    }
    r.rms_plane_distance_m = p.moving.empty() ? 0 : std::sqrt(sum / p.moving.size());
  }
  if (fixed_normals.cols() > 0 && moving.triangle_count() > 0) {
    const Eigen::Matrix3Xd moving_normals = r.transform.linear() * vertex_normals(moving);
    double sum = 0;
    for (std::size_t k = 0; k < p.moving.size(); ++k) sum += moving_normals.col(p.moving[k]).dot(fixed_normals.col(p.fixed[k]));
    r.normal_agreement = p.moving.empty() ? 0 : sum / p.moving.size();
  }
  r.acceptable_rms_m = std::isnan(o.acceptable_rms_m) ? 0.01 * bounding_box_diagonal(fixed.vertices_m) : o.acceptable_rms_m;
  if (!r.converged) return;  // ran out of iterations: reason already set
  if (r.rms_distance_m > r.acceptable_rms_m) {
    r.converged = false;
    r.reason = fmt::format("{}, but the RMS distance {:.4g} mm exceeds the acceptable {:.4g} mm: a local minimum (poor "
                           "initial guess), or meshes that differ more than accepted (raise the acceptable RMS for "
                           "different bones)",
                           r.reason, 1e3 * r.rms_distance_m, 1e3 * r.acceptable_rms_m);
  } else if (!std::isnan(r.normal_agreement) && r.normal_agreement < o.min_normal_agreement) {
    r.converged = false;
    r.reason = fmt::format("{}, but paired surface normals disagree (mean cosine {:.3f} < {:.3f}): a local minimum, "
                           "probably matched turned round; try another initial guess",
                           r.reason, r.normal_agreement, o.min_normal_agreement);
  }
}

}  // namespace

RegistrationResult register_known_correspondences(const Eigen::Matrix3Xd& moving, const Eigen::Matrix3Xd& fixed) {
  if (moving.cols() != fixed.cols())
    throw Error(fmt::format("known-correspondence registration: {} moving and {} fixed points (vertex i must match vertex i)",
                            moving.cols(), fixed.cols()));
  if (moving.cols() < 3) throw Error(fmt::format("known-correspondence registration: {} points, at least 3 needed", moving.cols()));
  const Eigen::Matrix3Xd centred = moving.colwise() - moving.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  if (svd.singularValues()[1] <= 1e-12 * std::max(1.0, svd.singularValues()[0]))
    throw Error("known-correspondence registration: the moving points are collinear (rotation undetermined)");
  RegistrationResult r;
  r.method = "kabsch (known correspondences)";
  r.transform = kabsch(moving, fixed);
  const Eigen::VectorXd d = ((r.transform * moving) - fixed).colwise().norm();
  r.rms_distance_m = std::sqrt(d.squaredNorm() / d.size());
  r.max_distance_m = d.maxCoeff();
  r.pairs_kept = r.pairs_total = moving.cols();
  r.converged = true;
  r.reason = "closed form";
  return r;
}

RegistrationResult register_icp(const TriangleMesh& moving, const TriangleMesh& fixed, const IcpOptions& o) {
  o.validate();
  const bool plane = o.metric == IcpMetric::kPointToPlane;
  if (moving.vertex_count() < 3 || fixed.vertex_count() < 3)
    throw Error(fmt::format("ICP: {} moving and {} fixed vertices; at least 3 each needed", moving.vertex_count(), fixed.vertex_count()));
  if (plane && fixed.triangle_count() == 0)
    throw Error("ICP point-to-plane: the fixed mesh '" + fixed.source + "' has no triangles (normals needed)");
  const NearestVertex tree(fixed.vertices_m);
  const Eigen::Matrix3Xd fixed_normals = fixed.triangle_count() > 0 ? vertex_normals(fixed) : Eigen::Matrix3Xd();
  const std::size_t min_pairs = plane ? 6 : 3;

  RegistrationResult r;
  r.method = plane ? "icp point-to-plane" : "icp point-to-point";
  r.transform = o.initial_guess;
  r.pairs_total = moving.vertex_count();
  r.reason = fmt::format("no convergence in {} iterations", o.max_iterations);
  for (int it = 1; it <= o.max_iterations; ++it) {
    const Eigen::Matrix3Xd moved = r.transform * moving.vertices_m;
    const Pairs p = closest_pairs(moved, tree, o);
    r.rms_history_m.push_back(p.rms_m);
    r.iterations = it;
    if (p.moving.size() < min_pairs) {
      r.reason = fmt::format("only {} pairs within max_pair_distance_m = {:g} m (at least {} needed)", p.moving.size(),
                             o.max_pair_distance_m, min_pairs);
      break;
    }
    const Eigen::Matrix3Xd P = columns(moved, p.moving);
    const Eigen::Matrix3Xd Q = columns(fixed.vertices_m, p.fixed);
    const Eigen::Isometry3d step = plane ? plane_increment(P, Q, columns(fixed_normals, p.fixed)) : kabsch(P, Q);
    r.transform = step * r.transform;
    const double moved_by = ((step * moved) - moved).colwise().norm().maxCoeff();
    if (moved_by <= o.step_tolerance_m) {
      r.converged = true;
      r.reason = fmt::format("increment below {:g} m after {} iterations", o.step_tolerance_m, it);
      break;
    }
  }
  finish(r, moving, fixed, tree, fixed_normals, o);
  return r;
}

}  // namespace ahtsim::anatomy
