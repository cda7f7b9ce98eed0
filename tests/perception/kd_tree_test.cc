#include "clever/perception/kd_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"

namespace clever::perception {
namespace {

PointCloud RandomCloud(Rng& rng, std::size_t n) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) {
    points.emplace_back(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0, 0.2));
  }
  return PointCloud("W", points);
}

// Brute force in single precision, as the tree computes.
std::uint32_t BruteNearest(const KdTree& tree, const Eigen::Vector3f& q, float* best_d2) {
  std::uint32_t best = 0;
  *best_d2 = std::numeric_limits<float>::infinity();
  for (std::uint32_t i = 0; i < tree.size(); ++i) {
    const float d2 = (tree.point(i) - q).squaredNorm();
    if (d2 < *best_d2) {
      *best_d2 = d2;
      best = i;
    }
  }
  return best;
}

TEST(KdTreeTest, NearestWithinReturnsTheCloudsIndexOfTheTrueNearestPoint) {
  Rng rng(1, "kd_tree_test");
  const PointCloud cloud = RandomCloud(rng, 5000);
  const KdTree tree(cloud);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3f q(static_cast<float>(rng.Uniform(-1, 1)),
                            static_cast<float>(rng.Uniform(-1, 1)),
                            static_cast<float>(rng.Uniform(0, 0.2)));
    float brute_d2 = 0.0f;
    const std::uint32_t brute = BruteNearest(tree, q, &brute_d2);
    std::uint32_t index = 0;
    float d2 = 0.0f;
    ASSERT_TRUE(tree.NearestWithin(q, 1.0f, &index, &d2));
    EXPECT_EQ(index, brute) << "trial " << trial;
    EXPECT_FLOAT_EQ(d2, brute_d2);  // summed in another order
    // The index is the cloud's: its point is the cloud's point at that index.
    EXPECT_EQ(tree.point(index), cloud.points()[index].cast<float>());
    // Nothing strictly closer than the nearest.
    EXPECT_FALSE(tree.NearestWithin(q, 0.99999f * std::min(d2, brute_d2), &index, &d2));
  }
}

TEST(KdTreeTest, ApproximateSearchIsWithinItsFactorOfTheNearest) {
  Rng rng(2, "kd_tree_test");
  const KdTree tree(RandomCloud(rng, 5000));
  int worse = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3f q(static_cast<float>(rng.Uniform(-1, 1)),
                            static_cast<float>(rng.Uniform(-1, 1)),
                            static_cast<float>(rng.Uniform(0, 0.2)));
    float brute_d2 = 0.0f;
    BruteNearest(tree, q, &brute_d2);
    std::uint32_t index = 0;
    float d2 = 0.0f;
    ASSERT_TRUE(tree.NearestWithin(q, 1.0f, &index, &d2, 1.0f));
    EXPECT_LE(d2, 2.0f * brute_d2 * (1.0f + 1e-6f)) << "trial " << trial;
    if (d2 > brute_d2) ++worse;
  }
  EXPECT_GT(worse, 0) << "eps = 1 should sometimes settle for a farther point";
}

TEST(KdTreeTest, KNearestAreTheClosestCloudIndicesInOrder) {
  Rng rng(3, "kd_tree_test");
  const PointCloud cloud = RandomCloud(rng, 2000);
  const KdTree tree(cloud);
  std::vector<std::uint32_t> indices;
  std::vector<float> d2;
  const Eigen::Vector3f q(0.1f, -0.2f, 0.1f);
  tree.Nearest(q, 8, &indices, &d2);
  ASSERT_EQ(indices.size(), 8u);
  float brute_d2 = 0.0f;
  EXPECT_EQ(indices[0], BruteNearest(tree, q, &brute_d2));
  for (std::size_t k = 0; k < indices.size(); ++k) {
    EXPECT_FLOAT_EQ((cloud.points()[indices[k]].cast<float>() - q).squaredNorm(), d2[k]);
    if (k > 0) {
      EXPECT_LE(d2[k - 1], d2[k]);
    }
  }
}

TEST(KdTreeTest, SearchingFromANearbyPointThroughItsNeighbourListFindsTheTrueNearest) {
  // A scan-like cloud: a noisy plane, 4 mm spacing. Queries a few mm from a point, bounded by
  // the distance to it (as ICP asks): the list search must agree with the tree's.
  Rng rng(4, "kd_tree_test");
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) {
      points.emplace_back(0.004 * i, 0.004 * j, rng.Normal(0.0, 0.002));
    }
  }
  const PointCloud cloud("W", points);
  KdTree::Params params;
  params.neighbour_list_size = 16;
  const KdTree listed(cloud, params);
  const KdTree plain(cloud);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto hint = static_cast<std::uint32_t>(rng.Uniform(0, 9999.99));
    const Eigen::Vector3f q =
        listed.point(hint) + Eigen::Vector3f(static_cast<float>(rng.Normal(0, 0.002)),
                                             static_cast<float>(rng.Normal(0, 0.002)),
                                             static_cast<float>(rng.Normal(0, 0.002)));
    const float bound = (listed.point(hint) - q).squaredNorm() * (1.0f + 1e-5f) + 1e-12f;
    std::uint32_t i_list = 0, i_tree = 0;
    float d2_list = 0.0f, d2_tree = 0.0f;
    ASSERT_TRUE(listed.NearestWithinNear(q, bound, hint, &i_list, &d2_list));
    ASSERT_TRUE(plain.NearestWithin(q, bound, &i_tree, &d2_tree));
    EXPECT_EQ(i_list, i_tree) << "trial " << trial;
    EXPECT_FLOAT_EQ(d2_list, d2_tree);
  }
}

TEST(KdTreeTest, AnEmptyCloudIsAnInputError) {
  EXPECT_THROW(KdTree(PointCloud("W", {})), InputError);
}

}  // namespace
}  // namespace clever::perception
