// MedianSpacingBySort against the kd-tree's PointIndex::MedianSpacing: the same double on a jittered
// sheet, a regular grid (every distance tied, whole rows on one coordinate), duplicated points, far
// outliers, an upright sheet, and tiny sets.
#include "geometry/mesh/median_spacing.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh/point_neighbours.h"

namespace surfcap {
namespace {

double TreeSpacing(const std::vector<Eigen::Vector3d>& points) { return PointIndex(points).MedianSpacing(); }

TEST(MedianSpacingBySort, EqualsTheKdTreesOnEveryKindOfCloud) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::vector<Eigen::Vector3d>> clouds(6);
  for (int j = 0; j < 150; ++j) {
    for (int i = 0; i < 200; ++i) {
      const double x = 1e-3 * (i + 0.3 * unit(rng)), y = 1e-3 * (j + 0.3 * unit(rng));
      clouds[0].emplace_back(x, y, 0.01 * std::sin(30 * x) + 1e-5 * unit(rng));  // a jittered sheet
      clouds[1].emplace_back(1e-3 * i, 1e-3 * j, 0.2);                           // a grid: ties everywhere
      clouds[4].emplace_back(0.3 + x, 0.5, y);                                   // upright, in x-z
    }
  }
  clouds[2] = clouds[0];
  for (int i = 0; i < 30000; i += 7) clouds[2].push_back(clouds[0][i]);  // duplicates: distance 0
  clouds[3] = clouds[1];
  for (int i = 0; i < 40; ++i)
    clouds[3].emplace_back(5 + unit(rng), -3 * unit(rng), 10 * unit(rng));  // outliers
  clouds[5] = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.1, 0.2, 0.3001)};
  for (size_t c = 0; c < clouds.size(); ++c) {
    SCOPED_TRACE("cloud " + std::to_string(c));
    const double tree = TreeSpacing(clouds[c]);
    EXPECT_GT(tree, c == 2 ? -1.0 : 0.0);
    EXPECT_EQ(MedianSpacingBySort(clouds[c]), tree);
    EXPECT_EQ(MedianSpacingBySort(clouds[c], 50), PointIndex(clouds[c]).MedianSpacing(50));
  }
  EXPECT_EQ(MedianSpacingBySort({}), 0.0);
  EXPECT_EQ(MedianSpacingBySort({Eigen::Vector3d(1, 2, 3)}), 0.0);
}

}  // namespace
}  // namespace surfcap
