// Where the platform goes for the object's part of a replayed motion: a turn in place, then a drive
// along the new heading (Replay::MovedPose), and how far a path placed from there is from the
// taught one relative to the arm's first joint, the taught path turned about that joint's vertical
// axis to fit best (Replay::PlacementMismatch). Expected values by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/types.h"
#include "clever/skills/replay.h"

namespace clever::skills {
namespace {

constexpr double kDeg = kPi / 180.0;

std::vector<Eigen::Vector3d> TaughtPath() {
  // Relative to the first joint: above the object, down to it, up (a grasp 0.5 m ahead).
  return {{0.45, 0.10, 0.40}, {0.50, 0.0, 0.30}, {0.50, 0.0, 0.45}, {0.40, -0.05, 0.45}};
}

std::vector<Eigen::Vector3d> Turned(const std::vector<Eigen::Vector3d>& path, double yaw_rad) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3d> out;
  out.reserve(path.size());
  for (const Eigen::Vector3d& p : path) out.push_back(R * p);
  return out;
}

TEST(ReplayPlatformMove, TheMovedPoseIsTurnedFirstThenDrivenAlongTheNewHeading) {
  const Pose2 start{1.0, 2.0, 90.0 * kDeg};
  const Pose2 p = Replay::MovedPose(start, {30.0 * kDeg, 0.2});
  EXPECT_NEAR(p.phi_rad, 120.0 * kDeg, 1e-12);
  EXPECT_NEAR(p.x_m, 1.0 + 0.2 * std::cos(120.0 * kDeg), 1e-12);
  EXPECT_NEAR(p.y_m, 2.0 + 0.2 * std::sin(120.0 * kDeg), 1e-12);
}

TEST(ReplayPlatformMove, NoMoveLeavesThePoseAsItIs) {
  const Pose2 start{-0.6, 0.1, 0.3};
  const Pose2 p = Replay::MovedPose(start, {});
  EXPECT_EQ(p.x_m, start.x_m);
  EXPECT_EQ(p.y_m, start.y_m);
  EXPECT_EQ(p.phi_rad, start.phi_rad);
}

TEST(ReplayPlatformMove, APathTurnedAboutTheFirstJointMismatchesByNothing) {
  for (const double yaw_deg : {-120.0, -25.0, 0.0, 40.0, 170.0}) {
    EXPECT_NEAR(Replay::PlacementMismatch(TaughtPath(), Turned(TaughtPath(), yaw_deg * kDeg)), 0.0,
                1e-12)
        << yaw_deg;
  }
}

TEST(ReplayPlatformMove, APathSixCentimetresFartherOutMismatchesBySixCentimetres) {
  // Every point moved 6 cm along the first joint's x (the object farther than taught, straight
  // ahead): the best turn is none, every point 6 cm off.
  std::vector<Eigen::Vector3d> now = TaughtPath();
  for (Eigen::Vector3d& p : now) p.x() += 0.06;
  EXPECT_NEAR(Replay::PlacementMismatch(TaughtPath(), now), 0.06, 1e-3);
  // Turned as well: the same.
  EXPECT_NEAR(Replay::PlacementMismatch(TaughtPath(), Turned(now, 35.0 * kDeg)), 0.06, 1e-3);
}

TEST(ReplayPlatformMove, APathRaisedIsOffByTheRiseWhateverTheTurn) {
  std::vector<Eigen::Vector3d> now = Turned(TaughtPath(), -50.0 * kDeg);
  for (Eigen::Vector3d& p : now) p.z() += 0.03;
  EXPECT_NEAR(Replay::PlacementMismatch(TaughtPath(), now), 0.03, 1e-12);
}

TEST(ReplayPlatformMove, TheWorstPointDecides) {
  std::vector<Eigen::Vector3d> now = TaughtPath();
  now[1].z() -= 0.04;  // one point 4 cm lower (no turn fits better: the rise is vertical)
  EXPECT_NEAR(Replay::PlacementMismatch(TaughtPath(), now), 0.04, 1e-12);
}

TEST(ReplayPlatformMove, PathsOfDifferentLengthsAreAnError) {
  std::vector<Eigen::Vector3d> now = TaughtPath();
  now.pop_back();
  EXPECT_THROW((void)Replay::PlacementMismatch(TaughtPath(), now), InputError);
}

}  // namespace
}  // namespace clever::skills
