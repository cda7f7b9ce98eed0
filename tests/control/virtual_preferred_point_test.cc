// Equation 16, the virtual preferred point: Δr(t + 1/f_c) = Δr(t) + κ h sign(F_y) e^(1 -
// F_max/|F_y|), |F_y| saturated at F_max, κ clamped to [0, 1], |Δr| clamped to offset_limit_m.
#include "clever/control/virtual_preferred_point.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "clever/core/error.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;

// The section 4.7 values: h = 0.025 m per period, F_max = 40 N, a 1 m limit.
VirtualPreferredPoint::Params Paper() { return {}; }

// The closed form of one step, written out independently of SmoothDeadBand.
double Eq16Step(double kappa, double h, double F_y, double F_max) {
  if (F_y == 0.0) return 0.0;
  const double f = std::min(std::abs(F_y), F_max);
  return kappa * h * (F_y > 0 ? 1.0 : -1.0) * std::exp(1.0 - F_max / f);
}

TEST(VirtualPreferredPoint, DoesNotMoveWhenKappaIsZero) {
  VirtualPreferredPoint vpp(VirtualPreferredPoint::Params{});
  EXPECT_EQ(vpp.Step(0.0, 40.0).delta_r_pref_y_m, 0.0);
  EXPECT_EQ(vpp.state().delta_r_pref_y_m, 0.0);
}

TEST(VirtualPreferredPoint, IncrementsWithTheSignOfTheForce) {
  // kappa = 1, |F_y| = F_max: ±h = ±0.025 m per period. kappa = 0.5, F_y = 20 N: 0.5 * 0.025 *
  // e^-1.
  VirtualPreferredPoint vpp(VirtualPreferredPoint::Params{});
  EXPECT_NEAR(vpp.Step(1.0, 40.0).delta_r_pref_y_m, 0.025, 1e-15);
  EXPECT_NEAR(vpp.Step(1.0, -40.0).delta_r_pref_y_m, 0.0, 1e-15);
  EXPECT_NEAR(vpp.Step(1.0, -40.0).delta_r_pref_y_m, -0.025, 1e-15);
  vpp.Reset();
  EXPECT_NEAR(vpp.Step(0.5, 20.0).delta_r_pref_y_m, 0.5 * 0.025 * std::exp(-1.0), 1e-15);
}

TEST(VirtualPreferredPoint, OneStepMatchesEquation16) {
  VirtualPreferredPoint vpp(Paper());
  // kappa 0.5, F_y 20 N: 0.5 x 0.025 x e^(1 - 40/20) = 0.0125 e^-1 = 0.00459849301464303 m
  // (measured: equal to the last bit; the tolerances allow the rounding of the literal).
  const auto r = vpp.Step(0.5, 20.0);
  EXPECT_NEAR(r.delta_r_pref_y_m, 0.00459849301464303, 1e-16);
  EXPECT_NEAR(r.delta_r_pref_y_m, Eq16Step(0.5, 0.025, 20.0, 40.0), 1e-17);
  EXPECT_FALSE(r.clamped);
  EXPECT_FALSE(r.input_rejected);
  EXPECT_EQ(vpp.state().delta_r_pref_y_m, r.delta_r_pref_y_m);
}

TEST(VirtualPreferredPoint, MovesAgainstANegativeForce) {
  VirtualPreferredPoint vpp(Paper());
  // sign(F_y) = -1: -0.9 x 0.025 x e^(1 - 40/30) = -0.0225 e^(-1/3) = -0.016121... m.
  EXPECT_NEAR(vpp.Step(0.9, -30.0).delta_r_pref_y_m, Eq16Step(0.9, 0.025, -30.0, 40.0), 1e-17);
  EXPECT_LT(vpp.state().delta_r_pref_y_m, 0.0);
}

TEST(VirtualPreferredPoint, SaturatesAtFmaxToHTimesKappa) {
  VirtualPreferredPoint vpp(Paper());
  // |F_y| >= F_max: the dead band is 1, the step kappa h = 0.025 m at kappa 1.
  EXPECT_DOUBLE_EQ(vpp.Step(1.0, 40.0).delta_r_pref_y_m, 0.025);
  EXPECT_DOUBLE_EQ(vpp.Step(1.0, 400.0).delta_r_pref_y_m, 0.05);
}

TEST(VirtualPreferredPoint, IntegratesOverControlPeriods) {
  VirtualPreferredPoint vpp(Paper());
  // 10 periods of kappa 0.8, F_y 35 N: 10 x 0.8 x 0.025 x e^(1 - 40/35) = 0.2 e^(-1/7)
  // (measured residual of the sum: 5.6e-17).
  for (int i = 0; i < 10; ++i) (void)vpp.Step(0.8, 35.0);
  EXPECT_NEAR(vpp.state().delta_r_pref_y_m, 0.2 * std::exp(-1.0 / 7.0), 1e-15);
}

TEST(VirtualPreferredPoint, ClampsKappaToTheUnitInterval) {
  VirtualPreferredPoint a(Paper()), b(Paper());
  EXPECT_EQ(a.Step(1.7, 25.0).delta_r_pref_y_m, b.Step(1.0, 25.0).delta_r_pref_y_m);
  // kappa <= 0 or no force: no motion (sign(0) e^(...) is defined as 0).
  EXPECT_EQ(a.Step(-0.3, 25.0).delta_r_pref_y_m, b.state().delta_r_pref_y_m);
  EXPECT_EQ(a.Step(1.0, 0.0).delta_r_pref_y_m, b.state().delta_r_pref_y_m);
}

TEST(VirtualPreferredPoint, ClampsTheOffsetToTheLimitAndComesBack) {
  VirtualPreferredPoint::Params p = Paper();
  p.h_m = 0.4;
  p.offset_limit_m = 1.0;
  VirtualPreferredPoint vpp(p);
  // Steps of 0.4 m at saturation: 0.4, 0.8, then 1.2 clamped to 1.0, and it stays there.
  EXPECT_FALSE(vpp.Step(1.0, 50.0).clamped);
  EXPECT_FALSE(vpp.Step(1.0, 50.0).clamped);
  auto r = vpp.Step(1.0, 50.0);
  EXPECT_TRUE(r.clamped);
  EXPECT_EQ(r.delta_r_pref_y_m, 1.0);
  r = vpp.Step(1.0, 50.0);
  EXPECT_TRUE(r.clamped);
  EXPECT_EQ(r.delta_r_pref_y_m, 1.0);
  // A push the other way moves it back at once (no wind-up): 1.0 - 0.4 = 0.6.
  r = vpp.Step(1.0, -50.0);
  EXPECT_FALSE(r.clamped);
  EXPECT_NEAR(r.delta_r_pref_y_m, 0.6, 1e-15);
  // And the negative limit likewise: 0.6 - 4 x 0.4 = -1.0 (clamped from -1.0 or beyond).
  for (int i = 0; i < 5; ++i) r = vpp.Step(1.0, -50.0);
  EXPECT_TRUE(r.clamped);
  EXPECT_EQ(r.delta_r_pref_y_m, -1.0);
}

TEST(VirtualPreferredPoint, RejectsNonFiniteInputAndHoldsTheOffset) {
  VirtualPreferredPoint vpp(Paper());
  const double held = vpp.Step(1.0, 40.0).delta_r_pref_y_m;
  for (const auto& [kappa, F_y] : {std::pair{std::numeric_limits<double>::quiet_NaN(), 30.0},
                                   std::pair{1.0, std::numeric_limits<double>::infinity()}}) {
    const auto r = vpp.Step(kappa, F_y);
    EXPECT_TRUE(r.input_rejected);
    EXPECT_EQ(r.delta_r_pref_y_m, held);
    EXPECT_EQ(vpp.state().delta_r_pref_y_m, held);
  }
}

TEST(VirtualPreferredPoint, ResetReturnsToTheConfiguredPreferredPoint) {
  VirtualPreferredPoint vpp(Paper());
  (void)vpp.Step(1.0, 40.0);
  vpp.Reset();
  EXPECT_EQ(vpp.state().delta_r_pref_y_m, 0.0);
}

TEST(VirtualPreferredPoint, InvalidParamsThrowNamingTheField) {
  using Params = VirtualPreferredPoint::Params;
  for (const auto& [field, name] :
       {std::pair{&Params::h_m, "h_m"}, std::pair{&Params::F_max_N, "F_max_N"},
        std::pair{&Params::offset_limit_m, "offset_limit_m"}}) {
    Params p = Paper();
    p.*field = 0.0;
    try {
      const VirtualPreferredPoint vpp(p);
      ADD_FAILURE() << name << " = 0 accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string("VirtualPreferredPoint.") + name));
    }
  }
}

}  // namespace
}  // namespace clever::control
