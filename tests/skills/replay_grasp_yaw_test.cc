// The heading at which the object's part of the motion is placed with grasp_about_axis: the
// arm's (the object meeting the arm as taught) while the object's feature stays within the bound
// of its taught place in the grasp or of the opposite side; beyond, turned back toward the
// object's heading until the feature is at the bound; with an obstacle test, the nearest heading
// within the bound that passes it. Expected values by hand, 30 degree bound.
#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/types.h"
#include "clever/skills/replay.h"

namespace clever::skills {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kBound = 30.0 * kDeg;

double FeatureTurnDeg(double found, double placed) { return WrapAngle(found - placed) / kDeg; }

TEST(ReplayGraspYaw, WithinTheBoundTheArmsHeadingIsKept) {
  EXPECT_NEAR(Replay::GraspYaw(20.0 * kDeg, 0.0, kBound), 0.0, 1e-12);
  EXPECT_NEAR(Replay::GraspYaw(-10.0 * kDeg, 15.0 * kDeg, kBound), 15.0 * kDeg, 1e-12);
}

TEST(ReplayGraspYaw, BeyondTheBoundTheFeatureEndsAtTheBound) {
  // Found 57 degrees from the arm's heading: placed 27 degrees from it, the feature 30 from its
  // taught place.
  const double placed = Replay::GraspYaw(57.0 * kDeg, 0.0, kBound);
  EXPECT_NEAR(placed / kDeg, 27.0, 1e-9);
  EXPECT_NEAR(FeatureTurnDeg(57.0 * kDeg, placed), 30.0, 1e-9);
  // The other way: found -69 degrees, the arm at +17: the feature -86 off, brought to -30.
  const double other = Replay::GraspYaw(-69.0 * kDeg, 17.0 * kDeg, kBound);
  EXPECT_NEAR(FeatureTurnDeg(-69.0 * kDeg, other), -30.0, 1e-9);
  EXPECT_NEAR(other / kDeg, -39.0, 1e-9);
}

TEST(ReplayGraspYaw, TheFeatureOnTheOppositeSideIsAsGoodAsOnItsTaughtSide) {
  // Half a turn from the arm's heading (and 6 degrees): the feature opposite its taught place,
  // within the bound of it: the arm's heading kept.
  EXPECT_NEAR(Replay::GraspYaw(186.0 * kDeg, 0.0, kBound), 0.0, 1e-12);
  // 100 degrees: 80 from the opposite side, nearer than from the taught one (100): brought to
  // 30 from the opposite side, the feature 150 degrees from its taught place.
  const double placed = Replay::GraspYaw(100.0 * kDeg, 0.0, kBound);
  EXPECT_NEAR(FeatureTurnDeg(100.0 * kDeg, placed), 150.0, 1e-9);
  EXPECT_NEAR(placed / kDeg, -50.0, 1e-9);
}

TEST(ReplayGraspYaw, ABoundOfZeroPlacesThePartAsTheObjectWasFoundOrHalfATurnFromIt) {
  EXPECT_NEAR(Replay::GraspYaw(40.0 * kDeg, 0.0, 0.0) / kDeg, 40.0, 1e-9);
  EXPECT_NEAR(Replay::GraspYaw(150.0 * kDeg, 0.0, 0.0) / kDeg, -30.0, 1e-9);
}

TEST(ReplayClearGraspYaw, AClearNearestHeadingIsGraspYawsOwn) {
  const auto all_clear = [](double) { return true; };
  EXPECT_NEAR(Replay::ClearGraspYaw(57.0 * kDeg, 0.0, kBound, 5.0 * kDeg, all_clear) / kDeg, 27.0,
              1e-9);
}

TEST(ReplayClearGraspYaw, AnObstacleThereGivesTheNearestClearHeadingWithinTheBound) {
  // Found at 0, the arm at 0: headings -30 to 30 keep the feature within the bound (and 150 to
  // 210). Everything from -12 to +22 degrees blocked: 5 degree steps from 0 reach -15 first.
  const auto blocked = [](double yaw) { return yaw < -12.0 * kDeg || yaw > 22.0 * kDeg; };
  EXPECT_NEAR(Replay::ClearGraspYaw(0.0, 0.0, kBound, 5.0 * kDeg, blocked) / kDeg, -15.0, 1e-9);
  // Blocked from -40 to 40: none within -30..30; the opposite side, 150 to 210, is: 5 degree steps
  // reach 150 (and -150) at the 30th; +150 comes first.
  const auto wide = [](double yaw) { return std::abs(yaw) > 40.0 * kDeg; };
  EXPECT_NEAR(Replay::ClearGraspYaw(0.0, 0.0, kBound, 5.0 * kDeg, wide) / kDeg, 150.0, 1e-9);
}

TEST(ReplayClearGraspYaw, NothingClearFallsBackToGraspYaw) {
  const auto none = [](double) { return false; };
  EXPECT_NEAR(Replay::ClearGraspYaw(57.0 * kDeg, 0.0, kBound, 5.0 * kDeg, none) / kDeg, 27.0, 1e-9);
}

}  // namespace
}  // namespace clever::skills
