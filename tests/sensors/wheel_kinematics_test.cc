#include "clever/sensors/wheel_kinematics.h"

#include <gtest/gtest.h>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {

WheelKinematics Nominal() { return WheelKinematics({/*wheel_radius_m=*/0.1, /*track_m=*/0.5}); }

TEST(WheelKinematics, InverseGivesTheOuterWheelTheFasterRateInALeftTurn) {
  // v = 0.5, w = 1: w_l = (0.5 - 1 * 0.25)/0.1 = 2.5 rad/s, w_r = (0.5 + 0.25)/0.1 = 7.5 rad/s.
  const WheelRates w = Nominal().ToWheelRates({0.5, 1.0});
  EXPECT_DOUBLE_EQ(w.left_radps, 2.5);
  EXPECT_DOUBLE_EQ(w.right_radps, 7.5);
}

TEST(WheelKinematics, TurningOnTheSpotSpinsTheWheelsOppositely) {
  // v = 0, w = -2: w_l = +2 * 0.25/0.1 = 5, w_r = -5.
  const WheelRates w = Nominal().ToWheelRates({0.0, -2.0});
  EXPECT_DOUBLE_EQ(w.left_radps, 5.0);
  EXPECT_DOUBLE_EQ(w.right_radps, -5.0);
}

TEST(WheelKinematics, ForwardGivesTheMeanSpeedAndTheDifferenceOverTheTrack) {
  // w_l = 4, w_r = 6: v = 0.1 (6 + 4)/2 = 0.5 m/s, w = 0.1 (6 - 4)/0.5 = 0.4 rad/s.
  const PlatformVelocity v = Nominal().ToPlatformVelocity({4.0, 6.0});
  EXPECT_DOUBLE_EQ(v.v_lin_mps, 0.5);
  EXPECT_DOUBLE_EQ(v.v_rot_radps, 0.4);
}

TEST(WheelKinematics, ForwardUndoesInverse) {
  const WheelKinematics k = Nominal();
  for (double v : {-0.7, 0.0, 0.3}) {
    for (double w : {-1.5, 0.0, 0.9}) {
      const PlatformVelocity back = k.ToPlatformVelocity(k.ToWheelRates({v, w}));
      EXPECT_NEAR(back.v_lin_mps, v, 1e-14);
      EXPECT_NEAR(back.v_rot_radps, w, 1e-14);
    }
  }
}

TEST(WheelKinematics, RejectsANonPositiveRadius) {
  try {
    WheelKinematics k({0.0, 0.5});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "wheel_radius_m");
  }
}

}  // namespace
}  // namespace clever::sensors
