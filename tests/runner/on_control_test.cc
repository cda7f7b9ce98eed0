// RunOptions::on_control: a caller's own law sees every control tick's readings and rewrites the
// arm goal and the platform command before the bridges take them; RunOptions::on_operator: a
// caller's own operator model rewrites the hand's wrench at every physics tick (the Python
// bindings' stepping).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "clever/operator/observation.h"
#include "clever/runner/runner.h"
#include "clever/scenario/scenario_loader.h"

namespace clever::runner {
namespace {

const std::string kSource = CLEVER_SOURCE_DIR;

// demo_push cut to 2 s with nothing scripted: no platform or arm script, no operator segment (the
// tremor stays), so whatever moves is what the hook commands.
scenario::Scenario QuietDemo() {
  return scenario::LoadScenario(
      kSource + "/scenarios/demo_push.yaml",
      {"duration_s=2", "platform_script=[]", "arm_script=[]", "operator.segments=[]", "expect=[]"});
}

RunOptions Quiet() {
  RunOptions o;
  o.write_outputs = false;
  o.quiet = true;
  return o;
}

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

TEST(OnControl, IsCalledOnceAtEveryControlTickWithTheTicksReadings) {
  const scenario::Scenario s = QuietDemo();
  RunOptions o = Quiet();
  std::vector<std::int64_t> ticks;
  std::vector<double> times;
  o.on_control = [&](const ControlInput& in, ControlOutput&) {
    ticks.push_back(in.tick);
    times.push_back(in.t_s);
  };
  const RunResult r = runner::Run(s, o);
  ASSERT_TRUE(r.complete) << r.failure;
  // 2 s at 4 Hz with 1 ms ticks: control ticks 0, 250, ..., 1750.
  ASSERT_EQ(ticks.size(), 8u);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_EQ(ticks[i], static_cast<std::int64_t>(250 * i));
    EXPECT_NEAR(times[i], 0.25 * static_cast<double>(i), 1e-12);
  }
}

TEST(OnControl, APlatformCommandWrittenByTheHookDrivesThePlatform) {
  const scenario::Scenario s = QuietDemo();
  Pose2 first;
  Pose2 last;
  auto run = [&](bool drive) {
    RunOptions o = Quiet();
    bool seen = false;
    o.on_control = [&](const ControlInput& in, ControlOutput& out) {
      if (!seen) first = in.p_W;
      seen = true;
      last = in.p_W;
      if (drive) out.v_lin_mps = 0.2;
    };
    const RunResult r = runner::Run(s, o);
    EXPECT_TRUE(r.complete) << r.failure;
  };
  run(false);
  // Nothing commanded: the platform stays (odometry within 1 cm).
  EXPECT_LT(Distance(first, last), 0.01);
  run(true);
  // 0.2 m/s from t = 0 to the last reading at 1.75 s: 0.35 m. Measured 0.35012 (the wheel servo
  // reaches the speed within a few ticks); the tolerance is about ten times that residual.
  EXPECT_NEAR(Distance(first, last), 0.35, 0.002);
}

TEST(OnControl, AnArmGoalWrittenByTheHookMovesTheArm) {
  const scenario::Scenario s = QuietDemo();
  RunOptions o = Quiet();
  ArmVector q0 = ArmVector::Zero();
  ArmVector q_last = ArmVector::Zero();
  bool seen = false;
  o.on_control = [&](const ControlInput& in, ControlOutput& out) {
    if (!seen) q0 = in.q;
    seen = true;
    q_last = in.q;
    out.q_goal = q0;
    out.q_goal(0) = q0(0) + 0.1;  // joint 1, 0.1 rad from where it started
  };
  const RunResult r = runner::Run(s, o);
  ASSERT_TRUE(r.complete) << r.failure;
  // The arm bridge reaches a goal given at least one period earlier: measured to 1e-15.
  EXPECT_NEAR(q_last(0) - q0(0), 0.1, 1e-9);
  for (int j = 1; j < 7; ++j) EXPECT_NEAR(q_last(j), q0(j), 1e-9) << "joint " << j + 1;
}

TEST(OnOperator, IsCalledAtEveryPhysicsTickWithTheScenariosWrench) {
  // A constant 7 N push from 0.1 s to 0.3 s, without tremor.
  const std::string push =
      "operator.segments=[{start_s: 0.1, duration_s: 0.2, frame: world, shape: constant, "
      "force_N: [0, 7, 0]}]";
  const scenario::Scenario s = scenario::LoadScenario(
      kSource + "/scenarios/demo_push.yaml",
      {"duration_s=0.5", "platform_script=[]", "arm_script=[]", "expect=[]",
       "operator.tremor.force_std_N=0", "operator.tremor.torque_std_Nm=0", push});
  RunOptions o = Quiet();
  std::vector<std::int64_t> ticks;
  double max_seen_N = 0.0;
  o.on_operator = [&](std::int64_t tick, const op::Observation&, Wrench& hand_W) {
    ticks.push_back(tick);
    max_seen_N = std::max(max_seen_N, hand_W.force_N.norm());
  };
  const RunResult r = runner::Run(s, o);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(ticks.size(), 500u);
  for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i], static_cast<std::int64_t>(i));
  EXPECT_DOUBLE_EQ(max_seen_N, 7.0);  // the scenario's constant push, passed on untouched
}

TEST(OnOperator, AWrenchWrittenByTheHookIsAppliedAndReported) {
  // Nobody in the scenario touches the arm; the hook pushes 20 N along W's y from 0.5 s to 1.5 s.
  const scenario::Scenario s = QuietDemo();
  Eigen::Vector3d ft_at_1s_N[2];
  auto run = [&](bool push) {
    RunOptions o = Quiet();
    o.on_control = [&](const ControlInput& in, ControlOutput&) {
      if (in.tick == 1000) ft_at_1s_N[push ? 1 : 0] = in.ft_S.force_N;
    };
    o.on_operator = [&](std::int64_t tick, const op::Observation&, Wrench& hand_W) {
      if (push && tick >= 500 && tick < 1500) hand_W.force_N = Eigen::Vector3d(0.0, 20.0, 0.0);
    };
    const RunResult r = runner::Run(s, o);
    EXPECT_TRUE(r.complete) << r.failure;
    return r.metrics;
  };
  const auto quiet = run(false);
  const auto pushed = run(true);
  // The operator metrics report what was applied: nothing without the push (no segment, so no
  // tremor either), the push's 20 N with it.
  EXPECT_EQ(quiet.at("operator_max_force_N"), 0.0);
  EXPECT_NEAR(pushed.at("operator_max_force_N"), 20.0, 1e-9);
  // And the push is on the robot: the wrist's sensor reads it 0.5 s into the push (measured
  // 20.0007 N; the tolerance about ten times that residual).
  const double seen_N = (ft_at_1s_N[1] - ft_at_1s_N[0]).norm();
  EXPECT_NEAR(seen_N, 20.0, 0.01);
}

}  // namespace
}  // namespace clever::runner
