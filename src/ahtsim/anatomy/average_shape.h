#pragma once
// Average shape of one bone across subjects (SPEC §10; thesis §6.1): rigidly align every mesh
// to a reference mesh, then average corresponding vertices into a mean mesh.
//
// Correspondences:
//   known             vertex i is the same anatomical point on every mesh (one topology, as
//                     the shared C2–C6 meshes): alignment by Kabsch on all vertices
//                     (register_known_correspondences), mean vertex i = the mean of the
//                     aligned vertices i;
//   nearest-neighbour alignment by ICP (register_icp with `icp`), then for every vertex of the
//                     reference the nearest vertex of each aligned mesh (k-d tree) is its
//                     correspondent; mean = the mean of the correspondents (the reference's
//                     own vertex included).
// The mean mesh has the reference's triangles and lies in the reference's frame. Spread of
// vertex i: the RMS distance of its N correspondents (reference included) from the mean
// vertex — the scatter of that anatomical point across the set after rigid alignment.
// Alignment is rigid, without scaling, to the reference only (no iterated generalised
// Procrustes), as the thesis did.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ahtsim/anatomy/mesh.h"
#include "ahtsim/anatomy/registration.h"

namespace ahtsim::anatomy {

enum class Correspondence { kKnown, kNearestNeighbour };

struct AverageShapeOptions {
  Correspondence correspondence = Correspondence::kKnown;
  std::size_t reference = 0;  ///< index of the mesh that fixes frame and topology
  IcpOptions icp;             ///< alignment for kNearestNeighbour
};

struct AverageShape {
  TriangleMesh mean;                           ///< reference triangles, mean vertices (m)
  Eigen::VectorXd spread_m;                    ///< per-vertex RMS distance to the mean (m)
  std::vector<RegistrationResult> alignments;  ///< each input onto the reference (the reference: identity)
  std::vector<std::string> sources;            ///< the inputs' TriangleMesh::source

  double mean_spread_m() const { return spread_m.mean(); }
  double max_spread_m() const { return spread_m.maxCoeff(); }
  /// Median of the per-vertex spreads (m).
  double median_spread_m() const;
  /// True when every alignment converged (ICP can fail; Kabsch cannot).
  bool all_aligned() const;
};

/// At least two meshes; for kKnown all with the reference's vertex count and triangles.
/// Throws ahtsim::Error naming the offending mesh otherwise.
AverageShape average_shape(const std::vector<TriangleMesh>& meshes, const AverageShapeOptions& options = {});

}  // namespace ahtsim::anatomy
