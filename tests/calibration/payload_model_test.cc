#include "clever/calibration/payload_model.h"

#include <gtest/gtest.h>

#include "calibration_test_util.h"

namespace clever::calibration {
namespace {

using testing::Rot;

TEST(PayloadModel, GravityPointsAlongMinusZInASensorFrameAlignedWithTheWorld) {
  EXPECT_TRUE(GravityAcceleration_W().isApprox(Eigen::Vector3d(0, 0, -9.81)));
  EXPECT_TRUE(GravityDirection_S(Eigen::Matrix3d::Identity()).isApprox(Eigen::Vector3d(0, 0, -1)));
  // Gripper pointing down (S's z along -z_W): gravity in S is +z_S.
  EXPECT_TRUE(GravityDirection_S(testing::GripperDownHome()).isApprox(Eigen::Vector3d(0, 0, 1)));
}

TEST(PayloadModel, AGripperOf900GramsReadsPlus8Point8NewtonsAlongZWhenTheSiteZPointsUp) {
  // MUJOCO_NOTES: the arm holds the gripper up, f_S = -m g_S = -(0.9)(0, 0, -9.81) = (0, 0, +8.829)
  // N.
  const PayloadParams p = testing::Payload(0.9, Eigen::Vector3d::Zero(), SensorBias{});
  const Wrench w = PredictReading(p, Eigen::Matrix3d::Identity());
  EXPECT_NEAR(w.force_N.z(), 8.829, 1e-12);
  EXPECT_NEAR(w.force_N.head<2>().norm(), 0.0, 1e-12);
}

TEST(PayloadModel, ACentreOfGravityAlongPlusXReadsANegativeTorqueAboutY) {
  // Gravity's torque about S is c x (m g_S) = (0.1, 0, 0) x (0, 0, -8.829) = (0, +0.8829, 0) N m;
  // the arm holds it with the opposite torque, so the reading is (0, -0.8829, 0) N m.
  const PayloadParams p = testing::Payload(0.9, {0.1, 0.0, 0.0}, SensorBias{});
  const Wrench w = PredictReading(p, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(w.torque_Nm.isApprox(Eigen::Vector3d(0, -0.8829, 0), 1e-12));
}

TEST(PayloadModel, PredictedReadingAddsTheBias) {
  const PayloadParams p = testing::Payload(2.0, {0.01, -0.02, 0.1});
  const Eigen::Matrix3d R_WS = Rot(0.7, {1, 2, 3});
  const Wrench with_bias = PredictReading(p, R_WS);
  const Wrench payload = PayloadWrench_S(p, R_WS);
  EXPECT_TRUE((with_bias.force_N - payload.force_N).isApprox(p.f_bias_N, 1e-12));
  EXPECT_TRUE((with_bias.torque_Nm - payload.torque_Nm).isApprox(p.t_bias_Nm, 1e-12));
}

TEST(PayloadModel, AHandPushingPlus20NewtonsAlongYIsSeenAsMinus20InTheExternalWrench) {
  // MUJOCO_NOTES: the sensor reads the arm's wrench on the gripper, so the hand's +20 N y reads -20
  // N y.
  const PayloadParams p = testing::Payload(0.9, {0.0, 0.0, 0.08});
  Wrench reading = PredictReading(p, Eigen::Matrix3d::Identity());
  reading.force_N.y() -= 20.0;
  const Wrench ext = ExternalWrench_S(p, Eigen::Matrix3d::Identity(), reading);
  EXPECT_TRUE(ext.force_N.isApprox(Eigen::Vector3d(0, -20, 0), 1e-12));
  EXPECT_NEAR(ext.torque_Nm.norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace clever::calibration
