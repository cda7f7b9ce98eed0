#include "clever/sensors/platform_velocity_limiter.h"

#include <gtest/gtest.h>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {

PlatformVelocityLimiter::Params Limits() {
  PlatformVelocityLimiter::Params p;
  p.v_lin_max_mps = 0.5;
  p.v_rot_max_radps = 1.0;
  p.a_lin_max_mps2 = 1.0;    // 0.1 m/s per 0.1 s tick
  p.a_rot_max_radps2 = 2.0;  // 0.2 rad/s per tick
  p.tick_period_s = 0.1;
  return p;
}

TEST(PlatformVelocityLimiter, PassesACommandWithinAllBoundsUnchanged) {
  PlatformVelocityLimiter lim(Limits());
  const PlatformVelocity v = lim.Limit({0.05, -0.1});
  EXPECT_DOUBLE_EQ(v.v_lin_mps, 0.05);
  EXPECT_DOUBLE_EQ(v.v_rot_radps, -0.1);
  EXPECT_FALSE(lim.status().any());
}

TEST(PlatformVelocityLimiter, RampsAtTheAccelerationLimitThenHoldsTheSpeedLimit) {
  PlatformVelocityLimiter lim(Limits());
  // Desired 2 m/s: clamped to 0.5, reached in steps of 0.1: 0.1 0.2 0.3 0.4 0.5 0.5.
  const double expected[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.5};
  for (int k = 0; k < 6; ++k) {
    const PlatformVelocity v = lim.Limit({2.0, 0.0});
    EXPECT_NEAR(v.v_lin_mps, expected[k], 1e-12) << "tick " << k;
    EXPECT_TRUE(lim.status().v_lin);
    EXPECT_EQ(lim.status().a_lin, k < 4) << "tick " << k;
    EXPECT_FALSE(lim.status().v_rot || lim.status().a_rot);
  }
}

TEST(PlatformVelocityLimiter, LimitsTheYawRateIndependentlyAndSymmetrically) {
  PlatformVelocityLimiter lim(Limits());
  lim.Reset({0.0, 0.9});
  // From 0.9 rad/s toward -3: clamp to -1, then at most 0.2 rad/s per tick: 0.7.
  const PlatformVelocity v = lim.Limit({0.0, -3.0});
  EXPECT_NEAR(v.v_rot_radps, 0.7, 1e-12);
  EXPECT_TRUE(lim.status().v_rot);
  EXPECT_TRUE(lim.status().a_rot);
  EXPECT_FALSE(lim.status().v_lin || lim.status().a_lin);
  EXPECT_NEAR(lim.last().v_rot_radps, 0.7, 1e-12);
}

TEST(PlatformVelocityLimiter, RejectsANonPositiveBound) {
  PlatformVelocityLimiter::Params p = Limits();
  p.a_rot_max_radps2 = -1.0;
  try {
    PlatformVelocityLimiter lim(p);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "a_rot_max_radps2");
  }
}

}  // namespace
}  // namespace clever::sensors
