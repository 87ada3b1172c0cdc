// Chord refinement against closed forms: on a cylinder every chord's middle ends within the tolerance
// of the surface, with as many points as the sag formula predicts; a plane gets none; gaps are not
// bridged.
#include "geometry/paths/chord_refinement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace surfcap {
namespace {

constexpr double kRadius_m = 0.01;

// Radially onto the cylinder x^2 + z^2 = r^2 (axis y).
std::vector<std::optional<PathPoint>> OntoCylinder(const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::optional<PathPoint>> out;
  for (const Eigen::Vector3d& p : points) {
    const double r = std::hypot(p.x(), p.z());
    PathPoint q;
    q.position_m = Eigen::Vector3d(p.x() * kRadius_m / r, p.y(), p.z() * kRadius_m / r);
    out.push_back(q);
  }
  return out;
}

PathPoint At(double angle_rad, double y_m = 0, bool gap = false) {
  PathPoint p;
  p.position_m = Eigen::Vector3d(kRadius_m * std::sin(angle_rad), y_m, kRadius_m * std::cos(angle_rad));
  p.gap_before = gap;
  return p;
}

TEST(ChordRefinement, CylinderChordsWithinTheTolerance) {
  // Around the cylinder every 30 deg: a chord sags r (1 - cos 15 deg) = 341 um.
  std::vector<PathPoint> points;
  for (int k = 0; k <= 4; ++k) points.push_back(At(k * 30 * M_PI / 180));
  ChordOptions options;
  options.tolerance_m = 1e-5;
  const std::vector<PathPoint> refined = RefineChords(points, OntoCylinder, options);
  double worst = 0;
  for (size_t i = 0; i + 1 < refined.size(); ++i) {
    const Eigen::Vector3d middle = 0.5 * (refined[i].position_m + refined[i + 1].position_m);
    worst = std::max(worst, kRadius_m - std::hypot(middle.x(), middle.z()));
  }
  EXPECT_LE(worst, options.tolerance_m);
  // Halving a 30 deg chord until r (1 - cos(theta / 2)) <= 10 um: theta = 30 / 2^k deg, k = 3 (3.75
  // deg sags 5.4 um; 7.5 deg sags 21 um): 8 chords per 30 deg.
  EXPECT_EQ(refined.size(), 4u * 8 + 1);
  for (int k = 0; k <= 4; ++k) EXPECT_EQ(refined[8 * k].position_m, points[k].position_m);
  std::printf("cylinder r 10 mm, 30 deg chords: %zu points, worst sag %.2f um (tolerance 10 um)\n",
              refined.size(), worst * 1e6);
}

TEST(ChordRefinement, PlaneAndGapsGetNoPoints) {
  // Along the cylinder's axis (a straight line on it): nothing sags.
  std::vector<PathPoint> line = {At(0.3, 0), At(0.3, 0.01), At(0.3, 0.02)};
  EXPECT_EQ(RefineChords(line, OntoCylinder, {}).size(), 3u);
  // A gap before the second point: that chord is not the robot's motion, nothing is inserted there.
  std::vector<PathPoint> gapped = {At(0), At(M_PI / 2, 0, true), At(M_PI)};
  const std::vector<PathPoint> refined = RefineChords(gapped, OntoCylinder, {});
  ASSERT_GT(refined.size(), 3u);
  EXPECT_EQ(refined[1].position_m, gapped[1].position_m);
  EXPECT_TRUE(refined[1].gap_before);
  for (size_t i = 2; i < refined.size(); ++i) EXPECT_FALSE(refined[i].gap_before);
  // Off the surface (no projection): left as it is.
  const auto nowhere = [](const std::vector<Eigen::Vector3d>& p) {
    return std::vector<std::optional<PathPoint>>(p.size());
  };
  EXPECT_EQ(RefineChords(gapped, nowhere, {}).size(), 3u);
  ChordOptions bad;
  bad.tolerance_m = 0;
  EXPECT_THROW(RefineChords(gapped, OntoCylinder, bad), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
