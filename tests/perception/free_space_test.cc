// Free space seen by a scan, on a wall of points 1 m in front of the scanner (a 2 mm grid, so
// every direction toward the wall has rays within the 0.5 degree cone: 8.7 mm at 1 m): a point in
// front of the wall lies where every ray passing by went through to the wall; a point on the wall
// or behind it does not; a point beside the wall has no ray passing by and is not counted.
#include "clever/perception/free_space.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "clever/core/error.h"

namespace clever::perception {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The wall x = 1 m, |y|, |z| <= 0.1 m, seen from the origin.
PointCloud Wall() {
  std::vector<Eigen::Vector3d> points;
  for (int i = -50; i <= 50; ++i) {
    for (int j = -50; j <= 50; ++j) points.emplace_back(1.0, 0.002 * i, 0.002 * j);
  }
  return PointCloud("W", points);
}

PointCloud Points(std::vector<Eigen::Vector3d> p) { return PointCloud("O", std::move(p)); }

TEST(FreeSpace, APointInFrontOfTheWallLiesInFreeSpaceOneOnItOrBehindItDoesNot) {
  const FreeSpace fs(Wall(), Eigen::Vector3d::Zero(), FreeSpaceParams{});
  EXPECT_EQ(fs.Score(Points({{0.5, 0.0, 0.0}}), Transform{}).violating, 1u);
  EXPECT_EQ(fs.Score(Points({{1.0, 0.01, 0.0}}), Transform{}).violating, 0u);
  EXPECT_EQ(fs.Score(Points({{1.5, 0.0, 0.03}}), Transform{}).violating, 0u);  // occluded
  const FreeSpaceScore three =
      fs.Score(Points({{0.5, 0.0, 0.0}, {1.0, 0.01, 0.0}, {1.5, 0.0, 0.03}}), Transform{});
  EXPECT_EQ(three.checked, 3u);
  EXPECT_EQ(three.violating, 1u);
  EXPECT_NEAR(three.fraction(), 1.0 / 3.0, 1e-12);
}

TEST(FreeSpace, APointWithinTheMarginInFrontOfTheWallIsNotCounted) {
  const FreeSpace fs(Wall(), Eigen::Vector3d::Zero(), FreeSpaceParams{});  // margin 2 cm
  EXPECT_EQ(fs.Score(Points({{0.99, 0.0, 0.0}}), Transform{}).violating, 0u);
  EXPECT_EQ(fs.Score(Points({{0.97, 0.0, 0.0}}), Transform{}).violating, 1u);
}

TEST(FreeSpace, APointNoRayPassesByIsNotChecked) {
  const FreeSpace fs(Wall(), Eigen::Vector3d::Zero(), FreeSpaceParams{});
  const FreeSpaceScore s = fs.Score(Points({{0.5, 0.5, 0.0}}), Transform{});  // 45 degrees aside
  EXPECT_EQ(s.checked, 0u);
  EXPECT_EQ(s.fraction(), 0.0);
}

TEST(FreeSpace, TheModelIsPlacedByItsPoseAndTheRaysStartAtTheViewpoint) {
  // The point (0, 0, 0) of the model placed 0.5 m ahead: in front of the wall. Seen from 1 m
  // behind the origin instead, the wall is 2 m away and the point still in front of it.
  Transform X_WO;
  X_WO.p = Eigen::Vector3d(0.5, 0.0, 0.0);
  const PointCloud origin = Points({Eigen::Vector3d::Zero()});
  EXPECT_EQ(FreeSpace(Wall(), Eigen::Vector3d::Zero(), {}).Score(origin, X_WO).violating, 1u);
  EXPECT_EQ(FreeSpace(Wall(), {-1.0, 0.0, 0.0}, {}).Score(origin, X_WO).violating, 1u);
  X_WO.p.x() = 1.2;  // behind the wall
  EXPECT_EQ(FreeSpace(Wall(), {-1.0, 0.0, 0.0}, {}).Score(origin, X_WO).violating, 0u);
}

TEST(FreeSpaceParams, BadSettingsAreRefusedNamingTheField) {
  FreeSpaceParams p;
  p.cone_deg = 0.0;
  EXPECT_THAT([&] { p.Validate(); }, ThrowsMessage<InputError>(HasSubstr("cone_deg")));
  p = FreeSpaceParams{};
  p.margin_m = -0.01;
  EXPECT_THAT([&] { p.Validate(); }, ThrowsMessage<InputError>(HasSubstr("margin_m")));
  p = FreeSpaceParams{};
  p.rays_per_point = 0;
  EXPECT_THAT([&] { p.Validate(); }, ThrowsMessage<InputError>(HasSubstr("rays_per_point")));
  EXPECT_THAT([] { FreeSpace(PointCloud("W", {}), Eigen::Vector3d::Zero(), FreeSpaceParams{}); },
              ThrowsMessage<InputError>(HasSubstr("no rays")));
}

}  // namespace
}  // namespace clever::perception
