// The calibration skill's schedule, averaging and outcomes against a fake wrist whose sensor
// orientation is a closed-form function of the joint angles (the MuJoCo-in-the-loop checks are in
// tests/sim/calibration_skill_sim_test.cc).
#include "clever/skills/calibration_skill.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <functional>

#include "clever/core/error.h"

namespace clever::skills {
namespace {

using ::testing::HasSubstr;

const ArmVector kHome = (ArmVector() << 0, 0.45, 0, 1.65, 0, -0.5292037, 0).finished();

Eigen::Matrix3d Rot(double a, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(a, axis).toRotationMatrix();
}

// A fake wrist: S = W at home; j5 turns about W z, j6 tilts the approach (S x) down about W y,
// j7 rolls about S x. Enough to give the gravity directions of a real wrist.
Eigen::Matrix3d FakeR_WS(const ArmVector& q) {
  const ArmVector d = q - kHome;
  return Rot(d[4], Eigen::Vector3d::UnitZ()) * Rot(d[5], Eigen::Vector3d::UnitY()) *
         Rot(d[6], Eigen::Vector3d::UnitX());
}

calibration::PayloadParams Truth() {
  calibration::PayloadParams p;
  p.f_bias_N = {3.2, -4.1, 5.5};
  p.t_bias_Nm = {0.31, -0.22, 0.15};
  p.mass_kg = 6.2;
  p.com_S_m = {0.171, 0.004, -0.012};
  return p;
}

CalibrationSkillParams TestParams() {
  CalibrationSkillParams p;
  p.q_min_rad << -2.9, -2.0, -2.9, -2.4, -2.9, -2.0, -3.0;
  p.q_max_rad = -p.q_min_rad;
  return p;
}

// The runner's loop with an ideal arm bridge (linear interpolation of the setpoint over one control
// period) and exact readings; `reading` may replace the reading per tick.
class Loop {
 public:
  explicit Loop(CalibrationSkill& s) : skill(s) {}
  CalibrationSkill& skill;
  calibration::PayloadParams truth = Truth();
  ArmVector from = kHome, to = kHome;
  std::int64_t cmd_tick = 0;
  double max_goal_step_rad = 0.0;  ///< largest goal step / allowed step per period
  double max_limit_violation_rad = 0.0;
  std::function<Wrench(std::int64_t, const Wrench&)> reading;

  ArmVector Setpoint(std::int64_t k, std::int64_t period) const {
    const double s =
        std::clamp(static_cast<double>(k - cmd_tick) / static_cast<double>(period), 0.0, 1.0);
    return from + s * (to - from);
  }

  // Runs until done or `max_ticks`; returns the ticks run.
  std::int64_t Run(std::int64_t start, std::int64_t max_ticks,
                   const std::function<void(std::int64_t)>& at_control = nullptr) {
    const std::int64_t period = skill.params().control_period_ticks();
    std::int64_t k = start;
    for (; k < start + max_ticks && !skill.done(); ++k) {
      if (k % period == 0) {
        if (at_control) at_control(k);
        const ArmVector now = Setpoint(k, period);  // an ideal arm: measured = setpoint
        const ArmVector goal = skill.Goal(k, now);
        // Step relative to the joint's allowance per period (1 = at the limit).
        const ArmVector allowed = skill.params().qd_max_radps * 0.25;
        max_goal_step_rad = std::max(
            max_goal_step_rad, ((goal - now).cwiseAbs().array() / allowed.array()).maxCoeff());
        const auto& p = skill.params();
        max_limit_violation_rad =
            std::max({max_limit_violation_rad, (p.q_min_rad - goal).maxCoeff(),
                      (goal - p.q_max_rad).maxCoeff()});
        from = now;
        to = goal;
        cmd_tick = k;
      }
      const ArmVector q = Setpoint(k + 1, period);
      const Eigen::Matrix3d R_WS = FakeR_WS(q);
      Wrench w = calibration::PredictReading(truth, R_WS);
      if (reading) w = reading(k + 1, w);
      skill.Sample(k + 1, R_WS, w);
    }
    return k - start;
  }
};

void ExpectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

TEST(CalibrationSkill, ExactReadingsGiveTheExactPayloadAndBias) {
  CalibrationSkill skill(TestParams());
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  Loop loop(skill);
  loop.Run(0, 40000);
  ASSERT_TRUE(skill.done());
  const CalibrationReport& r = skill.report();
  ASSERT_EQ(r.outcome, CalibrationOutcome::kSucceeded) << r.message;
  const auto& e = r.result.estimate;
  EXPECT_NEAR(e.mass_kg, Truth().mass_kg, 1e-9);
  ExpectNear(e.com_S_m, Truth().com_S_m, 1e-9);
  ExpectNear(e.f_bias_N, Truth().f_bias_N, 1e-9);
  ExpectNear(e.t_bias_Nm, Truth().t_bias_Nm, 1e-9);
  EXPECT_LT(r.result.rms_force_residual_N, 1e-9);
  ASSERT_EQ(r.samples_per_pose.size(), 4u);
  for (long n : r.samples_per_pose) EXPECT_EQ(n, 350);  // average_s / dt_s
  std::printf("fake wrist: force cond %.3f, torque cond %.3f; solved at tick %lld, home at %lld\n",
              r.result.force_condition_number, r.result.torque_condition_number,
              static_cast<long long>(r.solve_tick), static_cast<long long>(r.done_tick));
}

TEST(CalibrationSkill, TheDefaultScheduleIsTimedByTheSlowestJoint) {
  // Steps per period: j6 0.25 / 4 = 0.0625 rad, j7 0.5 / 4 = 0.125 rad. Moves (j6, j7) from home:
  // (0.5, 1.6) -> 13 periods; (0.5, 1.0) -> 8; (0.5, 1.0) -> 8; (0.5, 1.8) -> 15; home (0, 0.2)
  // -> 2. An ideal arm arrives when the last goal's interpolation ends (one period after it), then
  // 0.4 s settle + 0.35 s averaging = 750 ticks. Solve at (13 + 8 + 8 + 15) x 250 + 4 x 750 =
  // 14000; home at 14000 + 2 x 250 = 14500.
  CalibrationSkill skill(TestParams());
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  Loop loop(skill);
  loop.Run(0, 40000);
  EXPECT_EQ(skill.report().solve_tick, 14000);
  EXPECT_EQ(skill.report().done_tick, 14500);
  EXPECT_LE(loop.max_goal_step_rad, 1.0);
  EXPECT_GT(loop.max_goal_step_rad, 0.98);  // equal steps: 12.8 allowances in 13 periods
  EXPECT_LE(loop.max_limit_violation_rad, 0.0);
  EXPECT_TRUE((skill.Goal(20000, kHome) - kHome).isZero(0.0));
}

TEST(CalibrationSkill, APoseCountsAsReachedOnlyWhenTheMeasuredArmIsThere) {
  CalibrationSkill skill(TestParams());
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  const std::int64_t period = skill.params().control_period_ticks();
  // The arm stays at home (blocked): the skill keeps waiting, then refuses and goes home.
  std::int64_t k = 0;
  for (; k < 40000 && !skill.done(); k += period) {
    skill.Goal(k, kHome);
    if (k < 10000) {
      EXPECT_NE(skill.phase(), CalibrationPhase::kAveraging);
    }
  }
  EXPECT_EQ(skill.report().outcome, CalibrationOutcome::kRefused);
  EXPECT_THAT(skill.report().message, HasSubstr("did not reach calibration pose 0 within "
                                                "reach_timeout_s (10 s): joint 7 is -1.6 rad off"));
  // 13 periods to command the pose (the last at tick 12 x 250), then 10 s.
  EXPECT_EQ(skill.report().solve_tick, 12 * 250 + 10000);
}

TEST(CalibrationSkill, ReadingsOutsideTheAveragingWindowsAreIgnored) {
  CalibrationSkill skill(TestParams());
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  Loop loop(skill);
  // A wildly wrong reading whenever the skill is not averaging (moving, settling, returning).
  loop.reading = [&](std::int64_t, const Wrench& w) {
    if (skill.phase() == CalibrationPhase::kAveraging) return w;
    Wrench bad = w;
    bad.force_N += Eigen::Vector3d(50, -80, 30);
    return bad;
  };
  loop.Run(0, 40000);
  ASSERT_EQ(skill.report().outcome, CalibrationOutcome::kSucceeded) << skill.report().message;
  EXPECT_NEAR(skill.report().result.estimate.mass_kg, Truth().mass_kg, 1e-9);
}

TEST(CalibrationSkill, MassOnlyReCalibrationKeepsTheGivenBias) {
  CalibrationSkill skill(TestParams());
  const calibration::SensorBias bias{Truth().f_bias_N, Truth().t_bias_Nm};
  ASSERT_TRUE(skill.StartMassOnly(0, kHome, kHome, bias).started);
  EXPECT_EQ(skill.pose_count(), 2);
  Loop loop(skill);
  loop.Run(0, 40000);
  const CalibrationReport& r = skill.report();
  ASSERT_EQ(r.outcome, CalibrationOutcome::kSucceeded) << r.message;
  EXPECT_EQ(r.mode, CalibrationMode::kMassOnly);
  EXPECT_TRUE(r.result.estimate.f_bias_N == bias.f_bias_N);
  EXPECT_TRUE(r.result.estimate.t_bias_Nm == bias.t_bias_Nm);
  EXPECT_NEAR(r.result.estimate.mass_kg, Truth().mass_kg, 1e-9);
  ExpectNear(r.result.estimate.com_S_m, Truth().com_S_m, 1e-9);
  // (0.3, 1.2): 10 periods; (0, 2.4): 20; each + 750 ticks; home (0.3, 1.2): 10.
  EXPECT_EQ(r.done_tick, (10 + 20) * 250 + 2 * 750 + 10 * 250);
}

TEST(CalibrationSkill, ADegeneratePoseSetIsRefusedWithTheLibrarysMessageAndTheArmReturns) {
  CalibrationSkillParams p = TestParams();
  // Turning j1 (about the vertical) leaves gravity in S unchanged: nothing to tell bias from mass.
  ArmVector a = ArmVector::Zero(), b = ArmVector::Zero(), c = ArmVector::Zero();
  a[0] = 0.3;
  b[0] = -0.3;
  p.pose_offsets_rad = {a, b, c};
  CalibrationSkill skill(p);
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  Loop loop(skill);
  EXPECT_NO_THROW(loop.Run(0, 40000));
  EXPECT_TRUE(skill.done());
  const CalibrationReport& r = skill.report();
  EXPECT_EQ(r.outcome, CalibrationOutcome::kRefused);
  EXPECT_THAT(r.message, HasSubstr("add an orientation"));
  EXPECT_GT(r.pose_condition.Worst(), p.solver.max_condition_number);
  std::printf("refusal: %s\n", r.message.c_str());
}

TEST(CalibrationSkill, MissingSamplesAreRefusedNotGuessed) {
  CalibrationSkill skill(TestParams());
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  const std::int64_t period = skill.params().control_period_ticks();
  // An ideal arm, but no Sample() calls.
  ArmVector q = kHome;
  for (std::int64_t k = 0; k < 40000 && !skill.done(); k += period) q = skill.Goal(k, q);
  EXPECT_EQ(skill.report().outcome, CalibrationOutcome::kRefused);
  EXPECT_THAT(skill.report().message, HasSubstr("pose 0 got no sensor sample"));
}

TEST(CalibrationSkill, APoseOutsideTheJointLimitsIsNotStarted) {
  CalibrationSkill skill(TestParams());
  ArmVector home = kHome;
  home[6] = 0.5;  // j7 0.5 + 2.6 = 3.1 > 3.0 - 0.1
  const StartResult s = skill.Start(0, kHome, home);
  EXPECT_FALSE(s.started);
  EXPECT_THAT(s.message, HasSubstr("puts joint 7 at 3.1 rad"));
  EXPECT_EQ(skill.phase(), CalibrationPhase::kIdle);
}

TEST(CalibrationSkill, AStartWhileRunningIsRefused) {
  CalibrationSkill skill(TestParams());
  ASSERT_TRUE(skill.Start(0, kHome, kHome).started);
  const StartResult s = skill.Start(250, kHome, kHome);
  EXPECT_FALSE(s.started);
  EXPECT_THAT(s.message, HasSubstr("already running"));
}

TEST(CalibrationSkill, AbortReturnsHomeWithoutSolving) {
  CalibrationSkill skill(TestParams());
  ArmVector start = kHome;
  start[1] += 0.2;  // not at home when started: it returns to home, not to the start
  ASSERT_TRUE(skill.Start(0, start, kHome).started);
  Loop loop(skill);
  loop.from = loop.to = start;
  loop.Run(0, 40000, [&](std::int64_t k) {
    if (k == 3000) skill.Abort(k, "operator contact");
  });
  EXPECT_TRUE(skill.done());
  EXPECT_EQ(skill.report().outcome, CalibrationOutcome::kAborted);
  EXPECT_EQ(skill.report().message, "operator contact");
  EXPECT_EQ(skill.report().solve_tick, 3000);
  EXPECT_TRUE((skill.Goal(skill.report().done_tick, kHome) - kHome).isZero(0.0));
  EXPECT_LE(loop.max_goal_step_rad, 1.0);
}

TEST(CalibrationSkill, ParamsOutOfBoundsAreRejectedByName) {
  CalibrationSkillParams p = TestParams();
  p.pose_offsets_rad.assign(9, ArmVector::Zero());
  EXPECT_THAT([&] { p.Validate(); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("pose_offsets_rad must hold 3 to 8")));
  p = TestParams();
  p.settle_s = -1;
  EXPECT_THAT([&] { CalibrationSkill s(p); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("settle_s")));
  p = TestParams();
  p.f_c_hz = 0;
  EXPECT_THAT([&] { p.Validate(); }, ::testing::ThrowsMessage<InputError>(HasSubstr("f_c_hz")));
}

}  // namespace
}  // namespace clever::skills
