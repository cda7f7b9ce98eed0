// Scene points above a fitted model (perception/above_model.h): a cup's scan over the model of the
// same cup has none above it, a cup 1.5 times larger whose wall the model lies on has its upper
// wall above, and objects beside the model's footprint do not count.
#include "clever/perception/above_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/synthetic_shapes.h"
#include "cup_scene.h"

namespace clever::perception {
namespace {

const Eigen::Vector3d kScanner(0.0, -0.9, 0.65);  // 0.65 m above the cups' table, 0.9 m away

// The scanner's view (5 mm range noise) of `cup` standing at `p_W`.
PointCloud ViewOfCup(const CupShape& cup, const Eigen::Vector3d& p_W, std::uint64_t seed) {
  Rng rng(seed, "above_model_test");
  Transform X_WO;
  X_WO.p = p_W;
  const PointCloud surface = SampleSurface(cup, 20000, rng).Transformed(X_WO, "W");
  return ScanView(surface, kScanner, 0.005, rng);
}

PointCloud ModelOfCup(std::uint64_t seed) {
  Rng rng(seed, "above_model_model");
  return SampleSurface(CupShape{}, 2000, rng);
}

TEST(AboveModel, TheSameCupHasNoPointAboveItsModel) {
  const AboveModelScore s =
      ScoreAboveModel(ModelOfCup(1), Transform{}, ViewOfCup(CupShape{}, {0, 0, 0}, 2), {});
  EXPECT_GT(s.over, 500u);
  EXPECT_EQ(s.above, 0u);
  EXPECT_DOUBLE_EQ(s.fraction(), 0.0);
}

TEST(AboveModel, ACupOneAndAHalfTimesLargerRisesAboveTheModelLyingOnItsWall) {
  // The large cup's wall through the small cup's on the side facing the scanner (-y), as ICP
  // leaves the model of the small cup on it.
  const PointCloud scene = ViewOfCup(testing::ScaledCup(1.5), {0, 0.02, 0}, 3);
  const AboveModelScore s = ScoreAboveModel(ModelOfCup(1), Transform{}, scene, {});
  EXPECT_GT(s.over, 100u);
  // The upper third of the large cup's wall (0.10 to 0.15 m) stands over the model.
  EXPECT_GT(s.fraction(), 0.15);
}

TEST(AboveModel, ATallerObjectBesideTheModelsFootprintDoesNotCount) {
  PointCloud scene = ViewOfCup(CupShape{}, {0, 0, 0}, 4);
  CupShape tall;
  tall.height_m = 0.3;
  // 15 cm away on the side opposite the model's handle, its own handle 3 cm clear of the model.
  scene.Append(ViewOfCup(tall, {-0.15, 0, 0}, 5));
  const AboveModelScore s = ScoreAboveModel(ModelOfCup(1), Transform{}, scene, {});
  EXPECT_EQ(s.above, 0u);
}

TEST(AboveModel, TheModelsPoseIsApplied) {
  Transform X_WO;
  X_WO.p = Eigen::Vector3d(0.3, 0.1, 0.0);
  X_WO.R = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CupShape tall;
  tall.height_m = 0.2;
  const PointCloud scene = ViewOfCup(tall, X_WO.p, 6);
  EXPECT_GT(ScoreAboveModel(ModelOfCup(1), X_WO, scene, {}).fraction(), 0.3);
  EXPECT_EQ(ScoreAboveModel(ModelOfCup(1), Transform{}, scene, {}).over, 0u);  // elsewhere
}

TEST(AboveModel, BadParametersAreRefusedNamingTheField) {
  AboveModelParams p;
  p.column_radius_m = 0.0;
  EXPECT_THROW(p.Validate(), InputError);
  p = AboveModelParams{};
  p.margin_m = -0.01;
  EXPECT_THROW(p.Validate(), InputError);
  try {
    p.Validate();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("margin_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clever::perception
