#include "clever/runner/metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "clever/sim/arm_chain.h"

namespace clever::runner {

MetricsAccumulator::MetricsAccumulator(const scenario::Scenario&, const sim::CleverSim& sim,
                                       const Pose2& base_start_W)
    : base_start_W_(sim.BaseTruePose_W()),
      base_start_cos_(std::cos(base_start_W_.phi_rad)),
      base_start_sin_(std::sin(base_start_W_.phi_rad)),
      tcp_start_W_(sim.X_WTcp().p),
      tcp_start_yaw_rad_(ToolYaw_rad(sim.X_WTcp().R)),
      tcp_prev_W_(tcp_start_W_),
      base_prev_W_(base_start_W.x_m, base_start_W.y_m) {
  base_prev_W_ = Eigen::Vector2d(base_start_W_.x_m, base_start_W_.y_m);
  OnArmPosture(sim);
}

void MetricsAccumulator::OnArmPosture(const sim::CleverSim& sim) {
  const sim::ArmVector q = sim.ArmQ_rad();
  const auto& g = sim.geometry();
  joint_limit_min_margin_rad_ =
      std::min(joint_limit_min_margin_rad_, MinLimitMargin_rad(q, g.q_min_rad, g.q_max_rad));
  elbow_sign_changes_.Add(q[sim::kArmElbowJoint]);
}

void MetricsAccumulator::OnArmCommand(const sensors::ArmCommandResult& r) {
  arm_position_clamps_ += r.position_clamped;
  arm_velocity_clamps_ += r.velocity_clamped;
  arm_refusals_ += r.refused;
}

void MetricsAccumulator::OnPlatformCommand(const ControlOutput& out, bool limited) {
  platform_limited_ += limited;
  max_user_force_N_ = std::max(max_user_force_N_, out.user_P.force_N.norm());
  max_user_torque_Nm_ = std::max(max_user_torque_Nm_, out.user_P.torque_Nm.norm());
  max_abs_kappa_ = std::max(max_abs_kappa_, std::abs(out.kappa));
}

void MetricsAccumulator::OnControlTick(const sim::CleverSim& sim, const ControlOutput& out) {
  guided_ = out.mode == Mode::kGuidance || out.mode == Mode::kShunting;
  if (guided_) tool_height_W_.Add(sim.X_WTcp().p.z());
}

void MetricsAccumulator::OnStep(const sim::CleverSim& sim, const Pose2& odometry_W,
                                bool ft_saturated, const Wrench& hand_W) {
  const Eigen::Vector3d tcp = sim.X_WTcp().p;
  const double step_m = (tcp - tcp_prev_W_).norm();
  tcp_path_m_ += step_m;
  if (guided_) tcp_guided_path_m_ += step_m;
  tcp_prev_W_ = tcp;
  const Pose2 truth = sim.BaseTruePose_W();
  const Eigen::Vector2d b(truth.x_m, truth.y_m);
  base_path_m_ += (b - base_prev_W_).norm();
  base_prev_W_ = b;
  const double c = base_start_cos_, s = base_start_sin_;
  max_abs_forward_m_ = std::max(max_abs_forward_m_, std::abs(c * (truth.x_m - base_start_W_.x_m) +
                                                             s * (truth.y_m - base_start_W_.y_m)));
  max_abs_yaw_change_rad_ =
      std::max(max_abs_yaw_change_rad_, std::abs(WrapAngle(truth.phi_rad - base_start_W_.phi_rad)));
  max_odometry_error_m_ = std::max(
      max_odometry_error_m_, std::hypot(odometry_W.x_m - truth.x_m, odometry_W.y_m - truth.y_m));
  max_op_force_N_ = std::max(max_op_force_N_, hand_W.force_N.norm());
  max_op_torque_Nm_ = std::max(max_op_torque_Nm_, hand_W.torque_Nm.norm());
  ft_saturated_steps_ += ft_saturated;
  OnArmPosture(sim);
  OnArmTorques(sim);
}

void MetricsAccumulator::OnArmTorques(const sim::CleverSim& sim) {
  const sim::ArmVector& demand = sim.ArmTorqueDemand_Nm();
  const sim::ArmVector& limit = sim.ArmTorqueLimit_Nm();
  bool saturated = false;
  for (int i = 0; i < sim::kArmDof; ++i) {
    const double ratio = std::abs(demand[i]) / limit[i];
    if (ratio > arm_torque_max_ratio_) {
      arm_torque_max_ratio_ = ratio;
      arm_torque_max_ratio_joint_ = i;
    }
    if (ratio > 1.0 && !saturated) {
      saturated = true;
      if (first_saturated_joint_ < 0) {
        first_saturated_joint_ = i;
        first_saturated_t_s_ = sim.time_s();
        first_saturated_demand_Nm_ = demand[i];
      }
    }
  }
  arm_torque_saturated_ticks_ += saturated;
  arm_collision_steps_ += sim.ArmCollisionCount() > 0;
}

void MetricsAccumulator::OnOperatorWrench(const Wrench& applied_P) {
  applied_sum_P_.force_N += applied_P.force_N;
  applied_sum_P_.torque_Nm += applied_P.torque_Nm;
  applied_last_P_ = applied_P;
  ++applied_count_;
}

void MetricsAccumulator::OnUserEstimate(const Wrench& user_P, bool period_mean) {
  Wrench applied = applied_last_P_;
  if (period_mean && applied_count_ > 0) {
    const double n = static_cast<double>(applied_count_);
    applied.force_N = applied_sum_P_.force_N / n;
    applied.torque_Nm = applied_sum_P_.torque_Nm / n;
  }
  user_force_errors_N_.push_back((user_P.force_N - applied.force_N).norm());
  user_torque_errors_Nm_.push_back((user_P.torque_Nm - applied.torque_Nm).norm());
  applied_sum_P_ = Wrench{};
  applied_count_ = 0;
}

void MetricsAccumulator::OnControlPeriodEnd(const sim::CleverSim& sim, const Pose2& odometry_W,
                                            const ControlOutput& out) {
  max_abs_v_lin_ = std::max(max_abs_v_lin_, std::abs(out.v_lin_mps));
  max_abs_v_rot_ = std::max(max_abs_v_rot_, std::abs(out.v_rot_radps));
  const Transform X_PT = sim.X_WBase().inverse() * sim.X_WTcp();
  const Eigen::Vector3d tcp_seen_W = PlatformTransform(odometry_W) * X_PT.p;
  max_tcp_goal_error_m_ = std::max(max_tcp_goal_error_m_, (tcp_seen_W - out.tcp_goal_W).norm());
  max_tcp_goal_error_true_m_ =
      std::max(max_tcp_goal_error_true_m_, (sim.X_WTcp().p - out.tcp_goal_W).norm());
  const auto q = sim.ArmQ_rad();
  const auto& g = sim.geometry();
  for (int i = 0; i < sim::kArmDof; ++i) {
    min_limit_margin_rad_ =
        std::min({min_limit_margin_rad_, q[i] - g.q_min_rad[i], g.q_max_rad[i] - q[i]});
  }
  ik_clamped_ticks_ += out.ik_clamped;
  ik_step_limited_ticks_ += out.ik_step_limited;
  platform_singular_ticks_ += out.platform_singular;
  max_abs_pref_offset_m_ = std::max(max_abs_pref_offset_m_, std::abs(out.pref_offset_y_m));
}

std::map<std::string, double> MetricsAccumulator::Finish(const sim::CleverSim& sim,
                                                         const Pose2& odometry_W,
                                                         const MobileManipulator& controller) {
  std::map<std::string, double> m;
  const Pose2 end = sim.BaseTruePose_W();
  const double dx = end.x_m - base_start_W_.x_m, dy = end.y_m - base_start_W_.y_m;
  const double c = std::cos(base_start_W_.phi_rad), s = std::sin(base_start_W_.phi_rad);
  m["base_displacement_m"] = std::hypot(dx, dy);
  m["base_forward_displacement_m"] = c * dx + s * dy;
  m["base_lateral_displacement_m"] = -s * dx + c * dy;
  m["base_yaw_change_rad"] = WrapAngle(end.phi_rad - base_start_W_.phi_rad);
  m["base_path_length_m"] = base_path_m_;
  m["base_max_abs_forward_m"] = max_abs_forward_m_;
  m["base_max_abs_yaw_change_rad"] = max_abs_yaw_change_rad_;
  m["odometry_final_error_m"] = std::hypot(odometry_W.x_m - end.x_m, odometry_W.y_m - end.y_m);
  m["odometry_final_yaw_error_rad"] = std::abs(WrapAngle(odometry_W.phi_rad - end.phi_rad));
  m["odometry_max_error_m"] = max_odometry_error_m_;
  const Eigen::Vector3d tcp = sim.X_WTcp().p;
  m["tcp_displacement_m"] = (tcp - tcp_start_W_).norm();
  {
    // The TCP's displacement in the platform frame at the start, and its heading change.
    const Eigen::Vector3d d_P =
        PlatformTransform(base_start_W_).R.transpose() * (tcp - tcp_start_W_);
    m["tcp_displacement_P0_x_m"] = d_P.x();
    m["tcp_displacement_P0_y_m"] = d_P.y();
    m["tcp_displacement_P0_z_m"] = d_P.z();
    const Eigen::Matrix3d R = sim.X_WTcp().R;
    m["tcp_yaw_change_rad"] = WrapAngle(ToolYaw_rad(R) - tcp_start_yaw_rad_);
    m["tcp_final_speed_mps"] = sim.TcpLinearVelocity_W().norm();
  }
  m["tcp_path_length_m"] = tcp_path_m_;
  m["tcp_guided_path_length_m"] = tcp_guided_path_m_;
  m["tcp_max_goal_error_m"] = max_tcp_goal_error_m_;
  m["tcp_max_goal_error_true_m"] = max_tcp_goal_error_true_m_;
  m["arm_min_limit_margin_rad"] = min_limit_margin_rad_;
  m["joint_limit_min_margin_rad"] = joint_limit_min_margin_rad_;
  m["elbow_singularity_crossings"] = static_cast<double>(elbow_sign_changes_.count());
  m["tool_height_max_deviation_m"] = tool_height_W_.value();
  m["ik_clamped_ticks"] = static_cast<double>(ik_clamped_ticks_);
  m["ik_step_limited_ticks"] = static_cast<double>(ik_step_limited_ticks_);
  m["platform_singular_ticks"] = static_cast<double>(platform_singular_ticks_);
  m["pref_offset_max_abs_m"] = max_abs_pref_offset_m_;
  auto p95 = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto k =
        static_cast<std::ptrdiff_t>(std::ceil(0.95 * static_cast<double>(v.size())) - 1.0);
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[static_cast<std::size_t>(k)];
  };
  m["user_force_error_p95_N"] = p95(user_force_errors_N_);
  m["user_torque_error_p95_Nm"] = p95(user_torque_errors_Nm_);
  m["user_force_error_max_N"] =
      user_force_errors_N_.empty()
          ? 0.0
          : *std::max_element(user_force_errors_N_.begin(), user_force_errors_N_.end());
  m["operator_max_force_N"] = max_op_force_N_;
  m["operator_max_torque_Nm"] = max_op_torque_Nm_;
  m["user_max_force_N"] = max_user_force_N_;
  m["user_max_torque_Nm"] = max_user_torque_Nm_;
  m["platform_max_abs_v_lin_mps"] = max_abs_v_lin_;
  m["platform_max_abs_v_rot_radps"] = max_abs_v_rot_;
  m["platform_limited_ticks"] = static_cast<double>(platform_limited_);
  m["arm_position_clamps"] = static_cast<double>(arm_position_clamps_);
  m["arm_velocity_clamps"] = static_cast<double>(arm_velocity_clamps_);
  m["arm_refusals"] = static_cast<double>(arm_refusals_);
  m["ft_saturated_steps"] = static_cast<double>(ft_saturated_steps_);
  m["arm_torque_max_ratio"] = arm_torque_max_ratio_;
  m["arm_torque_max_ratio_joint"] = arm_torque_max_ratio_joint_ + 1.0;
  m["arm_torque_saturated_ticks"] = static_cast<double>(arm_torque_saturated_ticks_);
  m["arm_collision_steps"] = static_cast<double>(arm_collision_steps_);
  m["kappa_max"] = max_abs_kappa_;
  m["gripper_width_final_m"] = 2.0 * sim.GripperOpening_m();
  m["payload_model_mass_kg"] = controller.payload().mass_kg;
  if (arm_position_clamps_ > 0) warnings_.push_back("arm goals were clamped to the joint limits");
  if (arm_velocity_clamps_ > 0)
    warnings_.push_back("arm goals were clamped to the joint velocity limit");
  if (ft_saturated_steps_ > 0) warnings_.push_back("the F/T sensor saturated");
  if (arm_collision_steps_ > 0)
    warnings_.push_back("the arm touched the platform, mast, head or floor");
  if (first_saturated_joint_ >= 0) {
    const int j = first_saturated_joint_;
    std::ostringstream w;
    w << "arm joint j" << j + 1
      << " asked for more than its rated torque first at t = " << first_saturated_t_s_ << " s ("
      << first_saturated_demand_Nm_ << " N m, rated " << sim.ArmTorqueLimit_Nm()[j]
      << " N m; clamped) in " << arm_torque_saturated_ticks_ << " physics step"
      << (arm_torque_saturated_ticks_ == 1 ? "" : "s");
    warnings_.push_back(w.str());
  }
  return m;
}

}  // namespace clever::runner
