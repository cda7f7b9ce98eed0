// The head's sweep plan: a constant-rate ramp of the joint goal with a line every step, in
// integer ticks, and refusal of a sweep faster than the pan/tilt unit.
#include "clever/sensors/head_sweep_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::sensors {
namespace {

using Params = HeadSweepPlan::Params;
constexpr double kDeg = kPi / 180.0;

TEST(HeadSweepPlan, TheDefaultSweepRampsAtAQuarterDegreePerLineOfTheHalfDegreeLms) {
  const HeadSweepPlan plan = HeadSweepPlan::Create(Params(), 0.001);
  // 0.25 deg per 26.67 ms = 9.375 deg/s.
  EXPECT_NEAR(plan.rate_radps(), 9.375 * kDeg, 1e-6);
  // 0.35 rad / 0.25 deg = 80.2 steps: 81 lines.
  ASSERT_EQ(plan.lines().size(), 81u);
  EXPECT_EQ(plan.lines().front().tick, 499);  // first line at the end of the 0.5 s settle
  EXPECT_NEAR(plan.lines().front().goal_rad, 0.20, 1e-12);
  // Line 80 at 0.5 + 80 * 0.026667 = 2.6333 s: tick 2632.
  EXPECT_EQ(plan.lines().back().tick, 2632);
  EXPECT_EQ(plan.duration_ticks(), 2633);
  // Goal of the last line: 0.2 + 80 * 0.25 deg, within one tick of ramp (0.16 mrad).
  EXPECT_NEAR(plan.lines().back().goal_rad, 0.20 + 80 * 0.25 * kDeg, 1.7e-4);
}

TEST(HeadSweepPlan, LinesAreOneLinePeriodApartWithinOneTick) {
  const HeadSweepPlan plan = HeadSweepPlan::Create(Params(), 0.001);
  for (std::size_t k = 1; k < plan.lines().size(); ++k) {
    const int gap = plan.lines()[k].tick - plan.lines()[k - 1].tick;
    EXPECT_TRUE(gap == 26 || gap == 27) << "line " << k << " gap " << gap;
    EXPECT_EQ(plan.LineAtTick(plan.lines()[k].tick), static_cast<int>(k));
    EXPECT_EQ(plan.LineAtTick(plan.lines()[k].tick - 1), -1);
  }
  EXPECT_EQ(plan.LineAtTick(-1), -1);
  EXPECT_EQ(plan.LineAtTick(plan.duration_ticks()), -1);
}

TEST(HeadSweepPlan, TheGoalHoldsTheStartRampsAndHoldsTheEnd) {
  Params p;
  p.start_rad = 0.5;
  p.end_rad = 0.3;  // downwards
  const HeadSweepPlan plan = HeadSweepPlan::Create(p, 0.001);
  EXPECT_LT(plan.rate_radps(), 0.0);
  EXPECT_DOUBLE_EQ(plan.GoalAtTick_rad(0), 0.5);
  EXPECT_DOUBLE_EQ(plan.GoalAtTick_rad(498), 0.5);  // t = 0.499 s: still settling
  // t = 1.5 s: 1 s of ramp at -9.375 deg/s.
  EXPECT_NEAR(plan.GoalAtTick_rad(1499), 0.5 - 9.375 * kDeg, 1e-9);
  EXPECT_DOUBLE_EQ(plan.GoalAtTick_rad(100000), 0.3);
  for (const HeadSweepPlan::Line& l : plan.lines()) {
    EXPECT_LE(l.goal_rad, 0.5);
    EXPECT_GE(l.goal_rad, 0.3);
  }
}

TEST(HeadSweepPlan, ASweepFasterThanThePanTiltUnitIsRefusedWithTheRateItNeeds) {
  Params p;
  p.step_per_line_rad = 1.0 * kDeg;
  p.line_period_s = 1.0 / 75.0;  // 75 deg/s > 60 deg/s
  try {
    (void)HeadSweepPlan::Create(p, 0.001);
    FAIL() << "75 deg/s accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sweep.step_per_line_rad");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("needs 1.309"));
  }
}

TEST(HeadSweepPlan, AnglesOutsideTheJointRangeOrATickLongerThanALineAreRefused) {
  Params p;
  p.end_rad = 0.9;  // tilt range +-0.8
  EXPECT_THROW((void)HeadSweepPlan::Create(p, 0.001), InputError);
  p = Params();
  EXPECT_THROW((void)HeadSweepPlan::Create(p, 0.05), InputError);  // 50 ms tick, 26.7 ms line
  EXPECT_THROW((void)HeadSweepPlan::Create(p, 0.0), InputError);
}

}  // namespace
}  // namespace clever::sensors
