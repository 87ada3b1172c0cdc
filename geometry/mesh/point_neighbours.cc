#include "geometry/mesh/point_neighbours.h"

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace surfcap {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using PointMap = CGAL::Pointer_property_map<Point>::type;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<Kernel>>;
using KnnSearch = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = KnnSearch::Tree;
using Splitter = KnnSearch::Splitter;
using Distance = KnnSearch::Distance;
using Sphere = CGAL::Fuzzy_sphere<Traits>;

Eigen::Vector3d ToEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct PointIndex::Impl {
  std::vector<Point> points;
  std::unique_ptr<Tree> tree;
};

PointIndex::PointIndex(const std::vector<Eigen::Vector3d>& points_m) : impl_(std::make_unique<Impl>()) {
  impl_->points.reserve(points_m.size());
  for (const Eigen::Vector3d& p : points_m) impl_->points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::size_t> ids(points_m.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  PointMap map = CGAL::make_property_map(impl_->points);
  impl_->tree = std::make_unique<Tree>(ids.begin(), ids.end(), Splitter(), Traits(map));
  // Built before any parallel query, in parallel (CGAL's documented Parallel_tag build, which splits
  // exactly as the serial one does: the same tree, so the same query orders).
  impl_->tree->build<CGAL::Parallel_tag>();
}

PointIndex::~PointIndex() = default;

std::vector<int> PointIndex::Nearest(int query, int k) const {
  // One more than asked: whether a point beyond the k-th ties with it. Ties (everywhere on a regular
  // grid) are broken by index, not by the tree's traversal, so that any tree over the same points,
  // a tile's among them, gives the same neighbours in the same order.
  PointMap map = CGAL::make_property_map(impl_->points);
  Distance distance(map);
  const Point& q = impl_->points[query];
  KnnSearch search(*impl_->tree, q, static_cast<unsigned>(k + 1), 0, true, distance);
  std::vector<std::pair<double, int>> others;
  others.reserve(k + 1);
  for (auto it = search.begin(); it != search.end(); ++it) {
    const int id = static_cast<int>(it->first);
    if (id != query) others.emplace_back(CGAL::squared_distance(q, impl_->points[id]), id);
  }
  std::sort(others.begin(), others.end());
  const size_t wanted = std::max(0, k - 1);
  if (others.size() > wanted && wanted > 0 && others[wanted].first == others[wanted - 1].first) {
    // The last one kept ties with one left out: every point at that distance, by index.
    const double d2 = others[wanted - 1].first;
    Sphere sphere(q, std::sqrt(d2) * (1 + 1e-12), 0.0, Traits(map));
    std::vector<std::size_t> found;
    impl_->tree->search(std::back_inserter(found), sphere);
    others.clear();
    for (std::size_t id : found) {
      const double e2 = CGAL::squared_distance(q, impl_->points[id]);
      if (static_cast<int>(id) != query && e2 <= d2) others.emplace_back(e2, static_cast<int>(id));
    }
    std::sort(others.begin(), others.end());
  }
  if (has_box_) {
    // The ball out to the one beyond the last kept (or the tie sphere); unbounded if the index ran out.
    const bool bounded = others.size() > wanted;
    CheckBall(ToEigen(q), bounded ? std::sqrt(others.back().first) * (1 + 1e-12)
                                  : std::numeric_limits<double>::infinity());
  }
  std::vector<int> result{query};
  for (size_t i = 0; i < std::min(wanted, others.size()); ++i) result.push_back(others[i].second);
  return result;
}

std::vector<int> PointIndex::WithinRadius(int query, double radius_m, int max_count) const {
  const Point& q = impl_->points[query];
  if (has_box_) CheckBall(ToEigen(q), radius_m);
  Sphere sphere(q, radius_m, 0.0, Traits(CGAL::make_property_map(impl_->points)));
  std::vector<std::size_t> found;
  impl_->tree->search(std::back_inserter(found), sphere);
  std::vector<std::pair<double, int>> by_distance;
  by_distance.reserve(found.size());
  for (std::size_t id : found) {
    if (static_cast<int>(id) == query) continue;
    by_distance.emplace_back(CGAL::squared_distance(q, impl_->points[id]), static_cast<int>(id));
  }
  std::sort(by_distance.begin(), by_distance.end());  // ties broken by index: deterministic
  std::vector<int> result{query};
  const std::size_t others = by_distance.size();
  const std::size_t keep = std::min<std::size_t>(others, std::max(0, max_count - 1));
  for (std::size_t j = 0; j < keep; ++j) {
    // Even subsample over the distance ranks: j-th of `keep` picks rank floor(j * others / keep).
    result.push_back(by_distance[j * others / keep].second);
  }
  return result;
}

std::vector<int> PointIndex::AllWithinRadius(const Eigen::Vector3d& centre_m, double radius_m) const {
  if (has_box_) CheckBall(centre_m, radius_m);
  const Point q(centre_m.x(), centre_m.y(), centre_m.z());
  Sphere sphere(q, radius_m, 0.0, Traits(CGAL::make_property_map(impl_->points)));
  std::vector<std::size_t> found;
  impl_->tree->search(std::back_inserter(found), sphere);
  return std::vector<int>(found.begin(), found.end());
}

double PointIndex::MedianSpacing(int sample) const {
  const int point_count = static_cast<int>(impl_->points.size());
  if (point_count < 2) return 0;
  const int step = std::max(1, point_count / sample);
  std::vector<double> d;
  for (int i = 0; i < point_count; i += step) {
    const std::vector<int> nn = Nearest(i, 2);
    if (nn.size() < 2) continue;
    d.push_back((impl_->points[nn[1]] - impl_->points[i]).squared_length());
  }
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return std::sqrt(d[d.size() / 2]);
}

void PointIndex::SetCompleteBox(const Eigen::AlignedBox3d& box_m) {
  has_box_ = true;
  box_m_ = box_m;
  incomplete_.store(0);
  reach_m_.store(0);
}

void PointIndex::CheckBall(const Eigen::Vector3d& centre_m, double radius_m) const {
  // The margin covers the rounding of centre +- radius and of the cells a tile's box is made of.
  const double margin = 1e-9 * (centre_m.cwiseAbs().maxCoeff() + radius_m);
  const Eigen::Vector3d reach = Eigen::Vector3d::Constant(radius_m + margin);
  const double beyond = std::max(((box_m_.min() - (centre_m - reach)).maxCoeff()),
                                 (((centre_m + reach) - box_m_.max()).maxCoeff()));
  if (!(beyond < 0)) {
    incomplete_.fetch_add(1, std::memory_order_relaxed);
    const double by = std::isnan(beyond) ? std::numeric_limits<double>::infinity() : beyond;
    for (double now = reach_m_.load(std::memory_order_relaxed);
         by > now && !reach_m_.compare_exchange_weak(now, by, std::memory_order_relaxed);) {
    }
  }
}

}  // namespace surfcap
