#include "clever/operator/sideways_worker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/error.h"

namespace clever::op {
namespace {

Observation RobotAt(double x, double y, double phi) {
  Observation o;
  o.platform_W = Pose2{x, y, phi};
  // The tool 0.85 m ahead of the platform, pointing along its heading.
  o.X_W_tcp.R = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  o.X_W_tcp.p = Eigen::Vector3d(x + 0.85 * std::cos(phi), y + 0.85 * std::sin(phi), 0.95);
  return o;
}

SidewaysShape Shape(SidewaysShape::Strategy s) {
  SidewaysShape sh;
  sh.strategy = s;
  sh.lateral_goal_m = 0.8;
  sh.hand.position_tolerance_m = 0.05;
  return sh;
}

TEST(SidewaysWorker, ShuntingStartsWithTheTurningSymbolOfFigure5b) {
  SidewaysWorker w(Shape(SidewaysShape::Strategy::kShunting), 0.001);
  const Wrench f = w.Step(RobotAt(0, 0, 0));
  // The goal is to the left, so the first turn is to the left (counter-clockwise). Equation 16
  // moves the preferred point toward sign(F_y) and the platform turns the other way to bring it
  // back onto the tool: to turn left the worker pushes right with a positive moment. In P (= W
  // here) F_y M_z = -30 * 4 = -120 N^2 m, below the default epsilon of -50 N^2 m (kappa -> 1).
  EXPECT_NEAR(f.force_N.y(), -30.0, 1e-12);
  EXPECT_NEAR(f.torque_Nm.z(), 4.0, 1e-12);
  EXPECT_LT(f.force_N.y() * f.torque_Nm.z(), -50.0);
  EXPECT_STREQ(w.phase_name(), "turn_out");
}

TEST(SidewaysWorker, ShuntingStrokesOnceThePlatformHasTurned) {
  SidewaysWorker w(Shape(SidewaysShape::Strategy::kShunting), 0.001);
  w.Step(RobotAt(0, 0, 0));
  // The platform turned left by 0.5 rad (the default turn): the worker now pulls the tool forward
  // along the new heading, which moves the platform to the left (sin(0.5) * 0.8 > 0).
  const Observation turned = RobotAt(0, 0, 0.5);
  w.Step(turned);
  EXPECT_STREQ(w.phase_name(), "stroke");
  const Wrench f = w.Step(turned);
  const Eigen::Vector3d heading(std::cos(0.5), std::sin(0.5), 0);
  EXPECT_GT(f.force_N.dot(heading), 0.0);
}

TEST(SidewaysWorker, ClassicPullsTheToolForwardAndToTheGoalSide) {
  SidewaysWorker w(Shape(SidewaysShape::Strategy::kClassic), 0.001);
  const Wrench f = w.Step(RobotAt(0, 0, 0));
  EXPECT_STREQ(w.phase_name(), "diagonal");
  EXPECT_GT(f.force_N.x(), 0.0);
  EXPECT_GT(f.force_N.y(), 0.0);
  EXPECT_LE(f.force_N.norm(), w.done() ? 0.0 : 40.0 + 1e-9);  // the hand's default force limit
}

TEST(SidewaysWorker, ReportsTheLateralDisplacementInTheStartFrame) {
  SidewaysWorker w(Shape(SidewaysShape::Strategy::kShunting), 0.001);
  w.Step(RobotAt(1, 2, kPi / 2));  // start heading +y: left is -x
  w.Step(RobotAt(0.7, 2.1, kPi / 2));
  EXPECT_NEAR(w.lateral_m(), 0.3, 1e-12);
}

TEST(SidewaysWorker, RefusesAZeroGoal) {
  SidewaysShape sh = Shape(SidewaysShape::Strategy::kClassic);
  sh.lateral_goal_m = 0.0;
  EXPECT_THROW(SidewaysWorker(sh, 0.001), clever::InputError);
}

}  // namespace
}  // namespace clever::op
