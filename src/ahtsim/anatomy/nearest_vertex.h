#pragma once
// Nearest-neighbour queries on a fixed point set with a k-d tree (nanoflann), for ICP and
// nearest-neighbour correspondences of average shapes (SPEC §10).
#include <memory>

#include <Eigen/Core>

namespace ahtsim::anatomy {

class NearestVertex {
 public:
  /// Indexes a copy of `points` (one column per point; at least one point).
  explicit NearestVertex(const Eigen::Matrix3Xd& points);
  ~NearestVertex();
  NearestVertex(const NearestVertex&) = delete;
  NearestVertex& operator=(const NearestVertex&) = delete;

  struct Hit {
    Eigen::Index index = -1;
    double distance_m = 0;
  };
  /// The indexed point closest to `p` (Euclidean; ties: any of them).
  Hit nearest(const Eigen::Vector3d& p) const;

  const Eigen::Matrix3Xd& points() const { return points_; }

 private:
  struct Tree;
  Eigen::Matrix3Xd points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace ahtsim::anatomy
