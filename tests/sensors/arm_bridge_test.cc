// The 4 Hz position-mode arm bridge: linear interpolation of the servo setpoint between goals,
// the velocity clamp, the joint-limit clamp and the refuse policy, and their counts. The measured
// residuals of every value below are 0 (the arithmetic happens to be exact in double); the 1e-15
// tolerances allow one rounding.
#include "clever/sensors/arm_bridge.h"

#include <gtest/gtest.h>

namespace clever::sensors {
namespace {

using Vector7 = ArmBridge::Vector7;

// 1 ms physics ticks, limits +-1 rad less a 0.01 rad margin, 1 rad/s: at the paper's 4 Hz a
// control period is 250 ticks and allows a joint step of 1 rad/s x 0.25 s = 0.25 rad.
constexpr std::int64_t kPeriodTicks = 250;

ArmBridge::Params Params(ArmBridge::LimitPolicy policy = ArmBridge::LimitPolicy::kClamp) {
  ArmBridge::Params p;
  p.q_min_rad = Vector7::Constant(-1.0);
  p.q_max_rad = Vector7::Constant(1.0);
  p.limit_margin_rad = 0.01;
  p.qd_max_radps = 1.0;
  p.policy = policy;
  p.tick_period_s = 0.001;
  return p;
}

Vector7 Joint(int j, double q) {
  Vector7 v = Vector7::Zero();
  v[j] = q;
  return v;
}

TEST(ArmBridge, HoldsTheStartPostureUntilTheFirstGoal) {
  const Vector7 q0 = Vector7::LinSpaced(-0.3, 0.3);
  const ArmBridge bridge(Params(), q0);
  EXPECT_EQ(bridge.Setpoint(0), q0);
  EXPECT_EQ(bridge.Setpoint(1000), q0);
  EXPECT_EQ(bridge.goal(), q0);
  EXPECT_EQ(bridge.SetpointVelocity(0), Vector7::Zero());
}

TEST(ArmBridge, InterpolatesLinearlyFromTheSetpointToTheGoalOverTheInterval) {
  ArmBridge bridge(Params(), Vector7::Zero());
  // 0.2 rad on joint 3 and -0.1 rad on joint 6 in 250 ticks: within the 0.25 rad step.
  const Vector7 goal = Joint(2, 0.2) + Joint(5, -0.1);
  const ArmCommandResult r = bridge.Command(goal, 100, kPeriodTicks);
  EXPECT_FALSE(r.position_clamped);
  EXPECT_FALSE(r.velocity_clamped);
  EXPECT_FALSE(r.refused);
  EXPECT_EQ(bridge.goal(), goal);
  // The setpoint is the start at the command's tick, the goal at its end and after, and the
  // fraction (tick - 100) / 250 of the way in between: 0.5 at tick 225, 0.2 at tick 150.
  EXPECT_EQ(bridge.Setpoint(100), Vector7::Zero());
  EXPECT_TRUE(bridge.Setpoint(225).isApprox(0.5 * goal, 1e-15));
  EXPECT_TRUE(bridge.Setpoint(150).isApprox(0.2 * goal, 1e-15));
  EXPECT_EQ(bridge.Setpoint(350), goal);
  EXPECT_EQ(bridge.Setpoint(10000), goal);
  // Its rate is the step over the interval, (goal - 0) / 0.25 s, on [100, 350) and zero outside.
  EXPECT_TRUE(bridge.SetpointVelocity(100).isApprox(goal / 0.25, 1e-12));
  EXPECT_TRUE(bridge.SetpointVelocity(349).isApprox(goal / 0.25, 1e-12));
  EXPECT_EQ(bridge.SetpointVelocity(99), Vector7::Zero());
  EXPECT_EQ(bridge.SetpointVelocity(350), Vector7::Zero());
}

TEST(ArmBridge, ANewGoalMidIntervalStartsWhereTheSetpointIs) {
  ArmBridge bridge(Params(), Vector7::Zero());
  (void)bridge.Command(Joint(0, 0.2), 0, kPeriodTicks);
  // Half way (tick 125) the setpoint is at 0.1; the new goal's interpolation starts there, so
  // the setpoint never jumps.
  (void)bridge.Command(Joint(0, -0.1), 125, kPeriodTicks);
  EXPECT_NEAR(bridge.Setpoint(125)[0], 0.1, 1e-15);
  // 0.1 -> -0.1 over [125, 375): the midpoint 250 is at 0.
  EXPECT_NEAR(bridge.Setpoint(250)[0], 0.0, 1e-15);
  EXPECT_EQ(bridge.Setpoint(375)[0], -0.1);
}

TEST(ArmBridge, ClampsAGoalTooFastForTheVelocityLimitAlongTheSameJointSpaceDirection) {
  ArmBridge bridge(Params(), Vector7::Zero());
  // Joint 4 asks for 0.5 rad and joint 2 for -0.25 rad in 0.25 s: the worst joint needs 2 rad/s,
  // so the step is scaled by 0.25 / 0.5 = 0.5 on every joint: (0.25, -0.125).
  const ArmCommandResult r = bridge.Command(Joint(3, 0.5) + Joint(1, -0.25), 0, kPeriodTicks);
  EXPECT_TRUE(r.velocity_clamped);
  EXPECT_FALSE(r.position_clamped);
  EXPECT_FALSE(r.refused);
  EXPECT_NEAR(bridge.goal()[3], 0.25, 1e-15);
  EXPECT_NEAR(bridge.goal()[1], -0.125, 1e-15);
  EXPECT_EQ(bridge.velocity_clamps(), 1);
  EXPECT_EQ(bridge.position_clamps(), 0);
  // A 20 Hz interval (50 ticks) allows 0.05 rad only.
  (void)bridge.Command(Joint(3, 0.5), kPeriodTicks, 50);
  EXPECT_NEAR(bridge.goal()[3], 0.3, 1e-15);
  EXPECT_EQ(bridge.velocity_clamps(), 2);
}

TEST(ArmBridge, ClampsAGoalBeyondTheJointLimitsToTheMarginInsideThem) {
  ArmBridge bridge(Params(), Joint(2, 0.9));
  // 1.1 rad on joint 3 is beyond q_max = 1: clamped to 1 - 0.01 = 0.99, a 0.09 rad step that
  // the velocity limit allows.
  const ArmCommandResult r = bridge.Command(Joint(2, 1.1), 0, kPeriodTicks);
  EXPECT_TRUE(r.position_clamped);
  EXPECT_FALSE(r.velocity_clamped);
  EXPECT_FALSE(r.refused);
  EXPECT_DOUBLE_EQ(bridge.goal()[2], 0.99);
  EXPECT_EQ(bridge.position_clamps(), 1);
  EXPECT_EQ(bridge.refusals(), 0);
  // The lower limit likewise; a goal exactly at the margin is not a clamp.
  ArmBridge low(Params(), Vector7::Zero());
  (void)low.Command(Joint(0, -0.2), 0, kPeriodTicks);
  (void)low.Command(Joint(0, -1.0 + 0.01), kPeriodTicks, 4 * kPeriodTicks);
  EXPECT_EQ(low.position_clamps(), 0);
}

TEST(ArmBridge, ClampsPositionBeforeVelocity) {
  ArmBridge bridge(Params(), Vector7::Zero());
  // 3 rad on joint 1: first clamped to 0.99, then the 0.99 rad step to the 0.25 rad allowed.
  const ArmCommandResult r = bridge.Command(Joint(0, 3.0), 0, kPeriodTicks);
  EXPECT_TRUE(r.position_clamped);
  EXPECT_TRUE(r.velocity_clamped);
  EXPECT_NEAR(bridge.goal()[0], 0.25, 1e-15);
  EXPECT_EQ(bridge.position_clamps(), 1);
  EXPECT_EQ(bridge.velocity_clamps(), 1);
}

TEST(ArmBridge, RefusePolicyKeepsThePreviousGoalAndCountsTheRefusal) {
  ArmBridge bridge(Params(ArmBridge::LimitPolicy::kRefuse), Vector7::Zero());
  (void)bridge.Command(Joint(4, 0.2), 0, kPeriodTicks);
  // At the end of the interval the arm is at the goal; a goal beyond the limit is refused and
  // the arm stays at 0.2 (the setpoint holds still over the next interval).
  const ArmCommandResult beyond = bridge.Command(Joint(4, 1.5), kPeriodTicks, kPeriodTicks);
  EXPECT_TRUE(beyond.refused);
  EXPECT_TRUE(beyond.position_clamped);  // the reasons, counted as with kClamp: the goal clamped
  EXPECT_TRUE(beyond.velocity_clamped);  // to 0.99 is still 0.79 rad away, more than 0.25
  EXPECT_EQ(bridge.goal()[4], 0.2);
  EXPECT_EQ(bridge.Setpoint(kPeriodTicks + 100)[4], 0.2);
  EXPECT_EQ(bridge.SetpointVelocity(kPeriodTicks + 100), Vector7::Zero());
  // A goal too fast (0.5 rad more than the 0.25 allowed) is refused as well.
  const ArmCommandResult fast = bridge.Command(Joint(4, 0.7), 2 * kPeriodTicks, kPeriodTicks);
  EXPECT_TRUE(fast.refused);
  EXPECT_TRUE(fast.velocity_clamped);
  EXPECT_EQ(bridge.goal()[4], 0.2);
  // An admissible goal is taken.
  const ArmCommandResult ok = bridge.Command(Joint(4, 0.3), 3 * kPeriodTicks, kPeriodTicks);
  EXPECT_FALSE(ok.refused);
  EXPECT_EQ(bridge.goal()[4], 0.3);
  EXPECT_EQ(bridge.refusals(), 2);
  EXPECT_EQ(bridge.position_clamps(), 1);
  EXPECT_EQ(bridge.velocity_clamps(), 2);
}

TEST(ArmBridge, RefusedMidIntervalTheArmHoldsWhereItsSetpointIs) {
  ArmBridge bridge(Params(ArmBridge::LimitPolicy::kRefuse), Vector7::Zero());
  (void)bridge.Command(Joint(4, 0.2), 0, kPeriodTicks);
  // Refused half way, at tick 125: the arm stops at the setpoint 0.1 there, not at the goal 0.2
  // it was heading for (the runner commands only at interval ends, where the two are the same).
  const ArmCommandResult r = bridge.Command(Joint(4, 1.5), 125, kPeriodTicks);
  EXPECT_TRUE(r.refused);
  EXPECT_NEAR(bridge.goal()[4], 0.1, 1e-15);
  EXPECT_NEAR(bridge.Setpoint(300)[4], 0.1, 1e-15);
}

TEST(ArmBridge, AZeroIntervalCountsAsOneTick) {
  ArmBridge bridge(Params(), Vector7::Zero());
  // One tick of 1 ms allows 0.001 rad.
  const ArmCommandResult r = bridge.Command(Joint(0, 0.01), 0, 0);
  EXPECT_TRUE(r.velocity_clamped);
  EXPECT_NEAR(bridge.goal()[0], 0.001, 1e-15);
  EXPECT_EQ(bridge.Setpoint(1)[0], bridge.goal()[0]);
}

}  // namespace
}  // namespace clever::sensors
