// Neighbourhoods of a point cloud: k nearest neighbours, or all points within a radius.
// Wraps CGAL's kd-tree (Orthogonal_k_neighbor_search, Fuzzy_sphere) in one translation unit.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace surfcap {

/// A kd-tree over a fixed set of points. Build once, then query from any number of threads.
class PointIndex {
 public:
  /// `points_m` must stay alive and unchanged while the index is used; all must be finite.
  explicit PointIndex(const std::vector<Eigen::Vector3d>& points_m);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  /// The k nearest points to points_m[query] (itself first, then by increasing distance, ties broken
  /// by index: the same for any index over the same points).
  std::vector<int> Nearest(int query, int k) const;

  /// Every point within radius_m of points_m[query], itself first; if more than max_count, an
  /// even subsample of them by distance rank (every m-th), always keeping the query first.
  std::vector<int> WithinRadius(int query, double radius_m, int max_count) const;

  /// Every point within radius_m of `centre_m`, in the tree's order (deterministic for a given index
  /// and query; points near each other come near each other).
  std::vector<int> AllWithinRadius(const Eigen::Vector3d& centre_m, double radius_m) const;

  /// Median distance from a point to its nearest other point, over an even subsample of at most
  /// `sample` points: the spacing of a cloud or mesh, used for defaults and plausibility checks.
  double MedianSpacing(int sample = 2000) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace surfcap
