#include "clever/perception/recognition.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "clever/core/error.h"
#include "clever/perception/pose_error.h"
#include "cup_scene.h"

namespace clever::perception {
namespace {

using testing::kDeg;

// The model aligned to what stands at the middle place, from 3 cm / 15 degrees off.
IcpResult AlignAtMiddle(const KdTree& tree, const PointCloud& model_O, const Transform& X_WO) {
  Icp icp(testing::PointToPlaneParams());
  return icp.Align(tree, model_O, testing::OffsetStarts(X_WO, 0.03, 15.0 * kDeg)[0]);
}

TEST(RecognitionTest, TheThresholdAcceptsTheSameCupAndRejectsABoxAndABiggerCup) {
  const RecognitionParams params;
  // The same cup.
  const testing::CupScene same = testing::MakeCupScene(11);
  const IcpResult r_same = AlignAtMiddle(*same.tree, same.model_O, same.table.X_WO[1]);
  // A cup 1.5 times as large in the scene (the model stays the small one).
  CupShape big;
  big.radius_m *= 1.5;
  big.height_m *= 1.5;
  big.handle_radius_m *= 1.5;
  const testing::CupScene bigger = testing::MakeCupScene(11, big);
  const IcpResult r_big = AlignAtMiddle(*bigger.tree, same.model_O, bigger.table.X_WO[1]);
  // A box of the cup's size where the cup stood.
  Rng rng(11, "box_scene");
  const Transform& X_WB = same.table.X_WO[1];
  PointCloud box_W = ScanView(SampleSurface(BoxShape{}, 4000, rng).Transformed(X_WB, "W"),
                              same.table.p_scanner_W, 0.005, rng);
  testing::AttachNormals(&box_W, same.table.p_scanner_W);
  const KdTree box_tree(box_W);
  const IcpResult r_box = AlignAtMiddle(box_tree, same.model_O, X_WB);

  std::printf("mse: same %.3g (inliers %.2f), bigger %.3g (%.2f), box %.3g (%.2f) m^2\n",
              r_same.mse_m2, r_same.inlier_fraction, r_big.mse_m2, r_big.inlier_fraction,
              r_box.mse_m2, r_box.inlier_fraction);
  std::printf("surface mse: same %.3g, bigger %.3g, box %.3g m^2\n", r_same.surface_mse_m2,
              r_big.surface_mse_m2, r_box.surface_mse_m2);
  EXPECT_TRUE(Recognise(r_same, params).recognised());
  EXPECT_FALSE(Recognise(r_big, params).recognised()) << ToString(Recognise(r_big, params).status);
  EXPECT_FALSE(Recognise(r_box, params).recognised()) << ToString(Recognise(r_box, params).status);
}

// Figure 11: three similar cups; the initial guess decides which one ICP converges to, and each
// is recognised with its own pose.
TEST(RecognitionTest, TheInitialGuessDecidesWhichOfThreeCupsIsFound) {
  const testing::CupScene s = testing::MakeCupScene(12);
  Icp icp(testing::PointToPlaneParams());
  for (std::size_t cup = 0; cup < s.table.X_WO.size(); ++cup) {
    // The guess: 3 cm off this cup, with the middle cup's orientation turned by 15 degrees.
    Transform guess = s.table.X_WO[cup];
    guess.R = Eigen::AngleAxisd(15.0 * kDeg, Eigen::Vector3d::UnitZ()) * s.table.X_WO[cup].R;
    guess.p += Eigen::Vector3d(0.02, -0.02, 0.01);
    const Recognition r = Recognise(icp.Align(*s.tree, s.model_O, guess), RecognitionParams{});
    EXPECT_TRUE(r.recognised()) << "cup " << cup << ": " << ToString(r.status);
    for (std::size_t other = 0; other < s.table.X_WO.size(); ++other) {
      const PoseError e = ComputePoseError(r.icp.X_SM, s.table.X_WO[other]);
      if (other == cup) {
        // The accuracy target.
        EXPECT_LT(e.translation_m, 5e-3) << "cup " << cup;
        EXPECT_LT(e.rotation_rad, 2.0 * kDeg) << "cup " << cup;
      } else {
        EXPECT_GT(e.translation_m, 0.1) << "cup " << cup << " converged to cup " << other;
      }
    }
  }
}

TEST(RecognitionTest, AnUnusableAlignmentIsNeverRecognised) {
  IcpResult failed;
  failed.status = IcpStatus::kTooFewCorrespondences;
  failed.mse_m2 = 0.0;
  failed.inlier_fraction = 1.0;
  EXPECT_EQ(Recognise(failed, RecognitionParams{}).status, RecognitionStatus::kAlignmentFailed);
  IcpResult sparse;
  sparse.status = IcpStatus::kConverged;
  sparse.mse_m2 = 1e-6;
  sparse.inlier_fraction = 0.2;
  EXPECT_EQ(Recognise(sparse, RecognitionParams{}).status, RecognitionStatus::kTooFewInliers);
}

TEST(RecognitionTest, ParametersOutOfRangeAreRejected) {
  RecognitionParams p;
  p.max_mse_m2 = -1.0;
  EXPECT_THAT([&] { p.Validate(); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("max_mse_m2 = -1")));
  p = RecognitionParams{};
  p.max_surface_mse_m2 = 0.0;
  EXPECT_THAT([&] { p.Validate(); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("max_surface_mse_m2 = 0")));
}

TEST(RecognitionTest,
     BothErrorsMustBeWithinTheirThresholdsAndOnlyThePointToPointOneWithoutNormals) {
  const RecognitionParams params;
  IcpResult fit;
  fit.status = IcpStatus::kConverged;
  fit.inlier_fraction = 0.9;
  fit.mse_m2 = 1.5e-5;
  fit.surface_mse_m2 = 4e-6;
  EXPECT_TRUE(Recognise(fit, params).recognised());
  IcpResult on_a_box = fit;  // lies on the faces, but its matches are far apart along them
  on_a_box.mse_m2 = 1.8e-4;
  EXPECT_EQ(Recognise(on_a_box, params).status, RecognitionStatus::kMseAboveThreshold);
  IcpResult larger = fit;  // close samples, but off the surface
  larger.surface_mse_m2 = 1.9e-5;
  EXPECT_EQ(Recognise(larger, params).status, RecognitionStatus::kSurfaceMseAboveThreshold);
  IcpResult without_normals = fit;
  without_normals.surface_mse_m2 = -1.0;
  EXPECT_TRUE(Recognise(without_normals, params).recognised());
}

}  // namespace
}  // namespace clever::perception
