// Neighbourhoods of a point cloud: k nearest neighbours, or all points within a radius.
// Wraps CGAL's kd-tree (Orthogonal_k_neighbor_search, Fuzzy_sphere) in one translation unit.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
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

  /// For an index over part of a larger set (a tile): every point of that set inside `box_m` is in
  /// this index. From then on a query whose ball (the k nearest's: out to the last one returned and
  /// the one beyond it) does not lie inside the box, with a margin of 1e-9 of its coordinates, is
  /// counted: its answer may lack points of the larger set. Call before any query.
  void SetCompleteBox(const Eigen::AlignedBox3d& box_m);
  /// The queries counted since SetCompleteBox (0 when it was never called).
  long IncompleteQueries() const { return incomplete_.load(std::memory_order_relaxed); }
  /// The farthest a counted query's ball reached beyond the box, m (infinite where the index ran out of
  /// points for a k nearest; 0 when none was counted).
  double IncompleteReach() const { return reach_m_.load(std::memory_order_relaxed); }

 private:
  // Counts the query if its ball (centre, radius) leaves the complete box.
  void CheckBall(const Eigen::Vector3d& centre_m, double radius_m) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool has_box_ = false;
  Eigen::AlignedBox3d box_m_;
  mutable std::atomic<long> incomplete_{0};
  mutable std::atomic<double> reach_m_{0};
};

}  // namespace surfcap
