// Objects apart from each other in a foreground cloud become separate clusters.
#include "clever/perception/grid_clusters.h"

#include <gtest/gtest.h>

#include <vector>

#include "clever/core/error.h"

namespace clever::perception {
namespace {

// A 4 x 4 x 4 block of points 5 mm apart starting at `corner`.
std::vector<Eigen::Vector3d> Block(const Eigen::Vector3d& corner) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) out.push_back(corner + 0.005 * Eigen::Vector3d(i, j, k));
  return out;
}

TEST(GridClusters, TwoBlocksTenCentimetresApartAreTwoClustersInIndexOrder) {
  std::vector<Eigen::Vector3d> pts = Block({0.3, 0.0, 0.8});
  const std::vector<Eigen::Vector3d> b = Block({0.0, 0.0, 0.8});
  pts.insert(pts.end(), b.begin(), b.end());
  const auto clusters = GridClusters(PointCloud("W", pts), GridClusterParams{});
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].front(), 0u);  // the first block's points come first
  EXPECT_EQ(clusters[0].size(), 64u);
  EXPECT_EQ(clusters[1].front(), 64u);
  EXPECT_EQ(clusters[1].size(), 64u);
}

TEST(GridClusters, BlocksTouchingAcrossACellBoundaryAreOneCluster) {
  std::vector<Eigen::Vector3d> pts = Block({0.005, 0.0, 0.8});
  const std::vector<Eigen::Vector3d> b = Block({0.025, 0.0, 0.8});  // 5 mm gap
  pts.insert(pts.end(), b.begin(), b.end());
  EXPECT_EQ(GridClusters(PointCloud("W", pts), GridClusterParams{}).size(), 1u);
}

TEST(GridClusters, StrayReturnsBelowTheMinimumAreDropped) {
  std::vector<Eigen::Vector3d> pts = Block({0.0, 0.0, 0.8});
  pts.emplace_back(0.5, 0.5, 0.8);
  const auto clusters = GridClusters(PointCloud("W", pts), GridClusterParams{});
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].size(), 64u);
}

TEST(GridClusters, RefusesANonPositiveCell) {
  GridClusterParams p;
  p.cell_m = 0.0;
  EXPECT_THROW((void)GridClusters(PointCloud("W", Block({0, 0, 0})), p), InputError);
}

}  // namespace
}  // namespace clever::perception
