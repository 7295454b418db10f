#include "ahtsim/anatomy/nearest_vertex.h"

#include <cmath>

#include <nanoflann.hpp>

#include "ahtsim/error.h"

namespace ahtsim::anatomy {

// Columns are the points (row_major = false); squared Euclidean distances (L2_Simple).
struct NearestVertex::Tree {
  using Adaptor = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::Matrix3Xd, 3, nanoflann::metric_L2_Simple, false>;
  explicit Tree(const Eigen::Matrix3Xd& points) : adaptor(3, std::cref(points), 10) {}
  Adaptor adaptor;
};

NearestVertex::NearestVertex(const Eigen::Matrix3Xd& points) : points_(points) {
  if (points_.cols() == 0) throw Error("nearest-vertex search: the point set is empty");
  tree_ = std::make_unique<Tree>(points_);
}

NearestVertex::~NearestVertex() = default;

NearestVertex::Hit NearestVertex::nearest(const Eigen::Vector3d& p) const {
  Eigen::Index index = 0;
  double squared = 0;
  tree_->adaptor.query(p.data(), 1, &index, &squared);
  return {index, std::sqrt(squared)};
}

}  // namespace ahtsim::anatomy
