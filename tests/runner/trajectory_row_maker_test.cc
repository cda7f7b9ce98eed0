#include "clever/runner/trajectory_row_maker.h"

#include <gtest/gtest.h>

namespace clever::runner {
namespace {

TEST(MakeTrajectoryRow, PutsEachQuantityInItsNamedColumn) {
  ControlOutput c;
  c.tcp_goal_W = Eigen::Vector3d(1, 2, 3);
  c.pref_W = Eigen::Vector2d(4, 5);
  c.user_P.force_N = Eigen::Vector3d(6, 7, 8);
  c.user_P.torque_Nm = Eigen::Vector3d(9, 10, 11);
  c.v_lin_mps = 0.25;
  c.v_rot_radps = -0.5;
  c.kappa = 0.75;
  c.mode = Mode::kShunting;
  RowInputs in;
  in.t_s = 1.5;
  in.odometry_W = Pose2{0.1, 0.2, 0.3};
  in.base_true_W = Pose2{0.4, 0.5, 0.6};
  // A TCP turned 90 degrees about z: yaw pi/2.
  in.X_WTcp.R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  in.X_WTcp.p = Eigen::Vector3d(0.7, 0.8, 0.9);
  for (int i = 0; i < 7; ++i) {
    in.q_rad[i] = 0.1 * (i + 1);
    in.q_goal_rad[i] = -0.1 * (i + 1);
  }
  in.ft_S.force_N = Eigen::Vector3d(12, 13, 14);
  in.ft_S.torque_Nm = Eigen::Vector3d(15, 16, 17);
  in.operator_P.force_N = Eigen::Vector3d(18, 19, 20);
  in.operator_P.torque_Nm = Eigen::Vector3d(21, 22, 23);
  in.control = &c;
  in.gripper_width_m = 0.06;
  in.tone_hz = 440;

  TrajectoryRow row;
  MakeTrajectoryRow(in, row);
  auto at = [&row](const char* name) { return row.Get(Column(name)); };
  EXPECT_EQ(at("t"), 1.5);
  EXPECT_EQ(at("base_x"), 0.1);
  EXPECT_EQ(at("base_yaw"), 0.3);
  EXPECT_EQ(at("base_true_y"), 0.5);
  EXPECT_EQ(at("tcp_z"), 0.9);
  EXPECT_DOUBLE_EQ(at("tcp_yaw"), M_PI / 2);
  EXPECT_EQ(at("tcp_goal_y"), 2);
  EXPECT_EQ(at("pref_y"), 5);
  EXPECT_EQ(at("q3"), 0.1 * 3);
  EXPECT_EQ(at("q7_goal"), -0.1 * 7);
  EXPECT_EQ(at("ft_fz"), 14);
  EXPECT_EQ(at("ft_tx"), 15);
  EXPECT_EQ(at("user_fy"), 7);
  EXPECT_EQ(at("user_mz"), 11);
  EXPECT_EQ(at("op_fx"), 18);
  EXPECT_EQ(at("op_my"), 22);
  EXPECT_EQ(at("v_lin"), 0.25);
  EXPECT_EQ(at("v_rot"), -0.5);
  EXPECT_EQ(at("kappa"), 0.75);
  EXPECT_EQ(at("gripper_width"), 0.06);
  EXPECT_EQ(at("tone_hz"), 440);
  EXPECT_EQ(at("mode"), 2);  // the documented CSV value of shunting
}

TEST(MakeTrajectoryRow, OverwritesEveryColumnOfARowUsedBefore) {
  ControlOutput c;
  RowInputs in;
  in.control = &c;
  TrajectoryRow row;
  for (std::size_t i = 0; i < TrajectoryColumns().size(); ++i) row.Set(static_cast<int>(i), 99.0);
  MakeTrajectoryRow(in, row);
  for (std::size_t i = 0; i < TrajectoryColumns().size(); ++i)
    EXPECT_NE(row.values()[i], 99.0) << TrajectoryColumns()[i];
}

TEST(ModeColumnValue, KeepsTheDocumentedNumbers) {
  EXPECT_EQ(ModeColumnValue(Mode::kHold), 0.0);
  EXPECT_EQ(ModeColumnValue(Mode::kGuidance), 1.0);
  EXPECT_EQ(ModeColumnValue(Mode::kShunting), 2.0);
}

}  // namespace
}  // namespace clever::runner
