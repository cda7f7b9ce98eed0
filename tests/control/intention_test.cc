#include "clever/control/intention.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Intention, KappaIsExactlyOneHalfAtTheThreshold) {
  // F_y M_z = 10 N * -5 N m = -50 N²m = ε: -atan(0)/π + 1/2 = 1/2.
  const Intention intention(Intention::Params{});
  EXPECT_EQ(intention.Kappa(10.0, -5.0), 0.5);
}

TEST(Intention, KappaTendsToOneBelowAndToZeroAboveTheThreshold) {
  // F_y M_z - ε = ∓1e6: kappa = 1/2 ± atan(1e6)/π = 1/2 ± (1/2 - 1/(π 1e6)), i.e. within 3.2e-7 of
  // 1 or 0.
  const Intention intention(Intention::Params{});
  EXPECT_NEAR(intention.Kappa(1000.0, -1000.0 + 0.05), 1.0, 4e-7);
  EXPECT_NEAR(intention.Kappa(1000.0, 1000.0), 0.0, 4e-7);
  EXPECT_GT(intention.Kappa(30.0, -5.0), 0.99);  // -150 N²m, typical "turn about the grasp"
  EXPECT_LT(intention.Kappa(30.0, 5.0), 0.01);   // +150 N²m, classic guidance
}

TEST(Intention, WithoutMomentKappaIsSmall) {
  // F_y M_z = 0: kappa = 1/2 - atan(50)/π = atan(1/50)/π ≈ 0.006366.
  const Intention intention(Intention::Params{});
  EXPECT_NEAR(intention.Kappa(20.0, 0.0), std::atan(0.02) / kPi, 1e-15);
}

TEST(Intention, KappaIsSymmetricUnderReversingForceAndMoment) {
  const Intention intention(Intention::Params{});
  for (double F = -40.0; F <= 40.0; F += 2.5) {
    for (double M = -8.0; M <= 8.0; M += 0.5) {
      EXPECT_EQ(intention.Kappa(F, M), intention.Kappa(-F, -M)) << "F = " << F << " M = " << M;
    }
  }
}

TEST(Intention, KappaFallsMonotonicallyWithTheProduct) {
  const Intention intention(Intention::Params{});
  double previous = 2.0;
  for (double product = -500.0; product <= 500.0; product += 0.5) {
    const double kappa = intention.Kappa(product / 4.0, 4.0);
    EXPECT_LT(kappa, previous) << "F_y M_z = " << product;
    EXPECT_GT(kappa, 0.0);
    EXPECT_LT(kappa, 1.0);
    previous = kappa;
  }
}

TEST(Intention, RhoSetsTheSmoothness) {
  // ρ = 0.01 at 100 N²m past the threshold: 1/2 - atan(1)/π = 1/4.
  Intention::Params params;
  params.rho_per_N2m = 0.01;
  const Intention intention(params);
  EXPECT_NEAR(intention.Kappa(10.0, 5.0), 0.25, 1e-15);
}

TEST(Intention, ValidateNamesTheOffendingField) {
  Intention::Params params;
  params.rho_per_N2m = -1.0;
  EXPECT_THAT([&] { Intention i(params); }, ThrowsMessage<InputError>(HasSubstr("rho_per_N2m")));
}

}  // namespace
}  // namespace clever::control
