#include "clever/core/normal_ziggurat.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "clever/core/rng.h"
#include "clever/core/types.h"

namespace clever {
namespace {

constexpr double kR = NormalZiggurat::kTailStart;
constexpr double kV = NormalZiggurat::kLayerArea;

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// Standard normal draws of one stream.
std::vector<double> Draws(std::uint64_t seed, int n) {
  Rng rng(seed, "ziggurat_test");
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = rng.Normal(0.0, 1.0);
  return x;
}

TEST(NormalZiggurat, EveryLayerHasTheSameArea) {
  const NormalZiggurat& z = NormalZiggurat::Instance();
  // Layer i >= 1: width x_i, height f(x_{i+1}) - f(x_i); the base layer: width x_0, height f(r).
  EXPECT_NEAR(z.x(0) * std::exp(-0.5 * kR * kR), kV, 1e-15);
  for (int i = 1; i < NormalZiggurat::kLayers; ++i) {
    EXPECT_NEAR(z.x(i) * (z.f(i + 1) - z.f(i)), kV, 1e-12 * kV) << "layer " << i;
    EXPECT_GT(z.x(i), z.x(i + 1)) << "layer " << i;
  }
}

TEST(NormalZiggurat, TheTopLayerEndsAtThePeakOfTheDensity) {
  // r and v are solved so that the recursion from r reaches f = 1 with the last layer; a wrong
  // constant would leave the top layer too large or too small (a bias at x near 0).
  const NormalZiggurat& z = NormalZiggurat::Instance();
  const int top = NormalZiggurat::kLayers - 1;
  EXPECT_NEAR(z.f(top) + kV / z.x(top), 1.0, 1e-13);
  EXPECT_EQ(z.x(NormalZiggurat::kLayers), 0.0);
  EXPECT_EQ(z.f(NormalZiggurat::kLayers), 1.0);
}

TEST(NormalZiggurat, TheBaseLayerBeyondTheTailStartHasTheTailsArea) {
  // integral of exp(-x^2/2) from r to infinity = sqrt(pi/2) erfc(r / sqrt 2).
  const NormalZiggurat& z = NormalZiggurat::Instance();
  const double tail = std::sqrt(kPi / 2.0) * std::erfc(kR / std::sqrt(2.0));
  EXPECT_NEAR((z.x(0) - kR) * std::exp(-0.5 * kR * kR), tail, 1e-15);
}

TEST(NormalZiggurat, DrawsPassAKolmogorovSmirnovTestAgainstTheStandardNormal) {
  const int n = 1000000;
  std::vector<double> x = Draws(1, n);
  std::sort(x.begin(), x.end());
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = NormalCdf(x[static_cast<std::size_t>(i)]);
    d = std::max({d, std::abs(f - static_cast<double>(i) / n),
                  std::abs(f - static_cast<double>(i + 1) / n)});
  }
  // Critical value at the 0.1 % level: 1.95 / sqrt(n) = 0.00195 (measured D: 0.0007-0.0013 over
  // seeds 1-5).
  EXPECT_LT(d, 1.95 / std::sqrt(static_cast<double>(n)));
}

TEST(NormalZiggurat, DrawsHaveTheMomentsOfTheStandardNormal) {
  const int n = 1000000;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (const double v : Draws(2, n)) {
    s1 += v;
    s2 += v * v;
    s3 += v * v * v;
    s4 += v * v * v * v;
  }
  // Standard errors over n = 1e6: mean 0.001, variance 0.0014, third moment 0.0039, fourth 0.0098;
  // bounds of 5 of them.
  EXPECT_NEAR(s1 / n, 0.0, 0.005);
  EXPECT_NEAR(s2 / n, 1.0, 0.007);
  EXPECT_NEAR(s3 / n, 0.0, 0.02);
  EXPECT_NEAR(s4 / n, 3.0, 0.05);
}

TEST(NormalZiggurat, TailsAreAsFrequentAsTheNormalsBeyondThreeAndBeyondTheTailStart) {
  const int n = 2000000;
  long beyond_3 = 0, beyond_r = 0, negative = 0;
  for (const double v : Draws(3, n)) {
    beyond_3 += std::abs(v) > 3.0;
    beyond_r += std::abs(v) > kR;  // only the tail method gives these
    negative += v < 0.0;
  }
  // Expected counts n P(|x| > t) = n erfc(t / sqrt 2): 5,400 beyond 3 (sd 73) and 516 beyond r
  // (sd 23); n / 2 negative (sd 707). Bounds of 5 standard deviations.
  const auto expect_count = [n](long count, double p) {
    const double mean = n * p, sd = std::sqrt(n * p * (1.0 - p));
    EXPECT_NEAR(static_cast<double>(count), mean, 5.0 * sd) << "p = " << p;
  };
  expect_count(beyond_3, std::erfc(3.0 / std::sqrt(2.0)));
  expect_count(beyond_r, std::erfc(kR / std::sqrt(2.0)));
  expect_count(negative, 0.5);
}

TEST(NormalZiggurat, SameSeedAndStreamGiveTheSameNumbersBitForBit) {
  Rng a(42, "ft_noise"), b(42, "ft_noise");
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(a.Normal(0.0, 1.0), b.Normal(0.0, 1.0)) << "draw " << i;
  // The first numbers of one stream, pinned: a change here changes every noisy trajectory (and the
  // goldens), so it must be deliberate.
  Rng c(42, "ft_noise");
  EXPECT_EQ(c.Normal(0.0, 1.0), -1.1952312278246464);
  EXPECT_EQ(c.Normal(0.0, 1.0), -0.045700914952574813);
  EXPECT_EQ(c.Normal(0.0, 1.0), 0.65945911863151496);
}

TEST(NormalZiggurat, AZeroStandardDeviationGivesTheMeanAndDrawsNothing) {
  Rng a(5, "s"), b(5, "s");
  EXPECT_EQ(a.Normal(3.0, 0.0), 3.0);
  EXPECT_EQ(a.NextU64(), b.NextU64());  // the stream did not move
}

TEST(NormalZiggurat, MeanAndStandardDeviationScaleTheStandardDraw) {
  Rng a(9, "s"), b(9, "s");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Normal(2.0, 0.5), 2.0 + 0.5 * b.Normal(0.0, 1.0));
}

}  // namespace
}  // namespace clever
