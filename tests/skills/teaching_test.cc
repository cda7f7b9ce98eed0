// Teaching records the led tool relative to the object in the phases that act on it and in W in
// the others, so that placed where the object is now the motion follows it, and where it was
// taught the motion is the path the worker led.
#include "clever/skills/teaching.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "clever/core/error.h"

namespace clever::skills {
namespace {

Transform Pose(double x, double y, double z, double yaw_rad) {
  Transform X;
  X.p = Eigen::Vector3d(x, y, z);
  X.R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

TEST(Teaching, GraspAndLiftAreStoredInTheCupsFrameTheTransferInW) {
  Teaching t({"cup", {"grasp", "lift"}});
  t.SetObjectPose(Pose(0.6, 0.08, 0.755, 0.0));
  t.Record(0.0, Pose(0.12, 0.45, 0.8, 1.57), 0.05, "approach");
  t.Record(0.25, Pose(0.6, 0.08, 0.8, 0.0), 0.0, "grasp");
  t.Record(0.5, Pose(0.6, 0.08, 0.9, 0.0), 0.0, "lift");
  t.Record(0.75, Pose(0.56, -0.3, 0.9, 0.0), 0.0, "transfer");
  const auto& w = t.motion().waypoints();
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0].frame, kWorldFrame);
  EXPECT_EQ(w[1].frame, "cup");
  EXPECT_EQ(w[2].frame, "cup");
  EXPECT_EQ(w[3].frame, kWorldFrame);
  EXPECT_TRUE(w[1].X_FT.p.isApprox(Eigen::Vector3d(0.0, 0.0, 0.045), 1e-12));
}

TEST(Teaching, PlacedWhereTheCupWasTaughtTheMotionIsTheLedPath) {
  Teaching t({"cup", {"grasp"}});
  const Transform X_WO = Pose(0.6, 0.08, 0.755, 0.4);
  t.SetObjectPose(X_WO);
  const Transform X_WT = Pose(0.61, 0.07, 0.8, 0.2);
  t.Record(0.0, X_WT, 0.0, "grasp");
  const auto placed = t.motion().InWorld({{"cup", X_WO}});
  EXPECT_TRUE(placed[0].X_WT.p.isApprox(X_WT.p, 1e-12));
  EXPECT_TRUE(placed[0].X_WT.R.isApprox(X_WT.R, 1e-12));
}

TEST(Teaching, MovedAndTurnedTheGraspFollowsTheCupAndTheTransferStays) {
  Teaching t({"cup", {"grasp"}});
  t.SetObjectPose(Pose(0.6, 0.08, 0.755, 0.0));
  t.Record(0.0, Pose(0.6, 0.08, 0.8, 0.0), 0.0, "grasp");
  t.Record(1.0, Pose(0.56, -0.3, 0.9, 0.0), 0.0, "transfer");
  const Transform X_WO_now = Pose(0.7, 0.2, 0.755, 0.5);
  const auto placed = t.motion().InWorld({{"cup", X_WO_now}});
  EXPECT_TRUE(placed[0].X_WT.p.isApprox(Eigen::Vector3d(0.7, 0.2, 0.8), 1e-12));
  EXPECT_NEAR(ToolYaw_rad(placed[0].X_WT.R), 0.5, 1e-12);
  EXPECT_TRUE(placed[1].X_WT.p.isApprox(Eigen::Vector3d(0.56, -0.3, 0.9), 1e-12));
}

TEST(Teaching, KeepsWhereTheCupAndThePlatformStoodForTheReplay) {
  Teaching t({"cup", {"grasp"}});
  t.SetObjectPose(Pose(0.6, 0.08, 0.755, 0.0));
  t.SetPlatformPose({0.0, 0.0, 0.0});
  EXPECT_EQ(t.motion().taught_frame_poses().count("cup"), 1u);
  EXPECT_TRUE(t.motion().taught_platform_pose().has_value());
}

TEST(Teaching, AnObjectPhaseBeforeTheObjectIsLocatedIsRefused) {
  Teaching t({"cup", {"grasp"}});
  EXPECT_THROW(t.Record(0.0, Pose(0.6, 0.08, 0.8, 0.0), 0.0, "grasp"), InputError);
  EXPECT_NO_THROW(t.Record(0.0, Pose(0.6, 0.08, 0.8, 0.0), 0.0, "approach"));
}

TEST(Teaching, TheWorldCannotBeTheObjectsFrame) {
  EXPECT_THROW(Teaching({kWorldFrame, {"grasp"}}), InputError);
}

}  // namespace
}  // namespace clever::skills
