// Crop box and voxel down-sampling: the two cuts of model making.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/crop_box.h"
#include "clever/perception/voxel_grid.h"

namespace clever::perception {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

PointCloud Grid(double step_m, int n) {  // n^3 points from the origin
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) points.emplace_back(i * step_m, j * step_m, k * step_m);
    }
  }
  return PointCloud("W", points);
}

TEST(CropBoxTest, KeepsThePointsInsideAnAxisAlignedBoxBoundaryIncluded) {
  const PointCloud cloud = Grid(0.1, 10);  // 0 .. 0.9
  const CropBox box = CropBox::Parse("0.15,0.15,0.15,0.45,0.45,0.45", "--crop");
  const PointCloud inside = Crop(cloud, box);
  EXPECT_EQ(inside.size(), 27u);  // 0.2, 0.3, 0.4 on each axis
  EXPECT_EQ(inside.frame(), "W");
  const CropBox edge = CropBox::Parse("0,0,0,0.2,0.2,0.2", "--crop");
  EXPECT_EQ(CropIndices(cloud, edge).size(), 27u);  // 0, 0.1, 0.2: on the faces counts
}

TEST(CropBoxTest, ABoxInAnotherFrameIsPlacedByItsTransform) {
  // The box [-0.05, 0.05]^2 x [0, 1] turned 45 deg about z and moved to (0.5, 0.5): of the grid
  // it holds the column at (0.5, 0.5) only.
  const PointCloud cloud = Grid(0.1, 10);
  CropBox box;
  box.min_B_m = Eigen::Vector3d(-0.05, -0.05, -0.01);
  box.max_B_m = Eigen::Vector3d(0.05, 0.05, 1.0);
  box.X_FB.R = Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  box.X_FB.p = Eigen::Vector3d(0.5, 0.5, 0.0);
  const PointCloud inside = Crop(cloud, box);
  ASSERT_EQ(inside.size(), 10u);
  for (const Eigen::Vector3d& p : inside.points()) {
    EXPECT_NEAR(p.x(), 0.5, 1e-12);
    EXPECT_NEAR(p.y(), 0.5, 1e-12);
  }
  // 60 mm along F's x is (42, -42) mm in B: inside the turned box (an unturned one misses it);
  // (40, 40) mm is 57 mm along B's x: outside it (an unturned one holds it).
  EXPECT_TRUE(box.Contains(Eigen::Vector3d(0.5 + 0.06, 0.5, 0.5)));
  EXPECT_FALSE(box.Contains(Eigen::Vector3d(0.5 + 0.04, 0.5 + 0.04, 0.5)));
}

TEST(CropBoxTest, BadBoxTextIsAnInputErrorNamingTheOptionAndTheForm) {
  EXPECT_THAT([] { CropBox::Parse("0,0,0,1,1", "--crop"); },
              ThrowsMessage<InputError>(HasSubstr("--crop: '0,0,0,1,1' has 5 numbers (expected "
                                                  "six numbers xmin,ymin,zmin,xmax,ymax,zmax")));
  EXPECT_THAT([] { CropBox::Parse("0,0,0,1,x,1", "--crop"); },
              ThrowsMessage<InputError>(HasSubstr("'x' is not a number")));
  EXPECT_THAT([] { CropBox::Parse("0,0,1,1,1,1", "--crop"); },
              ThrowsMessage<InputError>(HasSubstr("min 1 >= max 1 on axis z")));
  EXPECT_THROW(CropBox::Parse("", "--crop"), InputError);
}

TEST(VoxelGridTest, ReplacesThePointsOfEachVoxelByTheirCentroid) {
  // A 0.1 m grid in 0.2 m voxels: 2 x 2 x 2 points per voxel, 5^3 voxels, centroids at
  // 0.05 + 0.2 k.
  const PointCloud cloud = Grid(0.1, 10);
  const PointCloud down = VoxelDownsample(cloud, 0.2);
  ASSERT_EQ(down.size(), 125u);
  EXPECT_NEAR(down.points()[0].x(), 0.05, 1e-12);
  EXPECT_NEAR(down.points()[0].z(), 0.05, 1e-12);
  for (const Eigen::Vector3d& p : down.points()) {
    for (int d = 0; d < 3; ++d) {
      const double k = (p[d] - 0.05) / 0.2;
      EXPECT_NEAR(k, std::round(k), 1e-9);
    }
  }
}

TEST(VoxelGridTest, TheResultDoesNotDependOnTheInputOrder) {
  Rng rng(1, "voxel_test");
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
  for (int i = 0; i < 2000; ++i) {
    points.emplace_back(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-0.1, 0.1));
    normals.emplace_back(Eigen::Vector3d(rng.Normal(0, 0.1), rng.Normal(0, 0.1), 1).normalized());
  }
  const PointCloud a("P", points, normals);
  const PointCloud b("P", std::vector<Eigen::Vector3d>(points.rbegin(), points.rend()),
                     std::vector<Eigen::Vector3d>(normals.rbegin(), normals.rend()));
  const PointCloud da = VoxelDownsample(a, 0.25);
  const PointCloud db = VoxelDownsample(b, 0.25);
  ASSERT_EQ(da.size(), db.size());
  ASSERT_TRUE(da.has_normals());
  EXPECT_LE(da.size(), 8u * 8u * 2u);  // 8 x 8 x 2 voxels at most
  for (std::size_t i = 0; i < da.size(); ++i) {
    // Sums in another order: equal to round-off.
    EXPECT_LT((da.points()[i] - db.points()[i]).norm(), 1e-12);
    EXPECT_NEAR(da.normals()[i].norm(), 1.0, 1e-12);
  }
}

TEST(VoxelGridTest, ANonPositiveLeafOrTooManyVoxelsIsAnInputError) {
  const PointCloud cloud = Grid(0.1, 2);
  EXPECT_THAT([&] { (void)VoxelDownsample(cloud, 0.0); },
              ThrowsMessage<InputError>(HasSubstr("voxel grid: leaf 0 m (expected > 0)")));
  const PointCloud wide("W", {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e4, 0, 0)});
  EXPECT_THAT([&] { (void)VoxelDownsample(wide, 1e-3); },
              ThrowsMessage<InputError>(HasSubstr("more than 2^20 voxels")));
}

}  // namespace
}  // namespace clever::perception
