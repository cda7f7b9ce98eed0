#include "clever/calibration/gravity_compensation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "calibration_test_util.h"
#include "clever/calibration/calibration_poses.h"

namespace clever::calibration {
namespace {

using testing::GripperDownHome;
using testing::Payload;
using testing::Rot;

// Sensor pose in P: the wrist 0.6 m ahead and 0.9 m up, gripper pointing down and turned 30 deg
// about P's z.
Transform SensorInPlatform() {
  Transform X_PS;
  X_PS.R = Rot(kPi / 6.0, {0, 0, 1}) * GripperDownHome();
  X_PS.p = {0.6, 0.0, 0.9};
  return X_PS;
}

// The reading the sensor gives when the hand applies F_hand_S at point p_S (about S's origin the
// hand's moment is p x F); the sensor reads minus that (payload_model.h).
Wrench ReadingWithHandPush(const PayloadParams& p, const Eigen::Matrix3d& R_WS,
                           const Eigen::Vector3d& F_hand_S_N, const Eigen::Vector3d& p_S_push_m) {
  Wrench w = PredictReading(p, R_WS);
  w.force_N -= F_hand_S_N;
  w.torque_Nm -= p_S_push_m.cross(F_hand_S_N);
  return w;
}

const Eigen::Vector3d kTcp_S_m(0.0, 0.0, 0.2);  // 20 cm out along the gripper

TEST(UserWrench, APurePlus20NewtonPushAlongPlatformYAtTheTcpGivesPlus20AlongYAndNoMoment) {
  const PayloadParams p = Payload(2.0, {0.01, 0.02, 0.12});
  const Transform X_PS = SensorInPlatform();
  const Eigen::Matrix3d R_WS = Rot(0.4, {0, 0, 1}) * X_PS.R;  // platform yawed 0.4 rad in W
  const Eigen::Vector3d F_hand_S = X_PS.R.transpose() * Eigen::Vector3d(0, 20, 0);
  const Wrench user_P = UserWrench_P_aboutTcp(
      p, R_WS, ReadingWithHandPush(p, R_WS, F_hand_S, kTcp_S_m), X_PS, kTcp_S_m);
  EXPECT_TRUE(user_P.force_N.isApprox(Eigen::Vector3d(0, 20, 0), 1e-12));
  EXPECT_NEAR(user_P.torque_Nm.norm(), 0.0, 1e-12);
}

TEST(UserWrench, APushOneDecimetreAheadOfTheTcpGivesPlus2NewtonMetresAboutPlatformZ) {
  // The hand pushes +20 N along y_P at 0.1 m along x_P from the TCP: M_tcp = (0.1, 0, 0) x (0, 20,
  // 0) = (0, 0, 2).
  const PayloadParams p = Payload(2.0, {0.01, 0.02, 0.12});
  const Transform X_PS = SensorInPlatform();
  const Eigen::Matrix3d R_WS = X_PS.R;
  const Eigen::Vector3d F_hand_S = X_PS.R.transpose() * Eigen::Vector3d(0, 20, 0);
  const Eigen::Vector3d p_S_push = kTcp_S_m + X_PS.R.transpose() * Eigen::Vector3d(0.1, 0, 0);
  const Wrench user_P = UserWrench_P_aboutTcp(
      p, R_WS, ReadingWithHandPush(p, R_WS, F_hand_S, p_S_push), X_PS, kTcp_S_m);
  EXPECT_TRUE(user_P.force_N.isApprox(Eigen::Vector3d(0, 20, 0), 1e-12));
  EXPECT_TRUE(user_P.torque_Nm.isApprox(Eigen::Vector3d(0, 0, 2), 1e-12));
}

TEST(UserWrench,
     ACalibratedPayloadLeavesUnder1NewtonAnd0Point1NewtonMetreAtRandomWristOrientations) {
  // Calibrate from the default poses (200 raw readings averaged per pose), then compensate at 500
  // random orientations with no contact. Each compensated reading is the mean of 100 raw readings
  // (the controllers' filter, PAPER_NOTES 4.1: at f_c = 4 Hz a 1 kHz sensor gives 250 per period):
  // noise 0.5 / sqrt(100) = 0.05 N and 0.002 N m per component. That noise dominates the spec's
  // bounds (1 N, 0.1 N m); the calibration's own error (the same comparison on noise-free readings)
  // is checked separately at about 10x its measured value.
  double worst_F_N = 0.0, worst_M_Nm = 0.0, worst_cal_F_N = 0.0, worst_cal_M_Nm = 0.0;
  for (double mass_kg : {0.9, 5.0, 10.0}) {
    Rng rng(21, "compensation");
    const PayloadParams truth = Payload(mass_kg, {0.03, -0.04, 0.15});
    const auto cal = CalibratePayload(testing::AveragedSamples(
        truth, DefaultCalibrationOrientations(GripperDownHome()), 200, 0.5, 0.02, rng));
    const Transform X_PS = SensorInPlatform();
    for (int i = 0; i < 500; ++i) {
      const Eigen::Quaterniond q(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1),
                                 rng.Normal(0, 1));
      const Eigen::Matrix3d R_WS = q.normalized().toRotationMatrix();
      Wrench reading;
      for (int k = 0; k < 100; ++k) {
        const Wrench raw = testing::NoisyReading(truth, R_WS, 0.5, 0.02, rng);
        reading.force_N += raw.force_N / 100.0;
        reading.torque_Nm += raw.torque_Nm / 100.0;
      }
      const Wrench user_P = UserWrench_P_aboutTcp(cal.estimate, R_WS, reading, X_PS, kTcp_S_m);
      worst_F_N = std::max(worst_F_N, user_P.force_N.norm());
      worst_M_Nm = std::max(worst_M_Nm, user_P.torque_Nm.norm());
      const Wrench cal_P =
          UserWrench_P_aboutTcp(cal.estimate, R_WS, PredictReading(truth, R_WS), X_PS, kTcp_S_m);
      worst_cal_F_N = std::max(worst_cal_F_N, cal_P.force_N.norm());
      worst_cal_M_Nm = std::max(worst_cal_M_Nm, cal_P.torque_Nm.norm());
    }
  }
  std::printf(
      "compensated user wrench with no contact, 0.9-10 kg, 1500 orientations: worst |F| %.3f N, "
      "worst |M_tcp| %.4f N m (calibration error alone: %.3f N, %.4f N m)\n",
      worst_F_N, worst_M_Nm, worst_cal_F_N, worst_cal_M_Nm);
  EXPECT_LE(worst_F_N, 1.0);
  EXPECT_LE(worst_M_Nm, 0.1);
  // Measured 0.012 N and 0.0027 N m; tolerances about 10x that.
  EXPECT_LE(worst_cal_F_N, 0.12);
  EXPECT_LE(worst_cal_M_Nm, 0.03);
}

}  // namespace
}  // namespace clever::calibration
