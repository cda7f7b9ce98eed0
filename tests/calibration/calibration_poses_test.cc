#include "clever/calibration/calibration_poses.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "calibration_test_util.h"
#include "clever/core/error.h"

namespace clever::calibration {
namespace {

using ::testing::HasSubstr;

double TiltAngle_rad(const Eigen::Matrix3d& R_WS_home, const Eigen::Matrix3d& R_WS) {
  return Eigen::AngleAxisd(R_WS_home.transpose() * R_WS).angle();
}

TEST(CalibrationPoses, TheDefaultSixPosesWithin90DegreesAreWellConditioned) {
  const auto set = DefaultCalibrationOrientations(testing::GripperDownHome());
  ASSERT_EQ(set.size(), 6u);
  const PoseSetCondition c = ConditionOfPoseSet(set);
  std::printf("default set (6 poses, max tilt 90 deg): force cond %.4f, torque cond %.4f\n",
              c.force, c.torque);
  // A ring of 6 at 90 deg: mean gravity direction 0, so the force matrix has cond 1; the torque one
  // sqrt(6 / 3) = 1.414 (t_bias block 6, m c block sum(I - d d^T) = diag(3, 3, 6) in the ring's
  // frame).
  EXPECT_NEAR(c.force, 1.0, 1e-9);
  EXPECT_NEAR(c.torque, std::sqrt(2.0), 1e-9);
}

TEST(CalibrationPoses, ConditionNumbersForEveryCountAndTiltAreReported) {
  for (double tilt_deg : {10.0, 20.0, 30.0, 45.0, 60.0, 90.0, 120.0, 180.0}) {
    for (int count = 3; count <= 8; ++count) {
      const auto set =
          DefaultCalibrationOrientations(testing::GripperDownHome(), tilt_deg * kPi / 180.0, count);
      const PoseSetCondition c = ConditionOfPoseSet(set);
      std::printf("max tilt %5.1f deg, %d poses: force cond %7.3f, torque cond %7.3f\n", tilt_deg,
                  count, c.force, c.torque);
      EXPECT_LE(c.Worst(), PayloadCalibrationParams{}.max_condition_number);
    }
  }
}

TEST(CalibrationPoses, EveryOrientationStaysWithinTheMaximumTiltFromHome) {
  const Eigen::Matrix3d home = testing::GripperDownHome() * testing::Rot(0.4, {0, 0, 1});
  for (double tilt_deg : {30.0, 60.0, 90.0, 180.0}) {
    for (int count = 3; count <= 8; ++count) {
      for (const auto& R_WS : DefaultCalibrationOrientations(home, tilt_deg * kPi / 180.0, count)) {
        EXPECT_LE(TiltAngle_rad(home, R_WS), tilt_deg * kPi / 180.0 + 1e-9);
        EXPECT_NEAR((R_WS.transpose() * R_WS - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
      }
    }
  }
}

TEST(CalibrationPoses, AFullTurnAllowsTheOctahedronOfGravityDirections) {
  // With 180 deg allowed, 6 poses can put gravity along +-x, +-y, +-z of S: force cond 1, torque
  // sqrt(6/4) = 1.225.
  const PoseSetCondition c =
      ConditionOfPoseSet(DefaultCalibrationOrientations(testing::GripperDownHome(), kPi, 6));
  EXPECT_NEAR(c.force, 1.0, 1e-9);
  EXPECT_NEAR(c.torque, std::sqrt(1.5), 1e-9);
}

TEST(CalibrationPoses, PoseCountsOutsideThreeToEightAreRefused) {
  EXPECT_THAT(
      [] { DefaultCalibrationOrientations(testing::GripperDownHome(), 1.0, 2); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("pose count must be in [3, 8], got 2")));
  EXPECT_THAT([] { DefaultCalibrationOrientations(testing::GripperDownHome(), 1.0, 9); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("got 9")));
}

TEST(CalibrationPoses, ATiltTooSmallToConditionTheProblemIsRefused) {
  EXPECT_THAT(
      [] { DefaultCalibrationOrientations(testing::GripperDownHome(), 2.0 * kPi / 180.0, 6); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("allow a larger tilt from home")));
}

}  // namespace
}  // namespace clever::calibration
