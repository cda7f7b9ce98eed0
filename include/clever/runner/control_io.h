#pragma once
/// What the controllers and skills read and write at a control tick: readings in, commands out.
#include <Eigen/Core>
#include <cstdint>

#include "clever/core/types.h"
#include "clever/runner/control_mode.h"

namespace clever::runner {

using ArmVector = Eigen::Matrix<double, 7, 1>;  ///< the arm's seven joints, j1 first

struct ControlInput {
  std::int64_t tick = 0;
  double t_s = 0.0;
  Pose2 p_W;                                  ///< odometry
  Wrench ft_S;                                ///< the sensor model's reading
  ArmVector q = ArmVector::Zero();            ///< joint encoders
  ArmVector q_goal_prev = ArmVector::Zero();  ///< the arm bridge's current goal
  double gripper_opening_m = 0.0;             ///< the jaws' encoder, per finger
};

struct ControlOutput {
  ArmVector q_goal = ArmVector::Zero();
  double v_lin_mps = 0.0;
  double v_rot_radps = 0.0;
  Eigen::Vector3d tcp_goal_W = Eigen::Vector3d::Zero();
  Eigen::Vector2d pref_W = Eigen::Vector2d::Zero();
  Wrench user_P;  ///< estimated user wrench, in P, about the TCP
  double kappa = 0.0;
  double pref_offset_y_m = 0.0;  ///< the virtual preferred point's sideways offset (equation 16)
  Mode mode = Mode::kHold;       ///< what drives the arm this period (a skill writes its own value)
  /// A skill's jaw command this period (per-finger opening, m); < 0: none.
  double gripper_command_m = -1.0;
  /// The hand-over's supported fraction of this period (the `support` column; 0 without one).
  double support = 0.0;
  bool ik_clamped = false;  ///< the TCP goal was out of reach and was clamped to the reachable
  bool ik_step_limited =
      false;  ///< the joint speed limit kept the arm from reaching the goal this period
  bool platform_singular = false;
  // What else the control laws reported this period (each counted as a *_periods metric).
  bool law_input_rejected = false;  ///< guidance, admittance or compensation got a non-finite input
  bool admittance_saturated = false;  ///< the admittance law hit a velocity or step limit
  bool odometry_jump = false;         ///< compensation saw the platform move more than plausible
  bool pref_offset_clamped = false;   ///< the virtual preferred point's offset hit its limit
  bool platform_saturated = false;    ///< the platform command was scaled down to its limits
};

}  // namespace clever::runner
