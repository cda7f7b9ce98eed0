// The table taken out of a cut around an object: the level plane, even where a wall of the object
// facing the scanner holds more points than the table visible around it (the factory hall's cup
// cut, where RANSAC over every plane once kept the table in the model).
#include "clever/perception/table_removal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/plane_segmentation.h"

namespace clever::perception {
namespace {

// A table patch at z = 0 (strips in front of and beside an object) and the object's wall facing
// the scanner, the plane x = 0, holding three times as many points; 2 mm noise.
PointCloud TableAndWall(int table_points, int wall_points) {
  Rng rng(5, "table_and_wall");
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < table_points; ++i) {
    p.emplace_back(rng.Uniform(-0.08, -0.02), rng.Uniform(-0.08, 0.08), rng.Normal(0.0, 0.002));
  }
  for (int i = 0; i < wall_points; ++i) {
    p.emplace_back(rng.Normal(0.0, 0.002), rng.Uniform(-0.04, 0.04), rng.Uniform(0.01, 0.12));
  }
  return PointCloud("W", p);
}

TEST(PlaneSegmentationTest, OverEveryPlaneTheWallWithMorePointsWins) {
  const PointCloud cloud = TableAndWall(100, 300);
  Rng rng(1, "ransac");
  const PlaneSegmentation seg = SegmentPlane(cloud, PlaneSegmentationParams{}, rng);
  ASSERT_TRUE(seg.found);
  EXPECT_GT(std::abs(seg.plane.n.x()), 0.99);  // the wall
}

TEST(PlaneSegmentationTest, WithinTwentyDegreesOfLevelAPlaneThroughTableAndWallFootWins) {
  const PointCloud cloud = TableAndWall(100, 300);
  PlaneSegmentationParams params;
  params.axis = Eigen::Vector3d(0.0, 0.0, -2.0);  // either sign, any length
  params.max_axis_angle_rad = 20.0 * kPi / 180.0;
  Rng rng(1, "ransac");
  const PlaneSegmentation seg = SegmentPlane(cloud, params, rng);
  ASSERT_TRUE(seg.found);
  std::printf("best plane within 20 deg of level: tilted %.1f deg, %zu inliers\n",
              std::acos(std::abs(seg.plane.n.z())) / kPi * 180.0, seg.inliers.size());
  EXPECT_LT(std::abs(seg.plane.n.z()), std::cos(5.0 * kPi / 180.0));
  EXPECT_GT(seg.inliers.size(), 100u);  // more than the table's: it takes in part of the wall
}

TEST(PlaneSegmentationTest, WithTheNormalFixedOnlyTheHeightIsSearched) {
  const PointCloud cloud = TableAndWall(100, 300);
  PlaneSegmentationParams params;
  params.max_axis_angle_rad = 0.0;
  Rng rng(1, "ransac");
  const PlaneSegmentation seg = SegmentPlane(cloud, params, rng);
  ASSERT_TRUE(seg.found);
  // Level after the refit within what 100 points 2 mm apart from the plane, over a 6 cm strip,
  // can tell: the slope's standard error is 0.002 / (sqrt(100) 0.017) = 12 mrad; 3.5 of those.
  EXPECT_GT(std::abs(seg.plane.n.z()), std::cos(0.04));
  EXPECT_NEAR(seg.plane.d * seg.plane.n.z(), 0.0, 1e-3);
}

TEST(TableRemovalTest, TheLevelTableIsRemovedAndTheWallKept) {
  const PointCloud cloud = TableAndWall(100, 300);
  TableRemovalParams params;
  params.plane.viewpoint = Eigen::Vector3d(-2.0, 0.0, 1.0);
  for (const std::uint64_t seed : {1, 2, 3}) {
    Rng rng(seed, "ransac");
    const TableRemoval t = RemoveTablePlane(cloud, params, rng);
    ASSERT_TRUE(t.removed) << "seed " << seed;
    EXPECT_GT(t.plane.n.z(), 0.99) << "seed " << seed;  // up, towards the scanner
    // Every table point is within the 12 mm threshold (6 sigma), and so is the wall's foot, the
    // points less than 12 mm up (it starts 10 mm up): nothing can tell those from the table.
    std::size_t within = 0;
    for (const Eigen::Vector3d& q : cloud.points()) within += std::abs(q.z()) <= 0.012;
    EXPECT_NEAR(static_cast<double>(t.table_points), static_cast<double>(within), 2.0)
        << "seed " << seed;
    EXPECT_EQ(t.table_points + t.foreground.size(), cloud.size());
  }
}

TEST(TableRemovalTest, ACloudWithoutALevelPlaneIsLeftWhole) {
  const PointCloud wall = TableAndWall(0, 300);
  Rng rng(1, "ransac");
  const TableRemoval t = RemoveTablePlane(wall, TableRemovalParams{}, rng);
  EXPECT_FALSE(t.removed);
  EXPECT_EQ(t.foreground.size(), wall.size());
}

TEST(PlaneSegmentationTest, AnAxisThatIsNoDirectionOrAnAngleOutOfRangeIsAnInputError) {
  PlaneSegmentationParams params;
  params.axis = Eigen::Vector3d::Zero();
  EXPECT_THAT([&] { params.Validate(); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("axis")));
  params.axis = Eigen::Vector3d::UnitZ();
  params.max_axis_angle_rad = 2.0;  // beyond pi/2
  EXPECT_THAT([&] { params.Validate(); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("max_axis_angle_rad = 2")));
}

}  // namespace
}  // namespace clever::perception
