#include "clever/control/platform_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(PlatformController, DecouplingMatrixTimesItsInverseIsTheIdentity) {
  Rng rng(11, "phi_inverse");
  for (int i = 0; i < 500; ++i) {
    const double phi = rng.Uniform(-kPi, kPi);
    Eigen::Vector2d r_pref(rng.Uniform(0.05, 1.5), rng.Uniform(-1.0, 1.0));
    if (i % 2) r_pref.x() = -r_pref.x();
    const Eigen::Matrix2d product = PlatformController::DecouplingMatrix(phi, r_pref) *
                                    PlatformController::InverseDecouplingMatrix(phi, r_pref);
    EXPECT_TRUE(product.isApprox(Eigen::Matrix2d::Identity(), 1e-12))
        << "phi = " << phi << " r_pref = " << r_pref.transpose();
    EXPECT_NEAR(PlatformController::DecouplingMatrix(phi, r_pref).determinant(), r_pref.x(), 1e-12);
  }
}

TEST(PlatformController, DecouplingMatrixIsTheVelocityOfThePreferredPoint) {
  // Finite difference of equation 12 along the unicycle motion (v_lin, v_rot) over 1e-6 s.
  const Pose2 p{0.3, -0.2, 0.7};
  const Eigen::Vector2d r_pref(0.6, 0.2), u(0.2, -0.4);
  const double dt = 1e-6;
  const Pose2 p_next{p.x_m + u.x() * std::cos(p.phi_rad) * dt,
                     p.y_m + u.x() * std::sin(p.phi_rad) * dt, p.phi_rad + u.y() * dt};
  const Eigen::Vector2d velocity = (PlatformController::PreferredPointInWorld(p_next, r_pref) -
                                    PlatformController::PreferredPointInWorld(p, r_pref)) /
                                   dt;
  EXPECT_TRUE(velocity.isApprox(PlatformController::DecouplingMatrix(p.phi_rad, r_pref) * u, 1e-5));
}

TEST(PlatformController, ValidateRejectsAPreferredPointOnTheWheelAxis) {
  PlatformController::Params params;
  params.r_pref_P = Eigen::Vector2d(0.01, 0.3);
  EXPECT_THAT([&] { PlatformController c(params); },
              ThrowsMessage<InputError>(HasSubstr("preferred point lies on the wheel axis")));
  params = PlatformController::Params{};
  params.v_rot_max_radps = 0.0;
  EXPECT_THAT([&] { params.Validate(); }, ThrowsMessage<InputError>(HasSubstr("v_rot_max_radps")));
}

TEST(PlatformController, AnOffsetOntoTheWheelAxisReturnsAStatusNotAnException) {
  const PlatformController controller(PlatformController::Params{});
  PlatformController::Input in;
  in.delta_r_pref_P = Eigen::Vector2d(-0.58, 0.0);  // 0.6 - 0.58 = 0.02 m < 0.05 m
  const auto result = controller.Step(in);
  EXPECT_EQ(result.status, PlatformController::Status::kPreferredPointOnWheelAxis);
  EXPECT_EQ(result.v_lin_mps, 0.0);
  EXPECT_EQ(result.v_rot_radps, 0.0);
}

TEST(PlatformController, AForwardErrorDrivesStraightAndASidewaysErrorTurns) {
  // Heading 0, r_pref = (0.6, 0): Φ = diag(1, 0.6), so Φ^-1 (0.1, 0) = (0.1, 0) and
  // Φ^-1 (0, 0.1) = (0, 0.1 / 0.6) with g_P = 1.
  const PlatformController controller(PlatformController::Params{});
  PlatformController::Input in;
  in.r_tool_W = Eigen::Vector2d(0.7, 0.0);
  auto result = controller.Step(in);
  EXPECT_NEAR(result.v_lin_mps, 0.1, 1e-15);
  EXPECT_NEAR(result.v_rot_radps, 0.0, 1e-15);
  EXPECT_FALSE(result.saturated);
  in.r_tool_W = Eigen::Vector2d(0.6, 0.1);
  result = controller.Step(in);
  EXPECT_NEAR(result.v_lin_mps, 0.0, 1e-15);
  EXPECT_NEAR(result.v_rot_radps, 0.1 / 0.6, 1e-15);
}

TEST(PlatformController, TheToolVelocityIsFedForward) {
  // No error, W ṙ = (0.1, 0) at heading 0: v_lin = 0.1, v_rot = 0.
  const PlatformController controller(PlatformController::Params{});
  PlatformController::Input in;
  in.r_tool_W = Eigen::Vector2d(0.6, 0.0);
  in.r_dot_tool_W = Eigen::Vector2d(0.1, 0.0);
  const auto result = controller.Step(in);
  EXPECT_NEAR(result.v_lin_mps, 0.1, 1e-15);
  EXPECT_NEAR(result.v_rot_radps, 0.0, 1e-15);
}

TEST(PlatformController, SaturationScalesBothVelocitiesTogether) {
  // Error (2, 1) at heading 0: unsaturated (2, 1/0.6 = 1.667). Limits 0.3 m/s and 0.6 rad/s give
  // factors 0.15 and 0.36; the smaller one applies to both: (0.3, 0.25).
  const PlatformController controller(PlatformController::Params{});
  PlatformController::Input in;
  in.r_tool_W = Eigen::Vector2d(2.6, 1.0);
  const auto result = controller.Step(in);
  EXPECT_TRUE(result.saturated);
  EXPECT_NEAR(result.v_lin_mps, 0.3, 1e-15);
  EXPECT_NEAR(result.v_rot_radps, 0.25, 1e-15);
}

TEST(PlatformController, TheEquation16OffsetMovesThePreferredPoint) {
  // With Δr_pref = (0, 0.1) the preferred point is at (0.6, 0.1): a tool there needs no motion.
  const PlatformController controller(PlatformController::Params{});
  PlatformController::Input in;
  in.r_tool_W = Eigen::Vector2d(0.6, 0.1);
  in.delta_r_pref_P = Eigen::Vector2d(0.0, 0.1);
  const auto result = controller.Step(in);
  EXPECT_NEAR(result.v_lin_mps, 0.0, 1e-15);
  EXPECT_NEAR(result.v_rot_radps, 0.0, 1e-15);
}

struct Start {
  const char* name;
  Pose2 p_W;
};

TEST(PlatformController, ClosedLoopBringsThePreferredPointToAFixedToolFromManyStarts) {
  // Unicycle kinematics at 1 kHz, controller at 4 Hz (every 250 ticks, commands held in between).
  const PlatformController::Params params;
  const PlatformController controller(params);
  const Eigen::Vector2d r_tool_W(1.0, 0.5);
  const std::vector<Start> starts = {
      {"behind", {-1.0, 0.5, 0.0}},        {"ahead, must reverse", {1.5, 0.5, 0.0}},
      {"sideways left", {0.4, -0.8, 0.0}}, {"sideways right", {0.4, 1.8, 0.0}},
      {"facing away", {1.0, 0.5, kPi}},    {"sideways, facing along y", {1.0, -0.1, kPi / 2}},
  };
  for (const Start& start : starts) {
    Pose2 p = start.p_W;
    PlatformController::Result command;
    double max_v_lin = 0.0, max_v_rot = 0.0;
    const int kTicksPerControl = 250, kTicks = 60000;  // 60 s
    for (int tick = 0; tick < kTicks; ++tick) {
      if (tick % kTicksPerControl == 0) {
        PlatformController::Input in;
        in.p_W = p;
        in.r_tool_W = r_tool_W;
        command = controller.Step(in);
        ASSERT_EQ(command.status, PlatformController::Status::kOk) << start.name;
        max_v_lin = std::max(max_v_lin, std::abs(command.v_lin_mps));
        max_v_rot = std::max(max_v_rot, std::abs(command.v_rot_radps));
      }
      const double dt = 1e-3;
      p.x_m += command.v_lin_mps * std::cos(p.phi_rad) * dt;
      p.y_m += command.v_lin_mps * std::sin(p.phi_rad) * dt;
      p.phi_rad += command.v_rot_radps * dt;
    }
    const double error_m =
        (PlatformController::PreferredPointInWorld(p, params.r_pref_P) - r_tool_W).norm();
    // The unsaturated loop contracts the error by about e^-0.25 per period; after 60 s it is far
    // below the 1 mm asked here.
    EXPECT_LT(error_m, 1e-3) << start.name;
    EXPECT_LE(max_v_lin, params.v_lin_max_mps) << start.name;
    EXPECT_LE(max_v_rot, params.v_rot_max_radps) << start.name;
  }
}

}  // namespace
}  // namespace clever::control
