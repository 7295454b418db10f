#include "ahtsim/anatomy/average_shape.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ahtsim/anatomy/nearest_vertex.h"
#include "ahtsim/error.h"

namespace ahtsim::anatomy {

double AverageShape::median_spread_m() const {
  std::vector<double> s(spread_m.data(), spread_m.data() + spread_m.size());
  if (s.empty()) return 0;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

bool AverageShape::all_aligned() const {
  return std::all_of(alignments.begin(), alignments.end(), [](const RegistrationResult& r) { return r.converged; });
}

namespace {

void check_inputs(const std::vector<TriangleMesh>& meshes, const AverageShapeOptions& o) {
  if (meshes.size() < 2) throw Error(fmt::format("average shape: {} mesh(es) given, at least 2 needed", meshes.size()));
  if (o.reference >= meshes.size())
    throw Error(fmt::format("average shape: reference index {} but only {} meshes", o.reference, meshes.size()));
  const TriangleMesh& ref = meshes[o.reference];
  if (o.correspondence != Correspondence::kKnown) return;
  for (const auto& m : meshes) {
    if (m.vertex_count() != ref.vertex_count())
      throw Error(fmt::format("average shape with known correspondences: '{}' has {} vertices, reference '{}' has {} "
                              "(known correspondences need one topology; use nearest-neighbour correspondences)",
                              m.source, m.vertex_count(), ref.source, ref.vertex_count()));
    if (m.triangles != ref.triangles)
      throw Error(fmt::format("average shape with known correspondences: '{}' has other triangles than reference '{}' "
                              "(known correspondences need one topology; use nearest-neighbour correspondences)",
                              m.source, ref.source));
  }
}

// The correspondents of the reference's vertices in one aligned mesh.
Eigen::Matrix3Xd correspondents(const Eigen::Matrix3Xd& aligned, const Eigen::Matrix3Xd& reference, Correspondence c) {
  if (c == Correspondence::kKnown) return aligned;
  const NearestVertex tree(aligned);
  Eigen::Matrix3Xd out(3, reference.cols());
  for (Eigen::Index i = 0; i < reference.cols(); ++i) out.col(i) = aligned.col(tree.nearest(reference.col(i)).index);
  return out;
}

}  // namespace

AverageShape average_shape(const std::vector<TriangleMesh>& meshes, const AverageShapeOptions& o) {
  check_inputs(meshes, o);
  const TriangleMesh& ref = meshes[o.reference];
  AverageShape out;
  std::vector<Eigen::Matrix3Xd> corr;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    RegistrationResult r;
    if (k == o.reference) {
      r.method = "reference";
      r.converged = true;
      r.reason = "reference mesh (identity)";
      r.pairs_kept = r.pairs_total = ref.vertex_count();
    } else if (o.correspondence == Correspondence::kKnown) {
      r = register_known_correspondences(meshes[k].vertices_m, ref.vertices_m);
    } else {
      r = register_icp(meshes[k], ref, o.icp);
    }
    corr.push_back(correspondents(r.transform * meshes[k].vertices_m, ref.vertices_m, o.correspondence));
    out.alignments.push_back(r);
    out.sources.push_back(meshes[k].source);
  }
  Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, ref.vertex_count());
  for (const auto& c : corr) sum += c;
  out.mean.vertices_m = sum / static_cast<double>(corr.size());
  out.mean.triangles = ref.triangles;
  Eigen::VectorXd sq = Eigen::VectorXd::Zero(ref.vertex_count());
  for (const auto& c : corr) sq += (c - out.mean.vertices_m).colwise().squaredNorm().transpose();
  out.spread_m = (sq / static_cast<double>(corr.size())).cwiseSqrt();
  out.mean.source = fmt::format("average of {} meshes ({} correspondences) in the frame of {}", meshes.size(),
                                o.correspondence == Correspondence::kKnown ? "known" : "nearest-neighbour", ref.source);
  return out;
}

}  // namespace ahtsim::anatomy
