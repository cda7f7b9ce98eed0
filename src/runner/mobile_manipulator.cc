#include "clever/runner/mobile_manipulator.h"

#include <cmath>

#include "clever/calibration/gravity_compensation.h"
#include "clever/core/error.h"

namespace clever::runner {

MobileManipulator::MobileManipulator(const scenario::Scenario& s, const sim::CleverSim& sim,
                                     const sim::ArmVector& q_home)
    : s_(s), sim_(sim), q_home_(q_home) {
  if (s.control.mode != scenario::ControlMode::kHold) {
    throw InputError(
        s.source_file, 0, "control.mode",
        "this build implements mode 'hold' only; guidance and shunting are not wired yet");
  }
  // Ideal calibration: the payload model is the MJCF's mass properties of everything distal of the
  // sensor, and the configured sensor bias. (The calibration skill replaces this with an estimate.)
  const sim::DistalMassTruth truth = sim.DistalMass();
  payload_.mass_kg = truth.mass_kg;
  payload_.com_S_m = truth.com_S_m;
  payload_.f_bias_N = s.sensors.ft.bias_force_N;
  payload_.t_bias_Nm = s.sensors.ft.bias_torque_Nm;
  last_ = Initial();
}

ControlOutput MobileManipulator::Initial() const {
  ControlOutput out;
  out.q_goal = q_home_;
  const Transform X_WT = sim_.X_WTcp();
  out.tcp_goal_W = X_WT.p;
  const Pose2 p = sim_.BaseTruePose_W();
  const Transform X_WP = PlatformTransform(p);
  const Eigen::Vector3d r_pref_P(s_.control.platform.r_pref_P_m[0],
                                 s_.control.platform.r_pref_P_m[1], 0.0);
  out.pref_W = (X_WP * r_pref_P).head<2>();
  return out;
}

Wrench MobileManipulator::EstimateUserWrench_P(const ControlInput& in) const {
  // The arm's kinematics relative to the platform (what joint encoders give), and the platform's
  // heading from odometry: the controllers never see ground truth.
  const Transform X_WB = sim_.X_WBase();
  const Transform X_PS = X_WB.inverse() * sim_.X_WS();
  const Transform X_PT = X_WB.inverse() * sim_.X_WTcp();
  const Eigen::Matrix3d R_WP = PlatformTransform(in.p_W).R;
  const Eigen::Matrix3d R_WS = R_WP * X_PS.R;
  const Eigen::Vector3d p_S_tcp = X_PS.inverse() * X_PT.p;
  return calibration::UserWrench_P_aboutTcp(payload_, R_WS, in.ft_S, X_PS, p_S_tcp);
}

ControlOutput MobileManipulator::Step(const ControlInput& in) {
  ControlOutput out = last_;
  out.mode = 0;
  out.user_P = EstimateUserWrench_P(in);
  // Arm: home posture plus the scripted joint motions.
  out.q_goal = q_home_;
  // Windows are whole physics ticks [start, start + duration), compared as integers.
  const double dt = s_.timestep_s;
  auto ticks = [dt](double t_s) { return static_cast<std::int64_t>(std::llround(t_s / dt)); };
  for (const auto& seg : s_.arm_script) {
    const std::int64_t k0 = ticks(seg.start_s), k1 = ticks(seg.start_s + seg.duration_s);
    if (in.tick < k0 || in.tick >= k1) continue;
    const double phase = 2.0 * kPi * static_cast<double>(in.tick - k0) * dt / seg.period_s;
    out.q_goal[seg.joint - 1] += seg.amplitude_rad * std::sin(phase);
  }
  // Platform: the scripted command active at this time (the last listed wins where they overlap).
  out.v_lin_mps = 0.0;
  out.v_rot_radps = 0.0;
  for (const auto& seg : s_.platform_script) {
    if (in.tick >= ticks(seg.start_s) && in.tick < ticks(seg.start_s + seg.duration_s)) {
      out.v_lin_mps = seg.v_lin_mps;
      out.v_rot_radps = seg.v_rot_radps;
    }
  }
  const Transform X_WP = PlatformTransform(in.p_W);
  const Transform X_WB = sim_.X_WBase();
  // The goal of a held arm is where the TCP is relative to the platform, seen through odometry.
  const Transform X_PT = X_WB.inverse() * sim_.X_WTcp();
  out.tcp_goal_W = X_WP * X_PT.p;
  const Eigen::Vector3d r_pref_P(s_.control.platform.r_pref_P_m[0],
                                 s_.control.platform.r_pref_P_m[1], 0.0);
  out.pref_W = (X_WP * r_pref_P).head<2>();
  last_ = out;
  return out;
}

}  // namespace clever::runner
