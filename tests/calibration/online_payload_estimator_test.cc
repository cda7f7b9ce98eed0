#include "clever/calibration/online_payload_estimator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "calibration_test_util.h"
#include "clever/core/error.h"

namespace clever::calibration {
namespace {

using testing::GripperDownHome;
using testing::Payload;
using testing::Rot;

constexpr double kDt_s = 0.01;  // 100 Hz readings

// A slow wrist sweep: two tilts of up to 0.6 rad about S's x and y at 0.5 and 0.37 rad/s phase
// rates (peak angular speed about 0.6 * 0.5 + 0.6 * 0.37 = 0.52 rad/s at worst, mostly below 0.4
// rad/s).
Eigen::Matrix3d SweepOrientation(double t_s) {
  return GripperDownHome() * Rot(0.6 * std::sin(0.5 * t_s), {1, 0, 0}) *
         Rot(0.6 * std::sin(0.37 * t_s + 1.0), {0, 1, 0});
}

Eigen::Vector3d AngularVelocity_S(double t_s) {
  const Eigen::AngleAxisd step(SweepOrientation(t_s).transpose() * SweepOrientation(t_s + kDt_s));
  return step.axis() * step.angle() / kDt_s;
}

OnlinePayloadSample SweepSample(const PayloadParams& truth, double t_s, Rng& rng,
                                const Eigen::Vector3d& hand_force_S_N = Eigen::Vector3d::Zero()) {
  OnlinePayloadSample s;
  s.R_WS = SweepOrientation(t_s);
  s.reading_S = testing::NoisyReading(truth, s.R_WS, 0.5, 0.02, rng);
  s.reading_S.force_N -=
      hand_force_S_N;  // the sensor reads minus the hand's force (payload_model.h)
  s.w_WS_radps = AngularVelocity_S(t_s);
  s.wdot_WS_radps2 = (AngularVelocity_S(t_s + kDt_s) - s.w_WS_radps) / kDt_s;
  return s;
}

OnlinePayloadEstimator::Params SlowParams() {
  OnlinePayloadEstimator::Params p;
  p.max_angular_speed_radps = 0.6;  // the sweep peaks near 0.52 rad/s
  return p;
}

// Runs the sweep from t0 for n samples with no contact; returns how many were accepted.
int RunSweep(OnlinePayloadEstimator& est, const PayloadParams& truth, double t0_s, int n,
             Rng& rng) {
  int accepted = 0;
  for (int k = 0; k < n; ++k)
    accepted += est.Update(SweepSample(truth, t0_s + k * kDt_s, rng), false).updated;
  return accepted;
}

TEST(OnlinePayloadEstimator, ConvergesFromAWrongStartWhileTheWristSweepsSlowly) {
  Rng rng(3, "online_noise");
  const PayloadParams truth = Payload(3.5, {0.03, -0.02, 0.14});
  const PayloadParams start =
      Payload(2.0, {0.0, 0.0, 0.10});  // 1.5 kg and 5 cm off; bias already known
  OnlinePayloadEstimator est(SlowParams(), start);
  const int accepted = RunSweep(est, truth, 0.0, 6000, rng);
  const PayloadParams e = est.Estimate();
  const double mass_err_kg = std::abs(e.mass_kg - truth.mass_kg);
  const double cog_err_m = (e.com_S_m - truth.com_S_m).norm();
  std::printf(
      "online RLS after 60 s at 100 Hz: %d/6000 accepted, mass error %.2f g, CoG error %.3f mm\n",
      accepted, mass_err_kg * 1e3, cog_err_m * 1e3);
  EXPECT_EQ(accepted, 6000);  // the wide gate of a large covariance lets the wrong start converge
  EXPECT_LE(mass_err_kg, std::max(0.01 * truth.mass_kg, 0.020));
  EXPECT_LE(cog_err_m, 0.003);
}

TEST(OnlinePayloadEstimator, HoldsStillWhileContactIsScriptedOrDetected) {
  Rng rng(4, "online_noise");
  const PayloadParams truth = Payload(3.5, {0.03, -0.02, 0.14});
  OnlinePayloadEstimator est(SlowParams(), Payload(3.0, {0.0, 0.0, 0.12}));
  RunSweep(est, truth, 0.0, 4000, rng);
  const Eigen::Vector4d before = est.state().theta_kg_kgm;

  // Scripted contact: a hand pushes 15 N along S's y for 3 s; the caller says contact is possible.
  for (int k = 0; k < 300; ++k) {
    const auto r = est.Update(SweepSample(truth, 40.0 + k * kDt_s, rng, {0, 15, 0}), true);
    ASSERT_FALSE(r.updated);
    EXPECT_EQ(r.status, OnlineUpdateStatus::kSkippedContactPossible);
  }
  EXPECT_EQ(est.state().theta_kg_kgm, before);

  // Unscripted contact of 10 N: the residual (about 10 N) exceeds the 3 N threshold plus the now
  // small uncertainty term, so it is detected and ignored.
  for (int k = 0; k < 300; ++k) {
    const auto r = est.Update(SweepSample(truth, 43.0 + k * kDt_s, rng, {10, 0, 0}), false);
    ASSERT_TRUE(r.contact_detected)
        << "sample " << k << ", residual " << r.force_residual_S_N.norm() << " N";
    EXPECT_FALSE(r.updated);
    EXPECT_STREQ(ToString(r.status), "contact detected");
  }
  EXPECT_EQ(est.state().theta_kg_kgm, before);
  EXPECT_EQ(est.state().refused, 600);
}

TEST(OnlinePayloadEstimator, RefusesAndReportsMotionTooFastForTheEstimate) {
  Rng rng(5, "online_noise");
  const PayloadParams truth = Payload(2.0, {0.0, 0.0, 0.1});
  OnlinePayloadEstimator est({}, truth);
  OnlinePayloadSample s = SweepSample(truth, 0.0, rng);
  s.w_WS_radps = {0.0, 1.0, 0.0};  // 1 rad/s > 0.5 rad/s
  const auto fast = est.Update(s, false);
  EXPECT_TRUE(fast.motion_too_fast);
  EXPECT_FALSE(fast.updated);
  EXPECT_STREQ(ToString(fast.status), "motion too fast for the estimate");
  s.w_WS_radps.setZero();
  s.wdot_WS_radps2 = {2.0, 0.0, 0.0};  // 2 rad/s^2 > 0.5 rad/s^2
  EXPECT_TRUE(est.Update(s, false).motion_too_fast);
  s.wdot_WS_radps2.setZero();
  EXPECT_TRUE(est.Update(s, false).updated);
}

TEST(OnlinePayloadEstimator, AfterAGraspACovarianceResetLetsItFollowTheNewPayload) {
  Rng rng(6, "online_noise");
  const PayloadParams gripper = Payload(0.9, {0.0, 0.0, 0.06});
  OnlinePayloadEstimator est(SlowParams(), gripper);
  RunSweep(est, gripper, 0.0, 3000, rng);
  // Grasp 2 kg at (0, 0.02, 0.16) m: m = 2.9 kg, c = (0, 0.04, 0.054 + 0.32) / 2.9 m.
  const PayloadParams loaded = Payload(2.9, {0.0, 0.04 / 2.9, 0.374 / 2.9});
  // Without a reset the 19.6 N jump looks like contact to the converged estimator.
  EXPECT_TRUE(est.Update(SweepSample(loaded, 30.0, rng), false).contact_detected);
  est.ResetCovariance();
  RunSweep(est, loaded, 30.0, 4000, rng);
  const PayloadParams e = est.Estimate();
  std::printf("after grasp and covariance reset: mass error %.2f g, CoG error %.3f mm\n",
              std::abs(e.mass_kg - loaded.mass_kg) * 1e3,
              (e.com_S_m - loaded.com_S_m).norm() * 1e3);
  EXPECT_LE(std::abs(e.mass_kg - loaded.mass_kg), 0.029);
  EXPECT_LE((e.com_S_m - loaded.com_S_m).norm(), 0.003);
  EXPECT_EQ(e.f_bias_N, gripper.f_bias_N);  // bias stays fixed
}

TEST(OnlinePayloadEstimator, RejectsAForgettingFactorAboveOne) {
  OnlinePayloadEstimator::Params p;
  p.forgetting_factor = 1.2;
  EXPECT_THAT(
      [&] {
        OnlinePayloadEstimator(p, Payload(1.0, {0, 0, 0.1}));
      },
      ::testing::ThrowsMessage<InputError>(
          ::testing::HasSubstr("forgetting_factor must be in (0, 1]")));
}

}  // namespace
}  // namespace clever::calibration
