#include "clever/runner/mobile_manipulator.h"

#include <algorithm>
#include <cmath>

#include "clever/calibration/gravity_compensation.h"
#include "clever/control/axis_mask.h"
#include "clever/core/error.h"
#include "clever/sim/arm_chain.h"

namespace clever::runner {

namespace {

/// The joint goal offset of the scripted arm postures at `tick`: the last reached pose's offsets,
/// or a cosine blend from them to the pose under way (zero before the first).
sim::ArmVector ArmPoseOffset(const std::vector<scenario::ArmPoseStep>& steps, std::int64_t tick,
                             double dt_s) {
  auto ticks = [dt_s](double t_s) { return static_cast<std::int64_t>(std::llround(t_s / dt_s)); };
  sim::ArmVector reached = sim::ArmVector::Zero();
  for (const auto& step : steps) {
    const sim::ArmVector target = Eigen::Map<const sim::ArmVector>(step.offset_rad.data());
    const std::int64_t k0 = ticks(step.start_s), k1 = ticks(step.start_s + step.duration_s);
    if (tick < k0) break;
    if (tick >= k1) {
      reached = target;
      continue;
    }
    const double w =
        0.5 * (1.0 - std::cos(kPi * static_cast<double>(tick - k0) / static_cast<double>(k1 - k0)));
    return reached + w * (target - reached);
  }
  return reached;
}

}  // namespace

MobileManipulator::MobileManipulator(const scenario::Scenario& s, const sim::CleverSim& sim,
                                     const sim::ArmVector& q_home)
    : s_(s), sim_(sim), q_home_(q_home), q_goal_(q_home) {
  if (s.control.mode != scenario::ControlMode::kHold) {
    const auto& g = s.control.guidance;
    const auto& pc = s.control.platform;
    const control::AxisMask axes =
        g.planar ? control::AxisMask::Planar() : control::AxisMask::All();
    // Configuration errors of the control laws are bad input of the scenario file.
    try {
      chain_.emplace(sim::BuildArmChain(sim));
      control::DlsIk::Params ikp;
      ikp.q_pref_rad = Eigen::VectorXd(q_home);
      // Height and tilt before x, y and yaw: out of reach, the tool keeps its height and tilt and
      // only the planar goal is given up (the platform can make that up, not those). The elbow
      // stays bent on its side (never through the straight arm).
      ikp.primary_axes = control::DlsIk::HeightAndTilt();
      ikp.elbow_joint = sim::kArmElbowJoint;
      // One call per control period; the arm bridge enforces the joint speed limit again.
      ikp.max_joint_step_rad = s.arm_bridge.bridge.qd_max_radps / s.control.f_c_hz;
      ik_.emplace(*chain_, ikp);
      // The laws' own Params from the scenario, with what they share filled in.
      control::ForceGuidance::Params gp = g.paper;
      gp.f_c_hz = s.control.f_c_hz;
      gp.axes = axes;
      guidance_.emplace(gp);
      if (g.law == scenario::GuidanceLaw::kAdmittance) {
        control::Admittance::Params ap = g.admittance;
        ap.f_c_hz = s.control.f_c_hz;
        ap.v_max_mps = g.paper.v_max_mps;
        ap.omega_max_radps = g.paper.omega_max_radps;
        ap.axes = axes;
        admittance_.emplace(ap);
      }
      compensation_.emplace(control::PlatformCompensation::Params{});
      platform_.emplace(pc.law);
      intention_.emplace(s.control.shunting.intention);
      control::VirtualPreferredPoint::Params vp = s.control.shunting.preferred_point;
      vp.F_max_N = g.paper.F_max_N;
      virtual_pref_.emplace(vp);
    } catch (const InputError& e) {
      throw InputError(s.source_file, 0, "control", e.what());
    }
    X_W_tool_goal_ = sim.X_WTcp();
  }
  // Ideal calibration: the payload model is the MJCF's mass properties of everything distal of the
  // sensor (plus calibration.payload_body, a payload held from the start), and the configured
  // sensor bias. With source skill the runner sets the estimate once the calibration succeeds;
  // until then, as with none, nothing is compensated.
  if (s.calibration.source == scenario::CalibrationSource::kIdeal) {
    SetIdealPayload(s.calibration.payload_body);
    payload_.f_bias_N = s.sensors.ft.bias_force_N;
    payload_.t_bias_Nm = s.sensors.ft.bias_torque_Nm;
  }
  if (s.control.inertial_compensation) {
    calibration::SensorMotionEstimator::Params mp;
    mp.dt_s = s.timestep_s;
    mp.half_span_ticks = static_cast<int>(
        std::max<long>(1, std::lround(s.control.motion_half_span_s / s.timestep_s)));
    mp.half_span_ticks =
        std::min(mp.half_span_ticks, calibration::SensorMotionEstimator::kMaxHalfSpanTicks);
    motion_.emplace(mp);
    if (s.sensors.ft.lowpass_cutoff_hz > 0.0) {
      sensors::ButterworthLowPass::Params fp;
      fp.cutoff_hz = s.sensors.ft.lowpass_cutoff_hz;
      fp.sample_rate_hz = 1.0 / s.timestep_s;  // the sensor is read every physics tick
      fp.order = s.sensors.ft.lowpass_order;
      inertial_filters_.assign(6, sensors::ButterworthLowPass(fp));
    }
  }
  last_ = Initial();
}

ControlOutput MobileManipulator::Initial() const {
  ControlOutput out;
  out.q_goal = q_home_;
  const Transform X_WT = sim_.X_WTcp();
  out.tcp_goal_W = X_WT.p;
  const Pose2 p = sim_.BaseTruePose_W();
  const Transform X_WP = PlatformTransform(p);
  const Eigen::Vector3d r_pref_P(s_.control.platform.law.r_pref_P.x(),
                                 s_.control.platform.law.r_pref_P.y(), 0.0);
  out.pref_W = (X_WP * r_pref_P).head<2>();
  return out;
}

MobileManipulator::FtSample MobileManipulator::MakeFtSample(const Pose2& p_W,
                                                            const Wrench& ft_S) const {
  // The arm's kinematics relative to the platform (what joint encoders give), and the platform's
  // heading from odometry: the controllers never see ground truth.
  const Transform X_BW = sim_.X_WBase().inverse();
  const Transform X_PS = X_BW * sim_.X_WS();
  const Transform X_PT = X_BW * sim_.X_WTcp();
  const Transform X_WP = PlatformTransform(p_W);
  FtSample sample;
  sample.ft_S = ft_S;
  sample.R_PS = X_PS.R;
  sample.R_WS = X_WP.R * X_PS.R;
  sample.p_S_tcp = X_PS.inverse() * X_PT.p;
  sample.p_WS = X_WP * X_PS.p;
  return sample;
}

Wrench MobileManipulator::EstimateUserWrench_P(const FtSample& sample) const {
  Transform X_PS;
  X_PS.R = sample.R_PS;  // only its rotation is used
  Wrench reading_S = sample.ft_S;
  if (motion_) {
    // What accelerating the payload model takes comes off the reading with its weight.
    const Wrench& inertial = sample.has_inertial ? sample.inertial_S : latest_inertial_S_;
    reading_S.force_N -= inertial.force_N;
    reading_S.torque_Nm -= inertial.torque_Nm;
  }
  return calibration::UserWrench_P_aboutTcp(payload_, sample.R_WS, reading_S, X_PS, sample.p_S_tcp);
}

void MobileManipulator::FollowCarriedObject() {
  if (s_.calibration.source != scenario::CalibrationSource::kIdeal ||
      !s_.calibration.payload_body.empty())
    return;  // a configured payload body is counted throughout
  const int held = sim_.HeldBody();
  const int carried = held >= 0 && sim_.DistalExternalContacts() == 0 ? held : -1;
  if (carried == carried_body_) return;
  carried_body_ = carried;
  SetIdealPayload(carried >= 0 ? sim_.HeldBodyName() : "");
}

void MobileManipulator::SetIdealPayload(const std::string& payload_body) {
  const sim::DistalMassTruth truth = sim_.DistalMass(payload_body);
  payload_.mass_kg = truth.mass_kg;
  payload_.com_S_m = truth.com_S_m;
  inertia_c_S_ = truth.inertia_c_S_kgm2;
}

void MobileManipulator::SampleFt(const Pose2& p_W, const Wrench& ft_S) {
  has_reading_ = true;
  FollowCarriedObject();
  const bool keep = s_.control.ft_input == scenario::FtInput::kPeriodMean;
  if (!motion_ && !keep) return;
  FtSample sample = MakeFtSample(p_W, ft_S);
  if (keep) period_samples_.push_back(sample);
  if (!motion_) return;
  Transform X_WS;
  X_WS.R = sample.R_WS;
  X_WS.p = sample.p_WS;
  motion_->Push(X_WS);
  if (!motion_->ready()) return;
  Wrench inertial = calibration::InertialWrench_S(payload_, inertia_c_S_, motion_->Centred());
  if (!inertial_filters_.empty()) {
    for (int i = 0; i < 3; ++i) {
      inertial.force_N[i] =
          inertial_filters_[static_cast<std::size_t>(i)].Filter(inertial.force_N[i]);
      inertial.torque_Nm[i] =
          inertial_filters_[static_cast<std::size_t>(3 + i)].Filter(inertial.torque_Nm[i]);
    }
  }
  latest_inertial_S_ = inertial;
  // The reading of half a span ago is the one of the instant the estimate is for.
  const auto h = static_cast<std::size_t>(motion_->params().half_span_ticks);
  if (keep && period_samples_.size() > h) {
    FtSample& then = period_samples_[period_samples_.size() - 1 - h];
    then.inertial_S = inertial;
    then.has_inertial = true;
  }
}

Wrench MobileManipulator::UserWrenchOfPeriod_P(const ControlInput& in) {
  // Before the first physics step the sensor has read nothing the physics made (the state is the
  // keyframe's, not yet settled): nobody is pushing as far as the controllers know.
  if (!has_reading_) return Wrench{};
  if (s_.control.ft_input != scenario::FtInput::kPeriodMean || period_samples_.empty())
    return EstimateUserWrench_P(MakeFtSample(in.p_W, in.ft_S));
  // Each reading compensated with its own pose and the payload model of now (a model that changed
  // within the period, e.g. the calibration's result, applies to all of its readings).
  Wrench mean;
  for (const FtSample& sample : period_samples_) {
    const Wrench w = EstimateUserWrench_P(sample);
    mean.force_N += w.force_N;
    mean.torque_Nm += w.torque_Nm;
  }
  const double n = static_cast<double>(period_samples_.size());
  mean.force_N /= n;
  mean.torque_Nm /= n;
  period_samples_.clear();  // keeps its capacity: no allocation after the first period
  return mean;
}

ControlOutput MobileManipulator::Step(const ControlInput& in) {
  ControlOutput out = last_;
  out.user_P = UserWrenchOfPeriod_P(in);
  if (s_.control.mode == scenario::ControlMode::kHold) {
    StepHold(in, out);
  } else {
    StepGuidance(in, out);
  }
  last_ = out;
  return out;
}

ControlOutput MobileManipulator::EstimateOnly(const ControlInput& in) {
  ControlOutput out = last_;
  out.user_P = UserWrenchOfPeriod_P(in);
  out.v_lin_mps = 0.0;
  out.v_rot_radps = 0.0;
  out.kappa = 0.0;
  out.ik_clamped = false;
  out.ik_step_limited = false;
  out.platform_singular = false;
  out.law_input_rejected = false;
  out.admittance_saturated = false;
  out.odometry_jump = false;
  out.pref_offset_clamped = false;
  out.platform_saturated = false;
  // The TCP goal as in hold: where the TCP is relative to the platform, seen through odometry.
  const Transform X_PT = sim_.X_WBase().inverse() * sim_.X_WTcp();
  out.tcp_goal_W = PlatformTransform(in.p_W) * X_PT.p;
  last_ = out;
  return out;
}

void MobileManipulator::ResumeAt(const ControlInput& in, const sim::ArmVector& q_rad) {
  if (s_.control.mode == scenario::ControlMode::kHold) return;
  const Transform X_PT = sim_.X_WBase().inverse() * sim_.X_WTcp();
  X_W_tool_goal_ = PlatformTransform(in.p_W) * X_PT;
  q_goal_ = q_rad;
}

void MobileManipulator::StepGuidance(const ControlInput& in, ControlOutput& out) {
  const bool shunting = s_.control.mode == scenario::ControlMode::kShunting;
  out.mode = shunting ? Mode::kShunting : Mode::kGuidance;
  const double T = 1.0 / s_.control.f_c_hz;
  const Wrench& F = out.user_P;

  // Intention (equation 15): kappa near 1 asks for a posture change, and the tool motion is scaled
  // by 1 - kappa.
  out.kappa = shunting ? intention_->Kappa(F.force_N.y(), F.torque_Nm.z()) : 0.0;
  out.pref_offset_clamped = false;
  out.law_input_rejected = false;
  if (shunting) {
    const auto r = virtual_pref_->Step(out.kappa, F.force_N.y());  // equation 16
    out.pref_offset_y_m = r.delta_r_pref_y_m;
    out.pref_offset_clamped = r.clamped;
    out.law_input_rejected = r.input_rejected;
  }

  // The tool goal in P as the platform stands now (odometry), then one guidance step (equations
  // 1-3).
  const Transform X_WP_now = PlatformTransform(in.p_W);
  control::TcpPose goal_P;
  {
    const Transform X_P_goal = X_WP_now.inverse() * X_W_tool_goal_;
    goal_P.r_P = X_P_goal.p;
    goal_P.A_P = X_P_goal.R;
  }
  out.admittance_saturated = false;
  if (admittance_) {
    const auto r = admittance_->Step(goal_P, F, 1.0 - out.kappa);
    goal_P = r.next;
    out.admittance_saturated = r.saturated;
    out.law_input_rejected |= r.status != control::Admittance::Status::kOk;
  } else {
    const auto r = guidance_->Step(goal_P, F, 1.0 - out.kappa);
    goal_P = r.next;
    out.law_input_rejected |= r.status != control::ForceGuidance::Status::kOk;
  }
  // Where guidance put the tool, in W: it stays there while the platform moves.
  X_W_tool_goal_ = X_WP_now * Transform{goal_P.A_P, goal_P.r_P};

  // Platform controller (equations 10-14): drive the (virtual) preferred point to the tool.
  control::PlatformController::Input pin;
  pin.p_W = in.p_W;
  pin.r_tool_W = X_W_tool_goal_.p.head<2>();
  pin.delta_r_pref_P = Eigen::Vector2d(0.0, out.pref_offset_y_m);
  if (s_.control.platform.enabled) {
    const auto pr = platform_->Step(pin);
    out.v_lin_mps = pr.v_lin_mps;
    out.v_rot_radps = pr.v_rot_radps;
    out.platform_singular = pr.status != control::PlatformController::Status::kOk;
    out.platform_saturated = pr.saturated;
  } else {
    out.platform_saturated = false;
    out.v_lin_mps = 0.0;
    out.v_rot_radps = 0.0;
  }

  // Compensation of platform motion (equations 4-8). The last period's motion is already in goal_P
  // (the goal kept in W, seen from the platform's pose now). Predictive: also the motion the
  // platform makes until the arm reaches the goal, the pose at t + 1/f_c predicted from the command
  // just given (unicycle, exact arc); as written, none (zero offsets).
  Pose2 p_next = in.p_W;
  if (s_.control.compensation == scenario::Compensation::kPredictive) {
    const double dphi = out.v_rot_radps * T;
    const double ds = out.v_lin_mps * T;
    const double chord = std::abs(dphi) < 1e-9 ? ds : ds * std::sin(dphi / 2) / (dphi / 2);
    p_next.x_m += chord * std::cos(in.p_W.phi_rad + dphi / 2);
    p_next.y_m += chord * std::sin(in.p_W.phi_rad + dphi / 2);
    p_next.phi_rad = WrapAngle(in.p_W.phi_rad + dphi);
  }
  const auto comp = compensation_->Step(goal_P.r_P.head<2>(), in.p_W, p_next);
  out.odometry_jump = comp.status == control::PlatformCompensation::Status::kOdometryJump;
  out.law_input_rejected |= comp.status == control::PlatformCompensation::Status::kNonFiniteInput;
  const control::TcpPose arm_goal_P = control::PlatformCompensation::Apply(comp, goal_P);

  // Inverse kinematics to the goal configuration for the 4 Hz bridge.
  const auto ik = ik_->Solve(Transform{arm_goal_P.A_P, arm_goal_P.r_P}, Eigen::VectorXd(q_goal_));
  out.ik_clamped = ik.clamped_to_reach;
  out.ik_step_limited = ik.step_limited;
  out.law_input_rejected |= ik.status != control::DlsIk::Status::kOk;
  q_goal_ = ik.q;
  if (ik.clamped_to_reach) {
    // Never wind up beyond the reachable: the goal becomes what the arm can reach. Where the IK
    // met the height and tilt (its primary axes), only the planar part (x, y, yaw) is reduced and
    // the height and tilt goals are kept exactly; else the whole goal is what was reached.
    const Transform X_P_reached = chain_->ForwardKinematics(ik.q);
    const Transform X_P_goal{arm_goal_P.A_P, arm_goal_P.r_P};
    const Transform X_WP_next = PlatformTransform(p_next);
    X_W_tool_goal_ =
        X_WP_next *
        (ik.primary_converged ? control::WithPlanarPartOf(X_P_goal, X_P_reached) : X_P_reached);
  }
  out.q_goal = q_goal_;
  out.tcp_goal_W = X_W_tool_goal_.p;
  const Eigen::Vector2d r_pref(s_.control.platform.law.r_pref_P.x(),
                               s_.control.platform.law.r_pref_P.y() + out.pref_offset_y_m);
  out.pref_W = control::PlatformController::PreferredPointInWorld(in.p_W, r_pref);
}

void MobileManipulator::StepHold(const ControlInput& in, ControlOutput& out) const {
  out.mode = Mode::kHold;
  // Arm: home posture plus the scripted postures and joint motions.
  // Windows are whole physics ticks [start, start + duration), compared as integers.
  const double dt = s_.timestep_s;
  out.q_goal = q_home_ + ArmPoseOffset(s_.arm_poses, in.tick, dt);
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
  const Eigen::Vector3d r_pref_P(s_.control.platform.law.r_pref_P.x(),
                                 s_.control.platform.law.r_pref_P.y(), 0.0);
  out.pref_W = (X_WP * r_pref_P).head<2>();
}

}  // namespace clever::runner
