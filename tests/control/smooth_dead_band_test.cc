#include "clever/control/smooth_dead_band.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace clever::control {
namespace {

TEST(SmoothDeadBand, IsExactlyZeroAtZero) {
  EXPECT_EQ(SmoothDeadBand(0.0, 40.0), 0.0);
  EXPECT_EQ(SmoothDeadBand(-0.0, 40.0), 0.0);
}

TEST(SmoothDeadBand, IsPlusOrMinusOneAtAndBeyondTheMaximum) {
  // e^(1 - max/max) = e^0 = 1 exactly; beyond max |v| is saturated.
  EXPECT_EQ(SmoothDeadBand(40.0, 40.0), 1.0);
  EXPECT_EQ(SmoothDeadBand(1000.0, 40.0), 1.0);
  EXPECT_EQ(SmoothDeadBand(-40.0, 40.0), -1.0);
  EXPECT_EQ(SmoothDeadBand(-1e9, 40.0), -1.0);
}

TEST(SmoothDeadBand, FollowsTheExponentialInsideTheBand) {
  // Half the maximum: e^(1 - 2) = e^-1. A tenth: e^(1 - 10) = e^-9 ≈ 1.23e-4 (the dead band).
  EXPECT_DOUBLE_EQ(SmoothDeadBand(20.0, 40.0), std::exp(-1.0));
  EXPECT_DOUBLE_EQ(SmoothDeadBand(-4.0, 40.0), -std::exp(-9.0));
  EXPECT_LT(SmoothDeadBand(4.0, 40.0), 1.3e-4);
}

TEST(SmoothDeadBand, IsOddAndMonotonic) {
  double previous = -2.0;
  for (double v = -50.0; v <= 50.0; v += 0.25) {
    const double y = SmoothDeadBand(v, 40.0);
    EXPECT_EQ(y, -SmoothDeadBand(-v, 40.0)) << "v = " << v;
    EXPECT_GE(y, previous) << "v = " << v;
    previous = y;
  }
}

TEST(SmoothDeadBand, ReturnsZeroForANonFiniteValue) {
  EXPECT_EQ(SmoothDeadBand(std::numeric_limits<double>::quiet_NaN(), 40.0), 0.0);
  EXPECT_EQ(SmoothDeadBand(std::numeric_limits<double>::infinity(), 40.0), 0.0);
}

}  // namespace
}  // namespace clever::control
