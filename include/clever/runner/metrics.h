#pragma once
/// Summary metrics of a run, accumulated during the loop. Every metric is documented in
/// scenarios/README.md.
#include <map>
#include <string>
#include <vector>

#include "clever/runner/mobile_manipulator.h"
#include "clever/runner/posture_metrics.h"
#include "clever/sensors/arm_bridge.h"

namespace clever::runner {

class MetricsAccumulator {
 public:
  MetricsAccumulator(const scenario::Scenario& s, const sim::CleverSim& sim,
                     const Pose2& base_start_W);
  void OnArmCommand(const sensors::ArmCommandResult& r);
  void OnPlatformCommand(const ControlOutput& out, bool limited);
  /// At a control tick, with the controllers' (or the skill's) output of this tick; the TCP as
  /// measured at the tick.
  void OnControlTick(const sim::CleverSim& sim, const ControlOutput& out);
  void OnStep(const sim::CleverSim& sim, const Pose2& odometry_W, bool ft_saturated,
              const Wrench& hand_W);
  /// Every physics tick, what the operator applied in the step the new F/T reading holds (P,
  /// about the TCP, as the user_* columns).
  void OnOperatorWrench(const Wrench& applied_P);
  /// At a control tick whose user wrench the controllers estimated: its error against what was
  /// applied, the mean since the last control tick (`period_mean`) or the last reading's.
  void OnUserEstimate(const Wrench& user_P, bool period_mean);
  /// At the end of a control period the TCP should be where the last control tick's goal put it.
  /// Measured as the controllers see it (odometry and arm kinematics) and against ground truth
  /// (adds odometry drift).
  void OnControlPeriodEnd(const sim::CleverSim& sim, const Pose2& odometry_W,
                          const ControlOutput& out);
  std::map<std::string, double> Finish(const sim::CleverSim& sim, const Pose2& odometry_W,
                                       const MobileManipulator& controller);
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void OnArmPosture(const sim::CleverSim& sim);
  void OnArmTorques(const sim::CleverSim& sim);

  Pose2 base_start_W_;
  double base_start_cos_ = 1.0;  ///< cos and sin of its heading (OnStep's forward distance)
  double base_start_sin_ = 0.0;
  Eigen::Vector3d tcp_start_W_;
  double tcp_start_yaw_rad_ = 0.0;
  Eigen::Vector3d tcp_prev_W_;
  double tcp_path_m_ = 0, base_path_m_ = 0;
  double tcp_guided_path_m_ = 0;  ///< while the controllers guide (guidance or shunting mode)
  bool guided_ = false;           ///< the last control tick's mode was guidance or shunting
  Eigen::Vector2d base_prev_W_;
  double max_op_force_N_ = 0, max_op_torque_Nm_ = 0;
  double max_user_force_N_ = 0, max_user_torque_Nm_ = 0;
  double max_abs_v_lin_ = 0, max_abs_v_rot_ = 0;
  double max_odometry_error_m_ = 0;
  double max_abs_forward_m_ = 0, max_abs_yaw_change_rad_ = 0;
  double max_tcp_goal_error_m_ = 0, max_tcp_goal_error_true_m_ = 0;
  double min_limit_margin_rad_ = 1e9;
  // Arm posture: every physics step (from the start), and the tool height at control ticks in
  // guidance or shunting mode.
  double joint_limit_min_margin_rad_ = 1e9;
  SignChangeCounter elbow_sign_changes_;
  MaxDeviationFromFirst tool_height_W_;
  long ik_step_limited_ticks_ = 0, ik_clamped_ticks_ = 0, platform_singular_ticks_ = 0;
  double max_abs_pref_offset_m_ = 0;
  double max_abs_kappa_ = 0;
  long arm_position_clamps_ = 0, arm_velocity_clamps_ = 0, arm_refusals_ = 0, platform_limited_ = 0;
  long ft_saturated_steps_ = 0;
  // Arm torques: the largest |demand| / rated torque, its joint (0-based, -1: none yet), the
  // physics steps in which a joint's demand exceeded its rating, and the first of them.
  double arm_torque_max_ratio_ = 0.0;
  int arm_torque_max_ratio_joint_ = -1;
  long arm_torque_saturated_ticks_ = 0;
  long arm_collision_steps_ = 0;
  int first_saturated_joint_ = -1;
  double first_saturated_t_s_ = 0.0, first_saturated_demand_Nm_ = 0.0;
  std::vector<std::string> warnings_;
  // The user wrench estimate against what the operator applied.
  Wrench applied_sum_P_, applied_last_P_;
  long applied_count_ = 0;
  std::vector<double> user_force_errors_N_, user_torque_errors_Nm_;
};

}  // namespace clever::runner
