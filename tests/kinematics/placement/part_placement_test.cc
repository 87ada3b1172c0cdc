#include "kinematics/placement/part_placement.h"

#include <gtest/gtest.h>

namespace surfcap {
namespace {

// The bottom-face centre of the box lands where it is asked to, the part rotated about it.
TEST(PartPlacement, BottomCentreLandsOnItsPoint) {
  const Eigen::Vector3d lo(-0.1, 0.02, 0.01), hi(0.3, 0.12, 0.05);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const PartPlacement placement = BottomCentrePlacement{Eigen::Vector3d(0.2, -0.5, -0.1), R};
  const Eigen::Isometry3d T = BaseFromPart(placement, lo, hi);
  EXPECT_TRUE((T * Eigen::Vector3d(0.1, 0.07, 0.01)).isApprox(Eigen::Vector3d(0.2, -0.5, -0.1), 1e-15));
  EXPECT_TRUE(T.linear().isApprox(R, 1e-15));
  EXPECT_TRUE(PlacementRotation(placement).isApprox(R, 0));
}

TEST(PartPlacement, OriginIsUsedAsGiven) {
  OriginPlacement origin;
  origin.base_from_part.translation() << 1, 2, 3;
  const Eigen::Isometry3d T = BaseFromPart(origin, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_TRUE(T.isApprox(origin.base_from_part, 0));
}

// A new rotation keeps the bottom centre (or the origin) where it was.
TEST(PartPlacement, WithRotationKeepsTheAnchor) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d lo(0, 0, 0), hi(0.2, 0.2, 0.1);
  const PartPlacement by_centre = WithRotation(BottomCentrePlacement{}, R);
  EXPECT_TRUE((BaseFromPart(by_centre, lo, hi) * Eigen::Vector3d(0.1, 0.1, 0))
                  .isApprox(Eigen::Vector3d(0, -0.525, -0.097)));
  OriginPlacement origin;
  origin.base_from_part.translation() << 1, 2, 3;
  const Eigen::Isometry3d T = BaseFromPart(WithRotation(origin, R), lo, hi);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(T.linear().isApprox(R));
}

}  // namespace
}  // namespace surfcap
