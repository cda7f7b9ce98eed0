#include "clever/control/platform_compensation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clever/control/rotations.h"
#include "clever/core/error.h"
#include "clever/core/rng.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Eigen::Vector2d ComposedNewPosition(const Eigen::Vector2d& r_P, const Pose2& p_prev_W,
                                    const Pose2& p_now_W) {
  // X_WP(t)^-1 * X_WP(t - 1/f_c) * r: where the unchanged W point lies in the new platform frame.
  const Eigen::Vector3d r3(r_P.x(), r_P.y(), 0.0);
  const Eigen::Vector3d moved =
      PlatformTransform(p_now_W).inverse() * (PlatformTransform(p_prev_W) * r3);
  return moved.head<2>();
}

TEST(PlatformCompensation, AStillPlatformNeedsNoOffset) {
  const PlatformCompensation comp(PlatformCompensation::Params{});
  const Pose2 p{1.0, 2.0, 0.3};
  const auto result = comp.Step({0.6, 0.1}, p, p);
  EXPECT_EQ(result.status, PlatformCompensation::Status::kOk);
  EXPECT_NEAR(result.delta_r_P.norm(), 0.0, 1e-15);
  EXPECT_EQ(result.delta_w_z_rad, 0.0);
}

TEST(PlatformCompensation, DrivingForwardPullsTheToolBackInP) {
  // Heading 0, forward 0.1 m: equation 6 leaves (-p_x + p_x_prev) cos 0 = -0.1.
  const PlatformCompensation comp(PlatformCompensation::Params{});
  const auto result = comp.Step({0.6, 0.1}, Pose2{0, 0, 0}, Pose2{0.1, 0, 0});
  EXPECT_NEAR(result.delta_r_P.x(), -0.1, 1e-15);
  EXPECT_NEAR(result.delta_r_P.y(), 0.0, 1e-15);
}

TEST(PlatformCompensation, TurningOnTheSpotSwingsTheToolTheOtherWay) {
  // TCP at (1, 0), platform turns by +0.1 rad about its origin: the new position is R(-0.1) (1, 0),
  // so Δr = (cos 0.1 - 1, -sin 0.1), and equation 8 gives Δw_z = +0.1.
  const PlatformCompensation comp(PlatformCompensation::Params{});
  const auto result = comp.Step({1.0, 0.0}, Pose2{0, 0, 0}, Pose2{0, 0, 0.1});
  EXPECT_NEAR(result.delta_r_P.x(), std::cos(0.1) - 1.0, 1e-15);
  EXPECT_NEAR(result.delta_r_P.y(), -std::sin(0.1), 1e-15);
  EXPECT_NEAR(result.delta_w_z_rad, 0.1, 1e-15);
}

TEST(PlatformCompensation, ClosedFormsMatchComposingTheTransformsForRandomPoses) {
  Rng rng(20240611, "platform_compensation");
  const PlatformCompensation comp(PlatformCompensation::Params{});
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d r_P(rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 1.5));
    const Pose2 p_prev_W{rng.Uniform(-10, 10), rng.Uniform(-10, 10), rng.Uniform(-kPi, kPi)};
    const Pose2 p_now_W{p_prev_W.x_m + rng.Uniform(-0.3, 0.3),
                        p_prev_W.y_m + rng.Uniform(-0.3, 0.3),
                        p_prev_W.phi_rad + rng.Uniform(-0.5, 0.5)};
    const auto result = comp.Step(r_P, p_prev_W, p_now_W);
    const Eigen::Vector2d expected = ComposedNewPosition(r_P, p_prev_W, p_now_W);
    // Both sides are a few flops on values of order 10: the measured residual is ~1e-14 at most.
    EXPECT_NEAR((r_P + result.delta_r_P - expected).norm(), 0.0, 1e-12)
        << "i = " << i << " r_P = " << r_P.transpose() << " p_prev = (" << p_prev_W.x_m << ", "
        << p_prev_W.y_m << ", " << p_prev_W.phi_rad << ") p_now = (" << p_now_W.x_m << ", "
        << p_now_W.y_m << ", " << p_now_W.phi_rad << ")";
    EXPECT_NEAR(result.delta_w_z_rad, WrapAngle(p_now_W.phi_rad - p_prev_W.phi_rad), 1e-15);
  }
}

TEST(PlatformCompensation, ApplyKeepsTheTcpPoseConstantInTheWorld) {
  Rng rng(7, "platform_compensation_apply");
  const PlatformCompensation comp(PlatformCompensation::Params{});
  for (int i = 0; i < 200; ++i) {
    TcpPose tcp;
    tcp.r_P = Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0.2, 1.2));
    tcp.A_P = RotationXYZ(rng.Uniform(-kPi, kPi), rng.Uniform(-1, 1), rng.Uniform(-kPi, kPi));
    const Pose2 p_prev_W{rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-kPi, kPi)};
    const Pose2 p_now_W{p_prev_W.x_m + 0.1, p_prev_W.y_m - 0.05,
                        p_prev_W.phi_rad + rng.Uniform(-0.3, 0.3)};
    const TcpPose moved =
        PlatformCompensation::Apply(comp.Step(tcp.r_P.head<2>(), p_prev_W, p_now_W), tcp);
    const Transform X_WP_prev = PlatformTransform(p_prev_W), X_WP_now = PlatformTransform(p_now_W);
    EXPECT_NEAR((X_WP_now * moved.r_P - X_WP_prev * tcp.r_P).norm(), 0.0, 1e-12) << "i = " << i;
    EXPECT_TRUE((X_WP_now.R * moved.A_P).isApprox(X_WP_prev.R * tcp.A_P, 1e-12)) << "i = " << i;
  }
}

TEST(PlatformCompensation, AnOdometryJumpIsFlagged) {
  const PlatformCompensation comp(PlatformCompensation::Params{});
  EXPECT_EQ(comp.Step({0.6, 0}, Pose2{0, 0, 0}, Pose2{2.0, 0, 0}).status,
            PlatformCompensation::Status::kOdometryJump);
  EXPECT_EQ(comp.Step({0.6, 0}, Pose2{0, 0, 0}, Pose2{0, 0, 2.0}).status,
            PlatformCompensation::Status::kOdometryJump);
}

TEST(PlatformCompensation, ValidateNamesTheOffendingField) {
  PlatformCompensation::Params params;
  params.max_rotation_rad = 0.0;
  EXPECT_THAT([&] { params.Validate(); }, ThrowsMessage<InputError>(HasSubstr("max_rotation_rad")));
}

}  // namespace
}  // namespace clever::control
