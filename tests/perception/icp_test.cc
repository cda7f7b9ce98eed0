#include "clever/perception/icp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/pose_error.h"
#include "clever/perception/synthetic_shapes.h"
#include "cup_scene.h"

namespace clever::perception {
namespace {

using testing::kDeg;

Transform RandomTransform(Rng& rng, double max_dist_m, double max_angle_rad) {
  Eigen::Vector3d axis(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1));
  Eigen::Vector3d dir(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1));
  Transform X;
  X.R = Eigen::AngleAxisd(rng.Uniform(0.0, max_angle_rad), axis.normalized()).toRotationMatrix();
  X.p = rng.Uniform(0.0, max_dist_m) * dir.normalized();
  return X;
}

TEST(IcpTest, PointToPointRecoversAKnownTransformOfANoiseFreeShape) {
  Rng rng(1, "icp_test");
  const CupShape cup;
  const PointCloud model_O = SampleSurface(cup, 2000, rng);
  for (int trial = 0; trial < 5; ++trial) {
    const Transform X_SO = RandomTransform(rng, 1.0, kPi);
    // The scene holds the model's own points: the minimum is exact.
    const KdTree tree(model_O.Transformed(X_SO, "S"));
    const Transform X_init = X_SO * RandomTransform(rng, 0.02, 10.0 * kDeg);
    IcpParams params;
    params.max_iterations = 100;
    params.trim_fraction = 1.0;
    Icp icp(params);
    const IcpResult r = icp.Align(tree, model_O, X_init);
    const PoseError e = ComputePoseError(r.X_SM, X_SO);
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << ": " << ToString(r.status) << " after " << r.iterations
                 << ", " << 1e3 * e.translation_m << " mm, " << e.rotation_rad / kDeg << " deg");
    EXPECT_TRUE(r.usable());
    EXPECT_EQ(r.status, IcpStatus::kConverged);
    // Measured at most 0.7 nm and 1.3e-8 rad (single-precision search, double solve): 10x.
    EXPECT_LT(e.translation_m, 1e-8);
    EXPECT_LT(e.rotation_rad, 1.5e-7);
  }
}

TEST(IcpTest, PointToPlaneRecoversKnownTransformsUnderScannerNoise) {
  Rng rng(2, "icp_test");
  const CupShape cup;
  for (int trial = 0; trial < 5; ++trial) {
    const Transform X_SO = RandomTransform(rng, 1.0, kPi);
    const Eigen::Vector3d p_scanner_S = X_SO * Eigen::Vector3d(0.6, -0.6, 0.5);
    PointCloud scene_S =
        ScanView(SampleSurface(cup, 20000, rng).Transformed(X_SO, "S"), p_scanner_S, 0.005, rng);
    testing::AttachNormals(&scene_S, p_scanner_S);
    KdTree tree(scene_S);
    PointCloud model_O = ScanModel(cup, X_SO, p_scanner_S, 0.005, 0.0, 2000, rng);
    testing::AttachNormals(&model_O, X_SO.inverse() * p_scanner_S);
    const Transform X_init = X_SO * RandomTransform(rng, 0.03, 15.0 * kDeg);
    Icp icp(testing::PointToPlaneParams());
    const IcpResult r = icp.Align(tree, model_O, X_init);
    const PoseError e = ComputePoseError(r.X_SM, X_SO);
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << ": " << ToString(r.status) << " after " << r.iterations
                 << ", " << 1e3 * e.translation_m << " mm, " << e.rotation_rad / kDeg << " deg");
    EXPECT_TRUE(r.usable());
    EXPECT_LT(e.translation_m, 5e-3);
    EXPECT_LT(e.rotation_rad, 2.0 * kDeg);
  }
}

// The accuracy target on the benchmark's data: a 2,000-point model against the
// 30,000-point table scene with its table plane removed, 30 iterations, from 3 cm / 15 degrees off
// in eight directions; with every search over the whole model, and coarse to fine (the first 20
// of the 30 over every 4th model point, the schedule bench/icp_bench.cc times under 10 ms).
void ExpectCupLocalisedWithinFiveMillimetresAndTwoDegrees(const IcpParams& params) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const testing::CupScene s = testing::MakeCupScene(seed);
    const Transform& X_WO = s.table.X_WO[1];
    Icp icp(params);
    double worst_m = 0.0;
    double worst_rad = 0.0;
    for (const Transform& X_init : testing::OffsetStarts(X_WO, 0.03, 15.0 * kDeg)) {
      const IcpResult r = icp.Align(*s.tree, s.model_O, X_init);
      EXPECT_TRUE(r.usable()) << ToString(r.status);
      const PoseError e = ComputePoseError(r.X_SM, X_WO);
      worst_m = std::max(worst_m, e.translation_m);
      worst_rad = std::max(worst_rad, e.rotation_rad);
    }
    std::printf("seed %d: worst %.2f mm %.2f deg over 8 starts (%zu foreground points)\n",
                static_cast<int>(seed), 1e3 * worst_m, worst_rad / kDeg, s.foreground_W.size());
    EXPECT_LE(worst_m, 5e-3) << "seed " << seed;
    EXPECT_LE(worst_rad, 2.0 * kDeg) << "seed " << seed;
  }
}

TEST(IcpTest, LocalisesACupOnATableWithinFiveMillimetresAndTwoDegreesFromThreeCentimetresOff) {
  ExpectCupLocalisedWithinFiveMillimetresAndTwoDegrees(testing::PointToPlaneParams());
}

TEST(IcpTest, CoarseToFineLocalisesTheCupAsWellFromThreeCentimetresOff) {
  IcpParams params = testing::PointToPlaneParams();
  params.coarse_iterations = 15;
  params.coarse_stride = 4;
  ExpectCupLocalisedWithinFiveMillimetresAndTwoDegrees(params);
}

TEST(IcpTest, PointToPlaneLocalisesACupMetresFromTheSceneOrigin) {
  // The table scene moved to where the factory hall's table stands (1.6 m ahead of W's origin):
  // the Gauss-Newton step rotates about the model's centroid, so the distance from the origin
  // does not matter. Same errors as at the origin (seed 1: 1.29 mm, 1.29 deg) within 0.1 mm /
  // 0.1 deg; the 5 mm / 2 deg.
  const testing::CupScene s = testing::MakeCupScene(1);
  Transform X_FW;  // moves the scene from W to a frame F far from its origin
  X_FW.p = Eigen::Vector3d(1.6, 0.3, 0.0);
  PointCloud far_F = s.foreground_W.Transformed(X_FW, "F");
  const KdTree tree(far_F);
  const Transform X_FO = X_FW * s.table.X_WO[1];
  Icp icp(testing::PointToPlaneParams());
  for (const Transform& X_init : testing::OffsetStarts(X_FO, 0.03, 15.0 * kDeg)) {
    const IcpResult r = icp.Align(tree, s.model_O, X_init);
    const PoseError e = ComputePoseError(r.X_SM, X_FO);
    EXPECT_TRUE(r.usable()) << ToString(r.status);
    EXPECT_LE(e.translation_m, 5e-3);
    EXPECT_LE(e.rotation_rad, 2.0 * kDeg);
  }
}

TEST(IcpTest, UprightFitsTurnOnlyAboutTheVerticalAndLocaliseTheCup) {
  // Starts 3 cm off and turned 15 deg about the vertical, both metrics: the fitted rotation is
  // the truth's turned about z only (the truth is upright: its tilt is kept exactly, to
  // round-off); point-to-plane within 5 mm / 2 deg (point-to-point slides about the cup's axis,
  // which only the handle pins: measured up to 2.07 deg here, printed).
  const testing::CupScene s = testing::MakeCupScene(1);
  const Transform& X_WO = s.table.X_WO[1];
  for (IcpMetric metric : {IcpMetric::kPointToPlane, IcpMetric::kPointToPoint}) {
    IcpParams params = testing::PointToPlaneParams();
    params.metric = metric;
    params.upright = true;
    Icp icp(params);
    for (double yaw_deg : {15.0, -15.0}) {
      for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1)}) {
        Transform X_init = X_WO;
        X_init.R =
            Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_WO.R;
        X_init.p += 0.03 * dir.normalized();
        const IcpResult r = icp.Align(*s.tree, s.model_O, X_init);
        ASSERT_TRUE(r.usable()) << ToString(r.status);
        const Eigen::Matrix3d dR = r.X_SM.R * X_WO.R.transpose();
        EXPECT_NEAR(dR(2, 2), 1.0, 1e-12) << "a rotation about z only";
        const PoseError e = ComputePoseError(r.X_SM, X_WO);
        std::printf("upright %s, yaw %+.0f deg: %.2f mm %.2f deg\n",
                    metric == IcpMetric::kPointToPlane ? "point-to-plane" : "point-to-point",
                    yaw_deg, 1e3 * e.translation_m, e.rotation_rad / kDeg);
        if (metric == IcpMetric::kPointToPlane) {
          EXPECT_LE(e.translation_m, 5e-3);
          EXPECT_LE(e.rotation_rad, 2.0 * kDeg);
        }
      }
    }
  }
}

TEST(IcpTest, BoundingTheSearchByTheLastMatchChangesNothing) {
  const testing::CupScene s = testing::MakeCupScene(4);
  IcpParams bounded = testing::PointToPlaneParams();
  IcpParams unbounded = bounded;
  unbounded.bound_search_by_last_match = false;
  Icp a(bounded);
  Icp b(unbounded);
  for (const Transform& X_init : testing::OffsetStarts(s.table.X_WO[1], 0.03, 15.0 * kDeg)) {
    const IcpResult ra = a.Align(*s.tree, s.model_O, X_init);
    const IcpResult rb = b.Align(*s.tree, s.model_O, X_init);
    EXPECT_EQ(ra.iterations, rb.iterations);
    EXPECT_EQ(ra.correspondences, rb.correspondences);
    // Same nearest points (ties aside): the same transform to round-off.
    EXPECT_LT(ComputePoseError(ra.X_SM, rb.X_SM).translation_m, 1e-9);
  }
}

TEST(IcpTest, NeighbourListsOfTheSceneChangeNothing) {
  // The list search is exact: the same matches, iterations and transform as the tree's.
  const testing::CupScene s = testing::MakeCupScene(4);
  KdTree::Params params;
  params.neighbour_list_size = 16;
  const KdTree listed(s.foreground_W, params);
  Icp icp(testing::PointToPlaneParams());
  for (const Transform& X_init : testing::OffsetStarts(s.table.X_WO[1], 0.03, 15.0 * kDeg)) {
    const IcpResult a = icp.Align(listed, s.model_O, X_init);
    const IcpResult b = icp.Align(*s.tree, s.model_O, X_init);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.correspondences, b.correspondences);
    EXPECT_EQ(a.mse_m2, b.mse_m2);
    EXPECT_LT(ComputePoseError(a.X_SM, b.X_SM).translation_m, 1e-12);
  }
}

TEST(IcpTest, SearchingInMortonOrderFindsTheSameMatchesAsAnyOrder) {
  // The same model with its points reversed: Align sorts both into the same order, so the result
  // is identical, not only close.
  const testing::CupScene s = testing::MakeCupScene(8);
  std::vector<Eigen::Vector3d> points(s.model_O.points().rbegin(), s.model_O.points().rend());
  std::vector<Eigen::Vector3d> normals(s.model_O.normals().rbegin(), s.model_O.normals().rend());
  const PointCloud reversed("O", points, normals);
  Icp icp(testing::PointToPlaneParams());
  const Transform X_init = testing::OffsetStarts(s.table.X_WO[1], 0.03, 15.0 * kDeg)[4];
  const IcpResult a = icp.Align(*s.tree, s.model_O, X_init);
  const IcpResult b = icp.Align(*s.tree, reversed, X_init);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.correspondences, b.correspondences);
  EXPECT_EQ(a.mse_m2, b.mse_m2);
  // Same matches, summed in a different order in the solve: equal to round-off (1e-12 m).
  EXPECT_LT(ComputePoseError(a.X_SM, b.X_SM).translation_m, 1e-12);
}

TEST(IcpTest, ApproximateSearchStaysWithinTheAccuracyTarget) {
  // nanoflann's eps = 1 (a match at most sqrt(2) times farther than the nearest): the worst error
  // over the eight starts, exact and approximate, is printed; both within 5 mm / 2 deg on seed 1.
  const testing::CupScene s = testing::MakeCupScene(1);
  for (double eps : {0.0, 1.0}) {
    IcpParams params = testing::PointToPlaneParams();
    params.search_eps = eps;
    Icp icp(params);
    PoseError worst;
    for (const Transform& X_init : testing::OffsetStarts(s.table.X_WO[1], 0.03, 15.0 * kDeg)) {
      const IcpResult r = icp.Align(*s.tree, s.model_O, X_init);
      const PoseError e = ComputePoseError(r.X_SM, s.table.X_WO[1]);
      worst.translation_m = std::max(worst.translation_m, e.translation_m);
      worst.rotation_rad = std::max(worst.rotation_rad, e.rotation_rad);
    }
    std::printf("eps %.1f: worst %.3f mm %.3f deg\n", eps, 1e3 * worst.translation_m,
                worst.rotation_rad / kDeg);
    EXPECT_LE(worst.translation_m, 5e-3);
    EXPECT_LE(worst.rotation_rad, 2.0 * kDeg);
  }
}

TEST(IcpTest, CoarseIterationsMustLeaveAtLeastOneFineOne) {
  IcpParams p;
  p.coarse_iterations = p.max_iterations;
  EXPECT_THAT([&] { Icp icp(p); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "icp: coarse_iterations = 30 (expected >= 0 and < max_iterations)")));
  p = IcpParams{};
  p.coarse_stride = 0;
  EXPECT_THROW(Icp{p}, InputError);
  p = IcpParams{};
  p.search_eps = -1.0;
  EXPECT_THROW(Icp{p}, InputError);
}

TEST(IcpTest, StopsEarlyWhenTheTransformNoLongerChanges) {
  Rng rng(5, "icp_test");
  const CupShape cup;
  const PointCloud model_O = SampleSurface(cup, 2000, rng);
  const KdTree tree(model_O);  // the scene is the model itself: exact matches at the truth
  IcpParams params;
  params.max_iterations = 200;
  Icp icp(params);
  const IcpResult r = icp.Align(tree, model_O, RandomTransform(rng, 0.01, 5.0 * kDeg));
  EXPECT_EQ(r.status, IcpStatus::kConverged);
  EXPECT_LT(r.iterations, 200);
  EXPECT_LT(ComputePoseError(r.X_SM, Transform{}).translation_m, 1e-5);
  EXPECT_LT(r.mse_m2, 1e-10);
  EXPECT_DOUBLE_EQ(r.inlier_fraction, 0.9);  // the trim keeps 90 % of the model
}

TEST(IcpTest, ReportsTooFewCorrespondencesWhenTheModelIsFarFromTheScene) {
  const testing::CupScene s = testing::MakeCupScene(6);
  Transform far = s.table.X_WO[1];
  far.p.z() += 1.0;
  Icp icp(testing::PointToPlaneParams());
  const IcpResult r = icp.Align(*s.tree, s.model_O, far);
  EXPECT_EQ(r.status, IcpStatus::kTooFewCorrespondences);
  EXPECT_FALSE(r.usable());
  EXPECT_EQ(r.iterations, 1);
}

TEST(IcpTest, PointToPlaneOnASceneWithoutNormalsIsInvalidInput) {
  Rng rng(7, "icp_test");
  const PointCloud model_O = SampleSurface(CupShape{}, 500, rng);
  const KdTree tree(PointCloud("W", model_O.points()));
  Icp icp(testing::PointToPlaneParams());
  EXPECT_EQ(icp.Align(tree, model_O, Transform{}).status, IcpStatus::kInvalidInput);
  EXPECT_EQ(icp.Align(tree, PointCloud("O", {}), Transform{}).status, IcpStatus::kInvalidInput);
}

TEST(IcpTest, ParametersOutOfRangeAreRejectedWithTheFieldAndItsBounds) {
  IcpParams p;
  p.trim_fraction = 1.5;
  EXPECT_THAT([&] { Icp icp(p); }, ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                                       "icp: trim_fraction = 1.5 (expected in (0, 1])")));
  p = IcpParams{};
  p.max_correspondence_distance_m = 0.0;
  EXPECT_THROW(Icp{p}, InputError);
  p = IcpParams{};
  p.max_iterations = 0;
  EXPECT_THROW(Icp{p}, InputError);
}

}  // namespace
}  // namespace clever::perception
