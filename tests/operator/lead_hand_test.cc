#include "clever/operator/lead_hand.h"

#include <gtest/gtest.h>

#include <cmath>

#include "operator_test_util.h"

namespace clever::op {
namespace {
using testing::Rz;

LeadShape Shape() {
  LeadShape s;
  s.waypoints = {LeadWaypoint{1.0, 0.0, 0.5, 0.0}};
  s.stiffness_N_per_m = 100.0;
  s.damping_Ns_per_m = 10.0;
  s.rot_stiffness_Nm_per_rad = 5.0;
  s.rot_damping_Nms_per_rad = 0.5;
  s.force_limit_N = 30.0;
  s.torque_limit_Nm = 3.0;
  s.position_tolerance_m = 0.01;
  s.yaw_tolerance_rad = 0.05;
  return s;
}

Observation At(double x, double y, double z, double yaw) {
  Observation o;
  o.X_W_tcp.p = Eigen::Vector3d(x, y, z);
  o.X_W_tcp.R = Rz(yaw);
  return o;
}

TEST(LeadHand, PullsWithTheSpringAndBrakesWithTheDamperBelowTheLimit) {
  LeadHand hand(Shape());
  Observation seen = At(0.9, 0.0, 0.5, 0.0);
  seen.v_tcp_W = Eigen::Vector3d(0.2, 0.0, 0.1);
  // F = 100 (0.1, 0, 0) - 10 (0.2, 0, 0.1) = (8, 0, -1) N.
  const Wrench w = hand.Step(seen);
  EXPECT_TRUE(w.force_N.isApprox(Eigen::Vector3d(8, 0, -1), 1e-12)) << w.force_N.transpose();
  EXPECT_FALSE(hand.force_limited());
}

TEST(LeadHand, ClampsTheForceMagnitudeKeepingItsDirection) {
  LeadHand hand(Shape());
  // e = (1, 0, 0.5) - (-2, -4, 0.5) = (3, 4, 0): K e = (300, 400, 0), |.| = 500 -> 30 N along (0.6,
  // 0.8).
  const Wrench w = hand.Step(At(-2.0, -4.0, 0.5, 0.0));
  EXPECT_TRUE(w.force_N.isApprox(Eigen::Vector3d(18, 24, 0), 1e-12)) << w.force_N.transpose();
  EXPECT_TRUE(hand.force_limited());
}

TEST(LeadHand, TurnsTheShortWayRoundWithAYawMomentAboutWorldZ) {
  LeadShape s = Shape();
  s.waypoints[0].yaw_rad = 3.0;
  LeadHand hand(s);
  // wrap(3.0 - (-3.0)) = 6 - 2 pi = -0.2832 rad: M_z = 5 (-0.2832) = -1.416 N m (clockwise, through
  // pi).
  const Wrench w = hand.Step(At(1.0, 0.0, 0.5, -3.0));
  EXPECT_NEAR(w.torque_Nm.z(), 5.0 * (6.0 - 2.0 * kPi), 1e-12);
  EXPECT_EQ(w.torque_Nm.x(), 0.0);
  EXPECT_EQ(w.torque_Nm.y(), 0.0);
  // A large error saturates at the torque limit.
  LeadHand far(s);
  EXPECT_NEAR(far.Step(At(1.0, 0.0, 0.5, 1.0)).torque_Nm.z(), 3.0, 1e-12);  // 5 * 2 = 10 -> 3
  EXPECT_TRUE(far.torque_limited());
}

TEST(LeadHand, VisitsTheWaypointsInOrderAndLatchesDoneAtTheLast) {
  LeadShape s = Shape();
  s.waypoints = {LeadWaypoint{0.5, 0.0, 0.5, 0.0}, LeadWaypoint{1.0, 0.0, 0.5, 0.0}};
  LeadHand hand(s);
  hand.Step(At(1.0, 0.0, 0.5, 0.0));  // at the final target, but the first is not yet visited
  EXPECT_EQ(hand.waypoint_index(), 0u);
  EXPECT_FALSE(hand.done());
  // Within 1 cm of the first: switches, and pulls toward the second in the same step: 100 * 0.5 =
  // 50 -> 30 N.
  const Wrench w = hand.Step(At(0.505, 0.0, 0.5, 0.0));
  EXPECT_EQ(hand.waypoint_index(), 1u);
  EXPECT_NEAR(w.force_N.x(), 30.0, 1e-12);
  hand.Step(At(0.995, 0.0, 0.5, 0.02));
  EXPECT_TRUE(hand.done());
  hand.Step(At(0.0, 0.0, 0.5, 0.0));  // pushed away again: done stays, the hand keeps pulling
  EXPECT_TRUE(hand.done());
}

TEST(LeadHand, NeedsTheYawWithinToleranceToo) {
  LeadHand hand(Shape());
  hand.Step(At(1.0, 0.0, 0.5, 0.06));  // position exact, yaw 0.06 > 0.05
  EXPECT_FALSE(hand.done());
  hand.Step(At(1.0, 0.0, 0.5, 0.04));
  EXPECT_TRUE(hand.done());
}

TEST(LeadHand, ReadsTheYawAsTheHeadingOfTheTcpXAxis) {
  Transform X;
  X.R = Rz(0.8) *
        Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();  // tool down, yaw 0.8
  EXPECT_NEAR(LeadHand::TcpYaw(X), 0.8, 1e-12);
}

}  // namespace
}  // namespace clever::op
