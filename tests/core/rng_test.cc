#include "clever/core/rng.h"

#include <gtest/gtest.h>

#include "clever/core/types.h"

namespace clever {
namespace {

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
  Rng a(42, "ft_noise"), b(42, "ft_noise");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(Rng, DifferentStreamsUnderOneSeedAreIndependent) {
  Rng a(42, "ft_noise"), b(42, "tremor");
  EXPECT_NE(a.NextU64(), b.NextU64());
}

TEST(Rng, NormalHasTheRequestedMomentsOverManyDraws) {
  Rng r(7, "moments");
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard error of the mean is 2/sqrt(n) = 0.0045; allow about 5 of them.
  EXPECT_NEAR(mean, 1.0, 0.025);
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.02);
}

TEST(WrapAngle, MapsIntoMinusPiToPi) {
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
}

}  // namespace
}  // namespace clever
