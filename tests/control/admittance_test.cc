#include "clever/control/admittance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clever/control/rotations.h"
#include "clever/core/error.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Wrench Force(const Eigen::Vector3d& F_N) {
  Wrench w;
  w.force_N = F_N;
  return w;
}

TEST(Admittance, MassDamperStepResponseMatchesTheClosedFormAtEverySample) {
  // M = 60 kg, D = 250 N s/m, F = 20 N from rest: tau = M/D = 0.24 s,
  // v(t) = F/D (1 - e^(-t/tau)), x(t) = F/D (t - tau (1 - e^(-t/tau))). F/D = 0.08 m/s < v_max.
  Admittance admittance(Admittance::Params{});
  TcpPose pose;
  const double F = 20.0, D = 250.0, tau = 0.24;
  for (int k = 1; k <= 40; ++k) {
    const auto result = admittance.Step(pose, Force({F, 0, 0}));
    pose = result.next;
    const double t = k / 4.0;
    EXPECT_NEAR(pose.r_P.x(), F / D * (t - tau * (1.0 - std::exp(-t / tau))), 1e-12) << "k = " << k;
    EXPECT_NEAR(result.velocity_P[0], F / D * (1.0 - std::exp(-t / tau)), 1e-12) << "k = " << k;
    EXPECT_FALSE(result.saturated);
  }
  EXPECT_EQ(pose.r_P.y(), 0.0);
}

TEST(Admittance, MassSpringDamperStepResponseMatchesTheClosedForm) {
  // M = 60, D = 250, K = 400 on y, F = 30 N: omega_n = sqrt(K/M) = 2.582 rad/s,
  // zeta = D / (2 sqrt(K M)) = 0.807, omega_d = omega_n sqrt(1 - zeta²);
  // y(t) = F/K (1 - e^(-zeta omega_n t) (cos omega_d t + zeta / sqrt(1 - zeta²) sin omega_d t)).
  // Peak speed ≈ 0.08 m/s stays under v_max = 0.15 m/s.
  Admittance::Params params;
  params.stiffness_N_per_m.y() = 400.0;
  Admittance admittance(params);
  const double M = 60.0, D = 250.0, K = 400.0, F = 30.0;
  const double wn = std::sqrt(K / M), zeta = D / (2.0 * std::sqrt(K * M)),
               wd = wn * std::sqrt(1 - zeta * zeta);
  TcpPose pose;
  for (int k = 1; k <= 40; ++k) {
    const auto result = admittance.Step(pose, Force({0, F, 0}));
    ASSERT_FALSE(result.saturated);
    pose = result.next;
    const double t = k / 4.0;
    const double expected =
        F / K *
        (1.0 - std::exp(-zeta * wn * t) *
                   (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
    EXPECT_NEAR(pose.r_P.y(), expected, 1e-12) << "k = " << k;
  }
  EXPECT_NEAR(pose.r_P.y(), F / K, 1e-6);  // settled at the static deflection
}

TEST(Admittance, TheSpringPullsBackToTheReference) {
  // Without force, a tool 0.05 m off the reference on z returns to it (K > 0, D > 0).
  Admittance::Params params;
  params.stiffness_N_per_m.z() = 400.0;
  Admittance admittance(params);
  TcpPose reference;
  reference.r_P = Eigen::Vector3d(0.6, 0.0, 0.8);
  admittance.SetReference(reference);
  TcpPose pose = reference;
  pose.r_P.z() += 0.05;
  for (int k = 0; k < 80; ++k) pose = admittance.Step(pose, Wrench{}).next;
  EXPECT_NEAR(pose.r_P.z(), 0.8, 1e-6);
}

TEST(Admittance, RotationAboutOneAxisFollowsTheMassDamperClosedForm) {
  // I = 5 kg m², D = 20 N m s/rad, M_z = 4 N m: tau = 0.25 s, theta(t) = M/D (t - tau (1 -
  // e^(-t/tau))).
  Admittance admittance(Admittance::Params{});
  TcpPose pose;
  Wrench w;
  w.torque_Nm = Eigen::Vector3d(0, 0, 4.0);
  for (int k = 1; k <= 12; ++k) pose = admittance.Step(pose, w).next;
  const double t = 3.0, expected = 0.2 * (t - 0.25 * (1.0 - std::exp(-t / 0.25)));
  EXPECT_TRUE(pose.A_P.isApprox(RotationXYZ(0, 0, expected), 1e-12));
}

TEST(Admittance, SpeedIsLimitedPerAxis) {
  // F = 1000 N on x: unlimited steady speed 4 m/s; each step is at most v_max / f_c = 0.0375 m.
  Admittance admittance(Admittance::Params{});
  TcpPose pose;
  for (int k = 0; k < 20; ++k) {
    const auto result = admittance.Step(pose, Force({1000.0, 0, 0}));
    EXPECT_LE(result.next.r_P.x() - pose.r_P.x(), 0.0375 + 1e-15);
    EXPECT_LE(result.velocity_P[0], 0.15);
    pose = result.next;
  }
  EXPECT_NEAR(pose.r_P.x(), 20 * 0.0375, 1e-12);
}

TEST(Admittance, PlanarMaskAndScaleZeroHoldTheOtherAxes) {
  Admittance::Params params;
  params.axes = AxisMask::Planar();
  Admittance admittance(params);
  Wrench w;
  w.force_N = Eigen::Vector3d(20, 20, 20);
  w.torque_Nm = Eigen::Vector3d(4, 4, 4);
  const auto result = admittance.Step(TcpPose{}, w);
  EXPECT_GT(result.next.r_P.x(), 0.0);
  EXPECT_EQ(result.next.r_P.z(), 0.0);
  const Eigen::Vector3d theta = RotationVector(result.next.A_P);
  EXPECT_NEAR(theta.x(), 0.0, 1e-15);
  EXPECT_GT(theta.z(), 0.0);
  admittance.Reset();
  EXPECT_EQ(admittance.Step(TcpPose{}, w, 0.0).next.r_P.norm(), 0.0);
}

TEST(Admittance, ValidateNamesTheOffendingField) {
  Admittance::Params params;
  params.mass_kg.y() = 0.0;
  EXPECT_THAT([&] { Admittance a(params); },
              ThrowsMessage<InputError>(HasSubstr("mass_kg[y] must be finite and > 0")));
}

}  // namespace
}  // namespace clever::control
