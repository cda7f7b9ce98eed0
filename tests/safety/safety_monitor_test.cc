#include "clever/safety/safety_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/rng.h"

namespace clever::safety {
namespace {

constexpr double kDt = 0.001;

/// A quiet reading: a noisy sensor at rest, the arm on its setpoint, a goal every period.
SafetyMonitor::Reading Quiet(int tick, Rng& rng) {
  SafetyMonitor::Reading r;
  r.t_s = tick * kDt;
  for (int a = 0; a < 3; ++a) {
    r.ft_S.force_N[a] = rng.Normal(0.0, 0.5);
    r.ft_S.torque_Nm[a] = rng.Normal(0.0, 0.02);
  }
  r.ft_has_noise = true;
  r.since_bridge_goal_s = (tick % 250) * kDt;
  return r;
}

TEST(SafetyMonitor, ANoisySensorAtRestWithTheArmOnItsSetpointNeverTrips) {
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  Rng rng(3, "test");
  for (int k = 0; k < 5000; ++k) ASSERT_FALSE(m.Check(Quiet(k, rng))) << m.trip().cause;
  EXPECT_FALSE(m.tripped());
  // The change of white noise between samples has sqrt(2) x 0.5 N = 0.71 N RMS; the largest of
  // the 50-sample windows over 5 s and three axes lies within 1.5 times that.
  EXPECT_LT(m.peaks().ft_step_rms_N, 1.5 * std::sqrt(2.0) * 0.5);
  EXPECT_GT(m.peaks().ft_step_rms_N, std::sqrt(2.0) * 0.5);
}

TEST(SafetyMonitor, ANoiseBurstTripsWithinItsWindowNamingTheAxis) {
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  Rng rng(3, "test");
  int k = 0;
  for (; k < 1000; ++k) ASSERT_FALSE(m.Check(Quiet(k, rng)));
  Rng burst(4, "burst");
  for (; k < 1300 && !m.tripped(); ++k) {
    SafetyMonitor::Reading r = Quiet(k, rng);
    r.ft_S.force_N.y() += burst.Normal(0.0, 25.0);
    m.Check(r);
  }
  ASSERT_TRUE(m.tripped());
  EXPECT_LE(m.trip().t_s, 1.05);  // the window is 0.05 s
  EXPECT_NE(m.trip().cause.find("fy"), std::string::npos) << m.trip().cause;
}

TEST(SafetyMonitor, StaleReadingsOfANoisySensorTripAfterTheSamplesAllowed) {
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  Rng rng(3, "test");
  int k = 0;
  for (; k < 100; ++k) m.Check(Quiet(k, rng));
  const SafetyMonitor::Reading frozen = Quiet(k, rng);
  for (int i = 0; i < 4; ++i) {
    SafetyMonitor::Reading r = frozen;
    r.t_s = (k + i) * kDt;
    EXPECT_FALSE(m.Check(r)) << i;
  }
  SafetyMonitor::Reading r = frozen;
  r.t_s = (k + 4) * kDt;
  EXPECT_TRUE(m.Check(r));
  EXPECT_NE(m.trip().cause.find("stale"), std::string::npos);
}

TEST(SafetyMonitor, AnIdealSensorThatRepeatsItselfIsNotStale) {
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  for (int k = 0; k < 100; ++k) {
    SafetyMonitor::Reading r;
    r.t_s = k * kDt;
    r.ft_S.force_N.z() = 12.0;
    EXPECT_FALSE(m.Check(r));
  }
}

TEST(SafetyMonitor, SaturationANonFiniteReadingAndAnImplausibleUserForceTrip) {
  Rng rng(3, "test");
  {
    SafetyMonitor m(SafetyMonitor::Params{}, kDt);
    SafetyMonitor::Reading r = Quiet(0, rng);
    r.ft_saturated = true;
    EXPECT_TRUE(m.Check(r));
    EXPECT_NE(m.trip().cause.find("saturated"), std::string::npos);
  }
  {
    SafetyMonitor m(SafetyMonitor::Params{}, kDt);
    SafetyMonitor::Reading r = Quiet(0, rng);
    r.ft_S.force_N.x() = std::nan("");
    EXPECT_TRUE(m.Check(r));
  }
  {
    SafetyMonitor m(SafetyMonitor::Params{}, kDt);
    SafetyMonitor::Reading r = Quiet(0, rng);
    r.user_force_N = 251.0;
    EXPECT_TRUE(m.Check(r));
    EXPECT_NE(m.trip().cause.find("user force"), std::string::npos);
  }
}

TEST(SafetyMonitor, AJointThatLeavesItsSetpointTripsOnlyAfterTheTrackingTime) {
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  Rng rng(3, "test");
  int k = 0;
  for (; k < 49; ++k) {
    SafetyMonitor::Reading r = Quiet(k, rng);
    r.q_setpoint_rad[3] = 0.06;
    ASSERT_FALSE(m.Check(r)) << k;
  }
  SafetyMonitor::Reading r = Quiet(k, rng);
  r.q_setpoint_rad[3] = 0.06;
  EXPECT_TRUE(m.Check(r));
  EXPECT_NE(m.trip().cause.find("joint 4"), std::string::npos) << m.trip().cause;
}

TEST(SafetyMonitor, AMissedBridgeGoalTripsAfterOneAndAHalfPeriods) {
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  Rng rng(3, "test");
  for (int k = 0; k <= 375; ++k) {
    SafetyMonitor::Reading r = Quiet(k, rng);
    r.since_bridge_goal_s = k * kDt;
    ASSERT_FALSE(m.Check(r)) << k;
  }
  SafetyMonitor::Reading r = Quiet(376, rng);
  r.since_bridge_goal_s = 0.376;
  EXPECT_TRUE(m.Check(r));
}

TEST(SafetyMonitor, JawsClosingPastTheirGripTripButOpeningThemDoesNot) {
  Rng rng(3, "test");
  SafetyMonitor::Reading r = Quiet(0, rng);
  r.jaws_commanded_closed = true;
  r.holding = true;
  r.gripper_opening_m = 0.02;
  SafetyMonitor m(SafetyMonitor::Params{}, kDt);
  EXPECT_FALSE(m.Check(r));
  r.holding = false;  // the hold gave way
  r.gripper_opening_m = 0.017;
  EXPECT_FALSE(m.Check(r));
  r.gripper_opening_m = 0.0155;
  EXPECT_TRUE(m.Check(r));
  EXPECT_NE(m.trip().cause.find("lost its object"), std::string::npos);

  SafetyMonitor released(SafetyMonitor::Params{}, kDt);
  r = Quiet(0, rng);
  r.jaws_commanded_closed = true;
  r.holding = true;
  r.gripper_opening_m = 0.02;
  EXPECT_FALSE(released.Check(r));
  r.jaws_commanded_closed = false;  // opened: nothing is held any more
  r.holding = false;
  EXPECT_FALSE(released.Check(r));
  r.jaws_commanded_closed = true;  // closed again on nothing
  r.gripper_opening_m = 0.0;
  EXPECT_FALSE(released.Check(r));
}

TEST(SafetyMonitor, SwitchedOffItOnlyRecordsWhatItSaw) {
  SafetyMonitor::Params p;
  p.enabled = false;
  SafetyMonitor m(p, kDt);
  Rng rng(3, "test");
  SafetyMonitor::Reading r = Quiet(0, rng);
  r.ft_saturated = true;
  r.user_force_N = 400.0;
  EXPECT_FALSE(m.Check(r));
  EXPECT_FALSE(m.tripped());
  EXPECT_DOUBLE_EQ(m.peaks().user_force_N, 400.0);
}

}  // namespace
}  // namespace clever::safety
