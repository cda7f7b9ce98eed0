#include "clever/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Rng, BoxMullerGivesTheNumbersNormalGaveBeforeTheZiggurat) {
  // Pinned from the Box-Muller Normal() of main 1f0e0d1: the scan simulations keep these numbers.
  Rng r(42, "ft_noise");
  EXPECT_EQ(r.NormalBoxMuller(0.0, 1.0), 0.78948445147521817);
  EXPECT_EQ(r.NormalBoxMuller(0.0, 1.0), -1.3148329119824431);
  EXPECT_EQ(r.NormalBoxMuller(0.0, 1.0), 1.5535792960117336);
}

TEST(Rng, BoxMullerHasTheRequestedMomentsOverManyDraws) {
  Rng r(7, "moments");
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.NormalBoxMuller(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.025);  // as for Normal above
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.02);
}

TEST(WrapAngle, LeavesAnAngleInRangeAsItIsAndWrapsOthersAsTheRemainderDoes) {
  // The fast path for angles in (-pi, pi] must give what std::remainder gives, bit for bit.
  for (const double a : {0.0, -0.0, 1e-300, 1.0, -1.0, 3.0, -3.0, kPi, std::nextafter(-kPi, 0.0)})
    EXPECT_EQ(WrapAngle(a), std::remainder(a, 2.0 * kPi)) << a;
  EXPECT_EQ(WrapAngle(-kPi), kPi);
  EXPECT_EQ(WrapAngle(7.0), std::remainder(7.0, 2.0 * kPi));
  EXPECT_TRUE(std::isnan(WrapAngle(std::nan(""))));
}

TEST(WrapAngle, MapsIntoMinusPiToPi) {
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
}

}  // namespace
}  // namespace clever
