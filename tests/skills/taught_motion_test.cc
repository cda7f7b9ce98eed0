// A taught motion is stored relative to the frames it was taught against and replayed where those
// frames stand now: a grasp taught on a cup follows the cup when it is moved and turned.
#include "clever/skills/taught_motion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "clever/core/error.h"

namespace clever::skills {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Transform Pose(double x, double y, double z, double yaw_rad, double pitch_rad = 0.0) {
  Transform X;
  X.p = Eigen::Vector3d(x, y, z);
  X.R = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
  return X;
}

double Distance(const Transform& a, const Transform& b) {
  return (a.p - b.p).norm() + Eigen::AngleAxisd(a.R.transpose() * b.R).angle();
}

// Taught: approach and grasp on the cup at X_WO, lift in the cup's frame, carry to the container
// at X_WC and open there; the retreat in W.
struct Taught {
  Transform X_WO = Pose(1.6, 0.0, 0.74, 0.3);
  Transform X_WC = Pose(1.2, -0.6, 0.70, -0.5);
  std::vector<Transform> X_WT = {Pose(1.45, 0.05, 0.85, 0.2, 0.4), Pose(1.55, 0.02, 0.80, 0.3),
                                 Pose(1.55, 0.02, 0.95, 0.3), Pose(1.2, -0.6, 0.85, -0.4),
                                 Pose(1.0, -0.4, 1.0, 0.0)};
  TaughtMotion motion;
  Taught() {
    motion.Append(TaughtMotion::Relative(0.0, "cup", X_WO, X_WT[0], 0.05, "approach"));
    motion.Append(TaughtMotion::Relative(2.0, "cup", X_WO, X_WT[1], 0.0, "grasp"));
    motion.Append(TaughtMotion::Relative(3.0, "cup", X_WO, X_WT[2], 0.0, "lift"));
    motion.Append(TaughtMotion::Relative(6.0, "container", X_WC, X_WT[3], 0.05, "place"));
    motion.Append(TaughtMotion::Relative(8.0, kWorldFrame, Transform{}, X_WT[4], 0.05, "retreat"));
  }
};

TEST(TaughtMotionTest, ReplayedWhereItWasTaughtItGivesBackTheTaughtPoses) {
  const Taught t;
  const std::vector<WorldWaypoint> w = t.motion.InWorld({{"cup", t.X_WO}, {"container", t.X_WC}});
  ASSERT_EQ(w.size(), t.X_WT.size());
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_LT(Distance(w[i].X_WT, t.X_WT[i]), 1e-12) << i;
  EXPECT_EQ(w[1].phase, "grasp");
  EXPECT_EQ(w[1].gripper_opening_m, 0.0);
  EXPECT_EQ(t.motion.frames(), (std::vector<std::string>{"cup", "container", kWorldFrame}));
  EXPECT_DOUBLE_EQ(t.motion.duration_s(), 8.0);
}

TEST(TaughtMotionTest, EachWaypointMovesRigidlyWithItsOwnFrameOnly) {
  const Taught t;
  // The cup moved 0.2 m and turned 60 degrees; the container turned about its own origin.
  const Transform D_cup = Pose(0.1, 0.2, 0.0, 60.0 * kPi / 180.0);
  const Transform X_WO_now = D_cup * t.X_WO;
  const Transform X_WC_now = t.X_WC * Pose(0.0, 0.0, 0.0, -0.7);
  const auto w = t.motion.InWorld({{"cup", X_WO_now}, {"container", X_WC_now}});
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(Distance(w[i].X_WT, D_cup * t.X_WT[i]), 1e-12);
  const Transform place_now = X_WC_now * t.X_WC.inverse() * t.X_WT[3];
  EXPECT_LT(Distance(w[3].X_WT, place_now), 1e-12);
  // The TCP keeps its pose relative to the moved cup: what the grasp needs.
  EXPECT_LT(Distance(X_WO_now.inverse() * w[1].X_WT, t.X_WO.inverse() * t.X_WT[1]), 1e-12);
  EXPECT_LT(Distance(w[4].X_WT, t.X_WT[4]), 1e-12);  // taught in W: stays
}

TEST(TaughtMotionTest, BetweenWaypointsThePoseIsInterpolatedInTheWorld) {
  const Taught t;
  const FramePoses now = {{"cup", t.X_WO}, {"container", t.X_WC}};
  // Halfway from the lift (3 s) to the place (6 s): the two placed in W, then blended.
  const WorldWaypoint mid = t.motion.At(4.5, now);
  EXPECT_LT((mid.X_WT.p - 0.5 * (t.X_WT[2].p + t.X_WT[3].p)).norm(), 1e-12);
  const double full = Eigen::AngleAxisd(t.X_WT[2].R.transpose() * t.X_WT[3].R).angle();
  const double half = Eigen::AngleAxisd(t.X_WT[2].R.transpose() * mid.X_WT.R).angle();
  EXPECT_NEAR(half, 0.5 * full, 1e-9);
  EXPECT_EQ(mid.phase, "lift");  // the earlier waypoint's command holds
  EXPECT_EQ(mid.gripper_opening_m, 0.0);
  EXPECT_LT(Distance(t.motion.At(-1.0, now).X_WT, t.X_WT[0]), 1e-12);  // clamped to the span
  EXPECT_LT(Distance(t.motion.At(20.0, now).X_WT, t.X_WT[4]), 1e-12);
  EXPECT_LT(Distance(t.motion.At(2.0, now).X_WT, t.X_WT[1]), 1e-12);  // at a waypoint: it
}

TEST(TaughtMotionTest, AFrameWithoutAPoseNowIsAnInputErrorNamingIt) {
  const Taught t;
  EXPECT_THAT(
      [&] {
        (void)t.motion.InWorld({{"cup", t.X_WO}});
      },
      ThrowsMessage<InputError>(HasSubstr("frame 'container'")));
}

TEST(TaughtMotionTest, BadWaypointsAreRejectedNamingTheirIndex) {
  TaughtMotion m;
  m.Append(TaughtMotion::Relative(1.0, "cup", Transform{}, Transform{}, 0.05, "approach"));
  TaughtWaypoint back = m.waypoints()[0];
  back.t_s = 0.5;
  EXPECT_THAT([&] { m.Append(back); },
              ThrowsMessage<InputError>(HasSubstr("waypoint 1: t_s = 0.5 s is before")));
  TaughtWaypoint unnamed = m.waypoints()[0];
  unnamed.frame.clear();
  EXPECT_THAT([&] { m.Append(unnamed); }, ThrowsMessage<InputError>(HasSubstr("no frame")));
  TaughtWaypoint sheared = m.waypoints()[0];
  sheared.X_FT.R(0, 1) = 0.5;
  EXPECT_THAT([&] { m.Append(sheared); },
              ThrowsMessage<InputError>(HasSubstr("is not a rotation")));
  TaughtWaypoint mirrored = m.waypoints()[0];
  mirrored.X_FT.R(2, 2) = -1.0;
  EXPECT_THAT([&] { m.Append(mirrored); },
              ThrowsMessage<InputError>(HasSubstr("is not a rotation")));
  TaughtWaypoint opening = m.waypoints()[0];
  opening.gripper_opening_m = -0.01;
  EXPECT_THAT([&] { m.Append(opening); },
              ThrowsMessage<InputError>(HasSubstr("gripper_opening_m")));
  EXPECT_EQ(m.waypoints().size(), 1u);
}

}  // namespace
}  // namespace clever::skills
