#pragma once
/// The controllers of one run, scheduled at f_c by the runner: in `hold` the arm holds its posture
/// (plus the scenario's arm_script) and the platform follows platform_script; the user wrench is
/// estimated from the F/T reading with the payload model. Guidance and shunting modes compose the
/// control laws of clever::control on top of the same inputs.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>

#include "clever/calibration/payload_model.h"
#include "clever/control/admittance.h"
#include "clever/control/dls_ik.h"
#include "clever/control/force_guidance.h"
#include "clever/control/intention.h"
#include "clever/control/platform_compensation.h"
#include "clever/control/platform_controller.h"
#include "clever/control/serial_chain.h"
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
  double pref_offset_y_m = 0.0;  ///< the virtual preferred point's sideways offset (equation 16)
  int mode = 0;  ///< 0 hold, 1 guidance, 2 shunting, 3 calibration (the skill has the arm)
  bool ik_clamped = false;  ///< the TCP goal was out of reach and was clamped to the reachable
  bool ik_step_limited =
      false;  ///< the joint speed limit kept the arm from reaching the goal this period
  bool platform_singular = false;
};

class MobileManipulator {
 public:
  /// `sim` provides the arm's forward kinematics (as joint encoders would); it is not stepped here.
  MobileManipulator(const scenario::Scenario& s, const sim::CleverSim& sim,
                    const sim::ArmVector& q_home);
  ControlOutput Initial() const;
  ControlOutput Step(const ControlInput& in);
  /// A control tick while the calibration skill has the arm: only the user wrench is estimated;
  /// the controllers' state (tool goal, IK) stays as it was, the platform command is zero and the
  /// mode is 3. The caller puts the skill's goal into q_goal.
  ControlOutput StepCalibration(const ControlInput& in);
  /// The payload model the user wrench is compensated with (calibration.source: the MJCF's for
  /// ideal, zero for none and for skill until the calibration succeeds).
  const calibration::PayloadParams& payload() const { return payload_; }
  void SetPayload(const calibration::PayloadParams& payload) { payload_ = payload; }
  /// After the calibration skill let go of the arm at `q_rad`: guidance and shunting continue from
  /// the tool where it is now (hold keeps its own posture).
  void ResumeAt(const ControlInput& in, const sim::ArmVector& q_rad);

 private:
  Wrench EstimateUserWrench_P(const ControlInput& in) const;
  void StepHold(const ControlInput& in, ControlOutput& out) const;
  void StepGuidance(const ControlInput& in, ControlOutput& out);

  const scenario::Scenario& s_;
  const sim::CleverSim& sim_;
  sim::ArmVector q_home_;
  calibration::PayloadParams payload_;
  ControlOutput last_;

  // Guidance and shunting (sections 4.1-4.6).
  std::optional<control::SerialChain> chain_;
  std::optional<control::DlsIk> ik_;
  std::optional<control::ForceGuidance> guidance_;
  std::optional<control::Admittance> admittance_;
  std::optional<control::PlatformCompensation> compensation_;
  std::optional<control::PlatformController> platform_;
  std::optional<control::Intention> intention_;
  std::optional<control::VirtualPreferredPoint> virtual_pref_;
  Transform X_W_tool_goal_;  ///< where guidance has put the tool, in W (through odometry)
  sim::ArmVector q_goal_;
};

}  // namespace clever::runner
