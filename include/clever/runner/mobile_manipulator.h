#pragma once
/// The controllers of one run, scheduled at f_c by the runner: in `hold` the arm holds its posture
/// (plus the scenario's arm_script) and the platform follows platform_script; the user wrench is
/// estimated from the F/T reading with the payload model. Guidance and shunting modes compose the
/// control laws of clever::control on top of the same inputs.
#include <Eigen/Core>
#include <cstdint>

#include "clever/calibration/payload_model.h"
#include "clever/core/types.h"
#include "clever/scenario/scenario.h"
#include "clever/sim/clever_sim.h"

namespace clever::runner {

struct ControlInput {
  std::int64_t tick = 0;
  double t_s = 0.0;
  Pose2 p_W;    ///< odometry
  Wrench ft_S;  ///< the sensor model's reading
  sim::ArmVector q = sim::ArmVector::Zero();
  sim::ArmVector q_goal_prev = sim::ArmVector::Zero();
};

struct ControlOutput {
  sim::ArmVector q_goal = sim::ArmVector::Zero();
  double v_lin_mps = 0.0;
  double v_rot_radps = 0.0;
  Eigen::Vector3d tcp_goal_W = Eigen::Vector3d::Zero();
  Eigen::Vector2d pref_W = Eigen::Vector2d::Zero();
  Wrench user_P;  ///< estimated user wrench, in P, about the TCP
  double kappa = 0.0;
  int mode = 0;  ///< 0 hold, 1 guidance, 2 shunting
};

class MobileManipulator {
 public:
  /// `sim` provides the arm's forward kinematics (as joint encoders would); it is not stepped here.
  MobileManipulator(const scenario::Scenario& s, const sim::CleverSim& sim,
                    const sim::ArmVector& q_home);
  ControlOutput Initial() const;
  ControlOutput Step(const ControlInput& in);
  const calibration::PayloadParams& payload() const { return payload_; }

 private:
  Wrench EstimateUserWrench_P(const ControlInput& in) const;

  const scenario::Scenario& s_;
  const sim::CleverSim& sim_;
  sim::ArmVector q_home_;
  calibration::PayloadParams payload_;
  ControlOutput last_;
};

}  // namespace clever::runner
