#pragma once
// Rigid registration of bone surfaces (SPEC §10; thesis §4.1, §6.1).
//
// The result is the placement T of the moving mesh on the fixed one: a moving vertex x lands
// at T·x = R·x + t in the fixed mesh's coordinates. Reported as the 4×4 matrix [R t; 0 1] and
// as SPEC §1's three translations t (the moving frame's origin in the fixed frame, applied
// first) and body-fixed X-Y-Z (1-2-3) Euler angles with R = Rx·Ry·Rz (numerics/euler_xyz).
//
// Known correspondences (vertex i of one mesh is the same point as vertex i of the other, as
// for meshes of one topology): the least-squares rotation and translation in closed form,
// Kabsch/Umeyama (Eigen::umeyama without scaling).
//
// Iterative closest point (Besl & McKay 1992, IEEE PAMI 14:239–256): starting from an initial
// guess, repeat (1) pair every moving vertex with its nearest fixed vertex (k-d tree,
// nanoflann), (2) reject far pairs (trimmed ICP, Chetverikov et al. 2002: keep only the
// closest `keep_fraction` of all pairs and none beyond `max_pair_distance_m`), (3) update the
// transform that minimises, over the kept pairs,
//   point-to-point: Σ |T·x − y|²                (closed form, Kabsch on the pairs), or
//   point-to-plane: Σ ((T·x − y)·n_y)²          (Chen & Medioni 1992; n_y the fixed mesh's
//                   vertex normal; one Gauss–Newton step linearised in the rotation about the
//                   centroid of the moved vertices, then applied as an exact rotation),
// until the increment moves no moving vertex by more than `step_tolerance_m`.
// ICP only finds the local minimum near its start. It therefore reports converged = false,
// with the reason, when it stops there with a residual that does not indicate a match: RMS
// pair distance above `acceptable_rms_m`, or moving and fixed normals of the pairs pointing
// apart on average (mean cosine below `min_normal_agreement`, e.g. a bone matched inside-
// out or upside down) — as well as when it runs out of iterations.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::anatomy {

enum class IcpMetric { kPointToPoint, kPointToPlane };

struct IcpOptions {
  IcpMetric metric = IcpMetric::kPointToPoint;
  /// Placement of the moving mesh to start from (moving → fixed coordinates).
  Eigen::Isometry3d initial_guess = Eigen::Isometry3d::Identity();
  int max_iterations = 500;
  /// Stop when the latest increment moves every moving vertex by at most this (m).
  double step_tolerance_m = 1e-10;
  /// Trimmed ICP: fraction (0, 1] of all moving vertices kept, the closest pairs first.
  double keep_fraction = 1.0;
  /// Pairs farther apart than this are rejected (m); infinity keeps all.
  double max_pair_distance_m = std::numeric_limits<double>::infinity();
  /// Converged only if the final RMS pair distance is at most this (m). NaN (default): 1 % of
  /// the fixed mesh's bounding-box diagonal (a few mm for a vertebra or skull) — a match
  /// worse than that is no match of one bone onto itself. Set it to the expected residual
  /// (scan noise, shape difference) when registering different bones.
  double acceptable_rms_m = std::numeric_limits<double>::quiet_NaN();
  /// Converged only if the mean cosine between the (moved) moving and fixed vertex normals
  /// of the kept pairs is at least this; used when both meshes have triangles.
  double min_normal_agreement = 0.5;

  /// Throws ahtsim::Error naming the first invalid option.
  void validate() const;
};

struct RegistrationResult {
  std::string method;  ///< "kabsch (known correspondences)", "icp point-to-point", "icp point-to-plane"
  /// Placement of the moving mesh: x ↦ transform · x in fixed coordinates.
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  int iterations = 0;
  /// RMS distance of the kept pairs at the final transform (m): moving vertex to its partner
  /// (the nearest fixed vertex for ICP, the same-index vertex for Kabsch).
  double rms_distance_m = 0;
  /// RMS point-to-plane distance of the kept pairs (m; ICP only, NaN without normals).
  double rms_plane_distance_m = std::numeric_limits<double>::quiet_NaN();
  double max_distance_m = 0;     ///< largest kept pair distance (m)
  Eigen::Index pairs_kept = 0;   ///< pairs used at the final transform
  Eigen::Index pairs_total = 0;  ///< moving vertices
  /// Mean cosine of the pairs' normals (ICP with triangles on both meshes, else NaN).
  double normal_agreement = std::numeric_limits<double>::quiet_NaN();
  double acceptable_rms_m = std::numeric_limits<double>::quiet_NaN();  ///< the threshold used
  bool converged = false;
  std::string reason;                 ///< why it stopped, in words
  std::vector<double> rms_history_m;  ///< RMS pair distance before each update (ICP)

  Eigen::Matrix4d matrix() const { return transform.matrix(); }
  Eigen::Vector3d translation_m() const { return transform.translation(); }
  /// Body-fixed X-Y-Z Euler angles of the rotation (rad; SPEC §1).
  Eigen::Vector3d xyz_euler_rad() const;
};

/// A placement from SPEC §1's translations (m) and body-fixed X-Y-Z Euler angles (rad).
Eigen::Isometry3d placement_from_translation_euler(const Eigen::Vector3d& translation_m, const Eigen::Vector3d& xyz_euler_rad);

/// Kabsch/Umeyama: the rigid T minimising Σ |T·moving_i − fixed_i|² (equal column counts ≥ 3,
/// points not all collinear). Throws ahtsim::Error for mismatched or degenerate input.
RegistrationResult register_known_correspondences(const Eigen::Matrix3Xd& moving, const Eigen::Matrix3Xd& fixed);

/// Rigid ICP of `moving` onto `fixed` (see above). Point-to-plane needs triangles on `fixed`.
RegistrationResult register_icp(const TriangleMesh& moving, const TriangleMesh& fixed, const IcpOptions& options = {});

}  // namespace ahtsim::anatomy
