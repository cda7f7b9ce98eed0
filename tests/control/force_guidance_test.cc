#include "clever/control/force_guidance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "clever/control/rotations.h"
#include "clever/core/error.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Wrench MakeWrench(const Eigen::Vector3d& F_N, const Eigen::Vector3d& M_Nm) {
  Wrench w;
  w.force_N = F_N;
  w.torque_Nm = M_Nm;
  return w;
}

TcpPose StartPose() {
  TcpPose pose;
  pose.r_P = Eigen::Vector3d(0.6, 0.1, 0.9);
  pose.A_P = RotationXYZ(0.3, -0.2, 0.5);
  return pose;
}

TEST(ForceGuidance, WithoutForceTheToolStaysPut) {
  const ForceGuidance law(ForceGuidance::Params{});
  const auto result = law.Step(StartPose(), Wrench{});
  EXPECT_EQ(result.status, ForceGuidance::Status::kOk);
  EXPECT_TRUE(result.next.r_P.isApprox(StartPose().r_P, 0.0));
  EXPECT_TRUE(result.next.A_P.isApprox(StartPose().A_P, 1e-15));
}

TEST(ForceGuidance, FullForceMovesTheToolByVmaxOverFcPerPeriod) {
  // Defaults: v_max / f_c = 0.15 / 4 = 0.0375 m at |F_x| = F_max = 40 N.
  const ForceGuidance law(ForceGuidance::Params{});
  const auto result = law.Step(StartPose(), MakeWrench({40.0, 0, 0}, {0, 0, 0}));
  EXPECT_NEAR(result.next.r_P.x() - StartPose().r_P.x(), 0.0375, 1e-15);
  EXPECT_EQ(result.next.r_P.y(), StartPose().r_P.y());
  EXPECT_EQ(result.next.r_P.z(), StartPose().r_P.z());
}

TEST(ForceGuidance, HalfTheMaximumForceGivesAnExponentialFraction) {
  // F_y = -20 N: step = -0.0375 * e^(1 - 40/20) = -0.0375 / e.
  const ForceGuidance law(ForceGuidance::Params{});
  const auto result = law.Step(StartPose(), MakeWrench({0, -20.0, 0}, {0, 0, 0}));
  EXPECT_NEAR(result.delta_r_P.y(), -0.0375 * std::exp(-1.0), 1e-15);
}

TEST(ForceGuidance, TheScaleOneMinusKappaShrinksTheStepAndIsClampedToZeroOne) {
  const ForceGuidance law(ForceGuidance::Params{});
  const Wrench push = MakeWrench({40.0, 0, 0}, {0, 0, 8.0});
  EXPECT_NEAR(law.Step(StartPose(), push, 0.25).delta_r_P.x(), 0.25 * 0.0375, 1e-15);
  EXPECT_NEAR(law.Step(StartPose(), push, 0.25).w_rad.z(), 0.25 * 0.1, 1e-15);
  EXPECT_EQ(law.Step(StartPose(), push, 3.0).delta_r_P.x(),
            law.Step(StartPose(), push, 1.0).delta_r_P.x());
  EXPECT_EQ(law.Step(StartPose(), push, -1.0).delta_r_P.x(), 0.0);
}

TEST(ForceGuidance, FullMomentRotatesAboutTheAxesOfThePlatformFrame) {
  // omega_max / f_c = 0.4 / 4 = 0.1 rad about z of P: A_next = Rz(0.1) A (left product), which for
  // a tilted tool differs from turning about the tool's own z axis (A Rz(0.1)).
  const ForceGuidance law(ForceGuidance::Params{});
  const TcpPose start = StartPose();
  const auto result = law.Step(start, MakeWrench({0, 0, 0}, {0, 0, 8.0}));
  const Eigen::Matrix3d expected = RotationXYZ(0, 0, 0.1) * start.A_P;
  EXPECT_TRUE(result.next.A_P.isApprox(expected, 1e-14));
  EXPECT_FALSE(result.next.A_P.isApprox(start.A_P * RotationXYZ(0, 0, 0.1), 1e-3));
  EXPECT_TRUE(result.next.r_P.isApprox(start.r_P, 0.0));
}

TEST(ForceGuidance, RotationConventionIsRxTimesRyTimesRz) {
  const ForceGuidance law(ForceGuidance::Params{});
  TcpPose start;
  const auto result = law.Step(start, MakeWrench({0, 0, 0}, {8.0, -8.0, 8.0}));
  const Eigen::Matrix3d expected = RotationFromVector(Eigen::Vector3d(0.1, 0, 0)) *
                                   RotationFromVector(Eigen::Vector3d(0, -0.1, 0)) *
                                   RotationFromVector(Eigen::Vector3d(0, 0, 0.1));
  EXPECT_TRUE(result.next.A_P.isApprox(expected, 1e-14));
}

TEST(ForceGuidance, PlanarMaskMovesOnlyXYAndRotationAboutZ) {
  ForceGuidance::Params params;
  params.axes = AxisMask::Planar();
  const ForceGuidance law(params);
  const auto result = law.Step(StartPose(), MakeWrench({40, 40, 40}, {8, 8, 8}));
  EXPECT_NEAR(result.delta_r_P.x(), 0.0375, 1e-15);
  EXPECT_NEAR(result.delta_r_P.y(), 0.0375, 1e-15);
  EXPECT_EQ(result.delta_r_P.z(), 0.0);
  EXPECT_EQ(result.w_rad.x(), 0.0);
  EXPECT_EQ(result.w_rad.y(), 0.0);
  EXPECT_NEAR(result.w_rad.z(), 0.1, 1e-15);
}

TEST(ForceGuidance, ANonFiniteWrenchHoldsThePoseAndSaysSo) {
  const ForceGuidance law(ForceGuidance::Params{});
  const auto result = law.Step(
      StartPose(), MakeWrench({std::numeric_limits<double>::quiet_NaN(), 0, 0}, {0, 0, 0}));
  EXPECT_EQ(result.status, ForceGuidance::Status::kNonFiniteInput);
  EXPECT_TRUE(result.next.r_P.isApprox(StartPose().r_P, 0.0));
}

TEST(ForceGuidance, ValidateNamesTheOffendingField) {
  ForceGuidance::Params params;
  params.F_max_N = 0.0;
  EXPECT_THAT([&] { ForceGuidance law(params); }, ThrowsMessage<InputError>(HasSubstr("F_max_N")));
  params = ForceGuidance::Params{};
  params.f_c_hz = -4.0;
  EXPECT_THAT([&] { params.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("f_c_hz must be finite and > 0")));
}

}  // namespace
}  // namespace clever::control
