// The localiser on the synthetic Figure 11 scene (three cups on a table, 5 mm range noise): which
// cup is found depends on the guess, a guess far off is recovered by starting at the objects
// near it with several headings, and keep_height holds the model frame's height.
#include "clever/perception/localiser.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "clever/core/error.h"
#include "clever/perception/pose_error.h"
#include "cup_scene.h"

namespace clever::perception {
namespace {

using testing::kDeg;
using testing::MakeCupScene;

Transform Offset(const Transform& X, double dx, double dy, double dyaw_rad) {
  Transform out = X;
  out.p += Eigen::Vector3d(dx, dy, 0.0);
  out.R = Eigen::AngleAxisd(dyaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X.R;
  return out;
}

LocaliserParams SearchingParams() {
  LocaliserParams p;
  p.search_radius_m = 0.15;
  p.yaw_hypotheses = 12;
  return p;
}

class LocaliserOnThreeCups : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new testing::CupScene(MakeCupScene(7)); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  static testing::CupScene* scene_;
};
testing::CupScene* LocaliserOnThreeCups::scene_ = nullptr;

TEST_F(LocaliserOnThreeCups, FindsTheCupAGuessThreeCentimetresAndFifteenDegreesOffPointsAt) {
  const auto& s = *scene_;
  const Transform guess = Offset(s.table.X_WO[1], 0.03, 0.0, 15 * kDeg);
  const Localisation loc =
      Localiser(LocaliserParams{}).Localise(s.model_O, s.table.scene_W, s.table.p_scanner_W, guess);
  ASSERT_TRUE(loc.recognised()) << ToString(loc.recognition.status);
  const PoseError e = ComputePoseError(loc.X_SO(), s.table.X_WO[1]);
  EXPECT_LT(e.translation_m, 0.005);
  EXPECT_LT(e.rotation_rad, 2 * kDeg);
}

TEST_F(LocaliserOnThreeCups, WhichCupIsFoundDependsOnTheGuessAsInTheFigure11) {
  const auto& s = *scene_;
  const Localiser localiser(SearchingParams());
  for (int cup = 0; cup < 3; ++cup) {
    // A hint 4 cm and 40 degrees off, beyond ICP's own reach, next to the cup it points at.
    const Transform guess =
        Offset(s.table.X_WO[static_cast<std::size_t>(cup)], 0.04, -0.02, 40 * kDeg);
    const Localisation loc =
        localiser.Localise(s.model_O, s.table.scene_W, s.table.p_scanner_W, guess);
    ASSERT_TRUE(loc.recognised()) << "cup " << cup << ": " << ToString(loc.recognition.status);
    const PoseError e = ComputePoseError(loc.X_SO(), s.table.X_WO[static_cast<std::size_t>(cup)]);
    EXPECT_LT(e.translation_m, 0.005) << "cup " << cup;
    EXPECT_GT(loc.hypotheses, 1);
  }
}

TEST_F(LocaliserOnThreeCups, KeepingTheHeightFitsOnlyXYAndYaw) {
  const auto& s = *scene_;
  LocaliserParams p = SearchingParams();
  p.icp.keep_height = true;
  Transform guess = Offset(s.table.X_WO[1], 0.02, 0.02, 10 * kDeg);
  guess.p.z() += 0.004;  // a support height known to 4 mm
  const Localisation loc =
      Localiser(p).Localise(s.model_O, s.table.scene_W, s.table.p_scanner_W, guess);
  EXPECT_DOUBLE_EQ(loc.X_SO().p.z(), guess.p.z());
  EXPECT_LT((loc.X_SO().p - s.table.X_WO[1].p).head<2>().norm(), 0.005);
}

TEST_F(LocaliserOnThreeCups, NothingNearTheGuessIsNotRecognised) {
  const auto& s = *scene_;
  Transform guess = s.table.X_WO[1];
  guess.p.x() += 2.0;  // off the table
  const Localisation loc =
      Localiser(SearchingParams()).Localise(s.model_O, s.table.scene_W, s.table.p_scanner_W, guess);
  EXPECT_FALSE(loc.recognised());
}

TEST(LocaliserAboveModel, ACupOneAndAHalfTimesLargerThatTheErrorsLetThroughIsNotRecognised) {
  const testing::CupScene small = MakeCupScene(7);
  const testing::CupScene big = MakeCupScene(7, testing::ScaledCup(1.5));
  LocaliserParams p = SearchingParams();
  p.icp.keep_height = true;
  p.recognition.max_mse_m2 = 1e-3;  // errors alone let anything cup-like through
  p.recognition.max_surface_mse_m2 = 1e-3;
  const Transform guess = Offset(small.table.X_WO[1], 0.02, 0.0, 10 * kDeg);
  const Localisation errors_only =
      Localiser(p).Localise(small.model_O, big.table.scene_W, big.table.p_scanner_W, guess);
  ASSERT_TRUE(errors_only.recognised()) << ToString(errors_only.recognition.status);
  EXPECT_LT(errors_only.above_model_fraction, 0.0);  // not computed
  p.check_above_model = true;
  p.max_above_model_fraction = 0.02;
  const Localisation checked =
      Localiser(p).Localise(small.model_O, big.table.scene_W, big.table.p_scanner_W, guess);
  EXPECT_FALSE(checked.recognised());
  EXPECT_EQ(checked.recognition.status, RecognitionStatus::kSceneAboveModel);
  EXPECT_GT(checked.above_model_fraction, 0.1);
  // The model's own cup is still recognised, nothing of it above the model.
  const Localisation same =
      Localiser(p).Localise(small.model_O, small.table.scene_W, small.table.p_scanner_W, guess);
  ASSERT_TRUE(same.recognised()) << ToString(same.recognition.status);
  EXPECT_LE(same.above_model_fraction, 0.02);
}

TEST(LocaliserParams, RefuseBadSearchSettings) {
  LocaliserParams p;
  p.yaw_hypotheses = 0;
  EXPECT_THROW(Localiser{p}, InputError);
  p = LocaliserParams{};
  p.search_radius_m = -1.0;
  EXPECT_THROW(Localiser{p}, InputError);
  p = LocaliserParams{};
  p.icp.upright = false;
  p.icp.keep_height = true;
  EXPECT_THROW(Localiser{p}, InputError);
  p = LocaliserParams{};
  p.icp.upright = false;
  p.check_above_model = true;  // needs the scan's z up
  EXPECT_THROW(Localiser{p}, InputError);
  p = LocaliserParams{};
  p.max_above_model_fraction = 1.5;
  EXPECT_THROW(Localiser{p}, InputError);
}

}  // namespace
}  // namespace clever::perception
