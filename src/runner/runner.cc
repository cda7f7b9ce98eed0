#include "clever/runner/runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "clever/core/directory_lock.h"
#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/perception/ply_io.h"
#include "clever/perception/scan_info.h"
#include "clever/runner/expectations.h"
#include "clever/runner/metric_registry.h"
#include "clever/runner/metrics.h"
#include "clever/runner/run_summary.h"
#include "clever/runner/trajectory_log.h"
#include "clever/runner/trajectory_row_maker.h"
#include "clever/scenario/scenario_loader.h"
#include "clever/sim/state_file.h"
#include "run_components.h"

namespace clever::runner {

namespace fs = std::filesystem;
using scenario::Scenario;

namespace {

/// How many control periods each law reported trouble in (ControlOutput's flags).
struct LawReports {
  long input_rejected = 0, admittance_saturated = 0, odometry_jump = 0, pref_offset_clamped = 0,
       platform_saturated = 0;
  void Count(const ControlOutput& out) {
    input_rejected += out.law_input_rejected;
    admittance_saturated += out.admittance_saturated;
    odometry_jump += out.odometry_jump;
    pref_offset_clamped += out.pref_offset_clamped;
    platform_saturated += out.platform_saturated;
  }
};

/// What the loop carries from tick to tick besides the components' own state.
struct LoopState {
  Wrench ft_reading_S;                   ///< the F/T model's reading of the current instant
  ControlOutput control;                 ///< the last control tick's output
  bool skill_has_arm = false;            ///< the current control period is under a skill
  double operator_done_time_s = -1.0;    ///< when a closed-loop operator reached its goal
  std::int64_t operator_done_tick = -1;  ///< the same in ticks
  double user_max_force_no_contact_N = 0.0;
  double user_max_torque_no_contact_Nm = 0.0;
  /// The operator, or anything else (a table under a grasped object), touched the gripper or what
  /// it holds in a step since the last control tick: the readings the controllers take at the next
  /// one (a period mean, a filtered sample) are not of no contact.
  bool op_active_in_period = false;
  LawReports reports;
  TrajectoryRow row;
  // The arm bridge's goals (fault injection: late or missed) and the safety stop.
  std::int64_t last_bridge_goal_tick = 0;  ///< when a goal last reached the bridge
  bool late_goal_pending = false;
  ArmVector late_goal = ArmVector::Zero();
  std::int64_t late_goal_tick = 0;
  int stuck_joint = -1;  ///< the joint whose drive stopped following (0-based), -1 none
  double stuck_q_rad = 0.0;
  bool safety_stopped = false;  ///< the monitor tripped: the arm holds q_hold, the platform brakes
  ArmVector q_hold = ArmVector::Zero();
  std::string safety_stop_warning;
  // The truth after the stop: how far the TCP and the platform still went.
  Eigen::Vector3d stop_tcp_last_W = Eigen::Vector3d::Zero();
  Pose2 stop_base_last_W;
  double stop_tcp_travel_m = 0.0;
  double stop_base_travel_m = 0.0;
  Eigen::Vector3d v_tcp_W = Eigen::Vector3d::Zero();  ///< the TCP's true velocity before the step
  ArmVector setpoint = ArmVector::Zero();  ///< the arm bridge's setpoint the last step followed
};

/// The run's files: trajectory.csv, state.bin and scenario.resolved.yaml (summary.json at the end).
struct RunFiles {
  std::unique_ptr<DirectoryLock> lock;  ///< first: held until the summary is written
  std::unique_ptr<TrajectoryWriter> trajectory;
  std::unique_ptr<sim::StateFileWriter> state;
};

RunFiles OpenOutputs(const Scenario& s, const RunOptions& options, const sim::CleverSim& sim) {
  RunFiles f;
  if (!options.write_outputs) return f;
  const fs::path dir(options.out_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out", 0, "", options.out_dir + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError("--out", 0, "",
                     options.out_dir + ": cannot create the directory (" + ec.message() + ")");
  f.lock = std::make_unique<DirectoryLock>(options.out_dir, "--out");
  // Outputs of an earlier run in the same directory must not pass for this run's.
  for (const char* name :
       {"trajectory.csv", "trajectory.partial.csv", "summary.json", "scenario.resolved.yaml",
        "state.bin", "audio.wav", "video.mp4", "plot_xy.png", "plot_xy.svg", "plot_wrench.png",
        "plot_wrench.svg", "plot_kappa.png", "plot_kappa.svg"}) {
    fs::remove(dir / name);
  }
  WriteFileAtomically((dir / "scenario.resolved.yaml").string(), scenario::ToResolvedYaml(s));
  f.trajectory = std::make_unique<TrajectoryWriter>((dir / "trajectory.csv").string());
  if (s.logging.state_file)
    f.state = std::make_unique<sim::StateFileWriter>((dir / "state.bin").string(), sim.model());
  return f;
}

/// Applies the events due at `tick` (gripper commands here, the rest through the skills); returns
/// whether one of them stops the run.
bool ApplyEvents(RunComponents& c, std::int64_t tick) {
  bool stop = false;
  for (const auto& e : c.events) {
    if (e.tick != tick) continue;
    switch (e.event.action) {
      case scenario::EventAction::kCloseGripper:
        c.sim.SetGripperOpening(0.0);
        break;
      case scenario::EventAction::kOpenGripper:
        c.sim.SetGripperOpening(c.sim.geometry().gripper_max_opening_m);
        break;
      case scenario::EventAction::kSetGripper:
        c.sim.SetGripperOpening(e.event.value);
        break;
      case scenario::EventAction::kStop:
        stop = true;
        break;
      case scenario::EventAction::kRecalibrate:
        break;
    }
    c.skills->OnEvent(tick, e.event);
  }
  return stop;
}

ControlInput MakeControlInput(const RunComponents& c, std::int64_t tick, const LoopState& st) {
  ControlInput in;
  in.tick = tick;
  in.t_s = c.clock.t_s(tick);
  in.p_W = c.odometry->pose();
  in.ft_S = st.ft_reading_S;
  in.q = c.sim.ArmQ_rad();
  in.q_goal_prev = c.arm_bridge->goal();
  in.gripper_opening_m = c.sim.GripperOpening_m();
  return in;
}

/// The control tick's goal to the arm bridge, unless an injected fault drops it or holds it back.
void SendArmGoal(RunComponents& c, std::int64_t tick, LoopState& st, MetricsAccumulator& metrics) {
  if (c.faults) {
    const safety::FaultInjector::Delivery d = c.faults->BridgeDelivery(c.clock.t_s(tick));
    if (d.dropped) return;
    if (d.delay_s > 0.0) {
      st.late_goal_pending = true;
      st.late_goal = st.control.q_goal;
      st.late_goal_tick = tick + std::max<std::int64_t>(1, std::llround(d.delay_s / c.clock.dt_s));
      return;
    }
  }
  metrics.OnArmCommand(c.arm_bridge->Command(st.control.q_goal, tick, c.clock.control_ticks));
  st.last_bridge_goal_tick = tick;
}

/// A goal held back by a late-tick fault reaches the bridge (with the full interval).
void DeliverLateGoal(RunComponents& c, std::int64_t tick, LoopState& st,
                     MetricsAccumulator& metrics) {
  if (!st.late_goal_pending || tick < st.late_goal_tick) return;
  st.late_goal_pending = false;
  if (st.safety_stopped) return;
  metrics.OnArmCommand(c.arm_bridge->Command(st.late_goal, tick, c.clock.control_ticks));
  st.last_bridge_goal_tick = tick;
}

/// One control tick: the skills claim the arm or not, the controllers run, then the arm bridge,
/// the platform's velocity limits and the wheel servo take the commands.
SkillStatus ControlTick(RunComponents& c, std::int64_t tick, LoopState& st,
                        MetricsAccumulator& metrics, const RunOptions& options) {
  const ControlInput in = MakeControlInput(c, tick, st);
  SkillStatus status = c.skills->BeginPeriod(in, c);
  if (!status.ok()) return status;
  st.skill_has_arm = c.skills->has_arm();
  if (c.skills->released_arm()) c.controller->ResumeAt(in, c.arm_bridge->goal());
  if (st.skill_has_arm) {
    st.control = c.controller->EstimateOnly(in);
  } else {
    st.control = c.controller->Step(in);
    metrics.OnUserEstimate(st.control.user_P,
                           c.s.control.ft_input == scenario::FtInput::kPeriodMean);
    if (!st.op_active_in_period) {
      st.user_max_force_no_contact_N =
          std::max(st.user_max_force_no_contact_N, st.control.user_P.force_N.norm());
      st.user_max_torque_no_contact_Nm =
          std::max(st.user_max_torque_no_contact_Nm, st.control.user_P.torque_Nm.norm());
    }
  }
  status = c.skills->EndPeriod(in, c, st.control);
  if (!status.ok()) return status;
  if (options.on_control) options.on_control(in, st.control);  // a caller's own law (RunOptions)
  if (st.control.gripper_command_m >= 0.0) c.sim.SetGripperOpening(st.control.gripper_command_m);
  st.reports.Count(st.control);
  metrics.OnControlTick(c.sim, st.control);
  st.op_active_in_period = false;
  SendArmGoal(c, tick, st, metrics);
  const sensors::PlatformVelocity v =
      c.limiter->Limit({st.control.v_lin_mps, st.control.v_rot_radps});
  metrics.OnPlatformCommand(st.control, c.limiter->status().any());
  st.control.v_lin_mps = v.v_lin_mps;
  st.control.v_rot_radps = v.v_rot_radps;
  const sensors::WheelRates wheel_rates = c.wheels->ToWheelRates(v);
  c.sim.SetWheelRateCommand(wheel_rates.left_radps, wheel_rates.right_radps);
  return SkillStatus::Ok();
}

/// The operator's hand and the arm's servo setpoints of this tick, then one physics step.
void StepPhysics(RunComponents& c, std::int64_t tick, LoopState& st, const RunOptions& options) {
  op::Observation obs;
  obs.X_W_tcp = c.sim.X_WTcp();
  c.sim.TcpVelocity_W(&obs.v_tcp_W, &obs.w_tcp_W);
  obs.platform_W = c.sim.BaseTruePose_W();
  st.v_tcp_W = obs.v_tcp_W;
  Wrench hand_W = c.op->Step(tick, obs);
  if (options.on_operator) {  // a caller's own operator model (RunOptions)
    options.on_operator(tick, obs, hand_W);
    c.op->ReplaceLast(hand_W, obs);
  }
  if (st.operator_done_time_s < 0 && c.op->lead_done()) {
    st.operator_done_time_s = c.clock.t_s(tick);
    st.operator_done_tick = tick;
  }
  c.sim.SetTcpWrench_W(hand_W.force_N, hand_W.torque_Nm);
  if (c.hand) {
    // The worker's hand of the hand-over, on the object's body.
    op::ObjectHand::Seen seen;
    seen.X_W_com = c.sim.BodyComPose_W(c.hand_body);
    c.sim.BodyComVelocity_W(c.hand_body, &seen.v_W_mps, &seen.w_W_radps);
    seen.jaws_open = c.sim.GripperOpening_m() > c.jaws_closed_m + 0.002;
    const Wrench w = c.hand->Step(tick, seen);
    c.sim.SetBodyWrench_W(c.hand_body, w.force_N, w.torque_Nm);
  }
  st.setpoint = c.arm_bridge->Setpoint(tick + 1);
  ArmVector setpoint = st.setpoint;
  ArmVector setpoint_v = c.arm_bridge->SetpointVelocity(tick);
  if (st.safety_stopped) {
    setpoint = st.q_hold;
    setpoint_v.setZero();
  }
  if (c.faults) {
    // A drive that stopped following holds where it was; a slipping grasp lets go.
    const double t = c.clock.t_s(tick);
    const int j = c.faults->StuckJoint(t);
    if (j != st.stuck_joint) {
      st.stuck_joint = j;
      if (j >= 0) st.stuck_q_rad = c.sim.ArmQ_rad()[j];
    }
    if (j >= 0) {
      setpoint[j] = st.stuck_q_rad;
      setpoint_v[j] = 0.0;
    }
    c.sim.SetGripSlipping(c.faults->GripperSlipping(t));
  }
  c.sim.SetArmGoal(setpoint);
  c.sim.SetArmGoalVelocity(setpoint_v);
  if (options.on_physics) options.on_physics(tick, c.sim);  // a caller's disturbances (RunOptions)
  c.HeadScanBeforeStep();
  c.sim.Step();
}

/// The sensor models read the new instant `tick`; metrics and skills see it.
void ReadSensors(RunComponents& c, std::int64_t tick, LoopState& st, MetricsAccumulator& metrics) {
  if (!c.faults) {
    const auto enc = c.sim.WheelEncoders_rad();
    c.odometry->Update(enc[0], enc[1]);
    st.ft_reading_S = c.ft_sensor->Measure(c.sim.FtIdeal_S());
  } else {
    const double t = c.clock.t_s(tick);
    const auto enc = c.faults->ApplyEncoders(t, c.sim.WheelEncoders_rad());
    c.odometry->Update(enc[0], enc[1]);
    const Wrench reading = c.ft_sensor->Measure(c.faults->BeforeFtSensor(t, c.sim.FtIdeal_S()));
    if (!c.faults->FtStale(t)) st.ft_reading_S = reading;  // stale: the last sample repeats
  }
  c.controller->SampleFt(c.odometry->pose(), st.ft_reading_S);
  metrics.OnStep(c.sim, c.odometry->pose(), c.ft_sensor->saturated(), c.op->last_wrench_W());
  metrics.OnOperatorWrench(c.op->last_wrench_P());
  st.op_active_in_period |= c.op->active() || c.sim.DistalExternalContacts() > 0;
  if (c.object) c.object->OnStep(c.sim);
  if (c.handover_watch) c.handover_watch->OnStep(c.sim, tick);
  c.HeadScanAfterStep();
  if (!c.skills->WantsPhysicsTicks()) return;
  PhysicsSample sample;
  sample.tick = tick;
  sample.R_WS = c.sim.X_WS().R;
  sample.ft_S = st.ft_reading_S;
  sample.w_WS_radps = c.sim.TcpAngularVelocity_W();
  sample.operator_active = c.op->active();
  c.skills->OnPhysicsTick(sample);
}

/// The monitor on the robot's readings of instant `tick` (a trip stops the robot: the arm holds
/// where it is, the platform brakes), then the envelope on the truth. Returns the envelope's
/// violation ("" when none), which fails the run.
std::string CheckSafety(RunComponents& c, std::int64_t tick, LoopState& st) {
  const double t = c.clock.t_s(tick);
  safety::SafetyMonitor::Reading r;
  r.t_s = t;
  r.ft_S = st.ft_reading_S;
  r.ft_saturated = c.ft_sensor->saturated();
  r.ft_has_noise = c.s.sensors.ft.noise_force_N > 0.0 || c.s.sensors.ft.noise_torque_Nm > 0.0;
  r.user_force_N = st.control.user_P.force_N.norm();
  r.q_rad = c.sim.ArmQ_rad();
  r.q_setpoint_rad = st.setpoint;  // Setpoint(tick), as the step to this instant followed it
  r.since_bridge_goal_s = c.clock.t_s(tick - st.last_bridge_goal_tick);
  r.control_period_s = c.clock.t_s(c.clock.control_ticks);
  r.gripper_opening_m = c.sim.GripperOpening_m();
  r.jaws_commanded_closed = c.sim.GripperGoal_m() < r.gripper_opening_m - 0.001;
  r.holding = c.sim.HeldBody() >= 0;
  if (st.safety_stopped) {
    const Eigen::Vector3d p = c.sim.X_WTcp().p;
    const Pose2 b = c.sim.BaseTruePose_W();
    st.stop_tcp_travel_m += (p - st.stop_tcp_last_W).norm();
    st.stop_base_travel_m +=
        std::hypot(b.x_m - st.stop_base_last_W.x_m, b.y_m - st.stop_base_last_W.y_m);
    st.stop_tcp_last_W = p;
    st.stop_base_last_W = b;
  } else if (c.safety_monitor->Check(r)) {
    st.safety_stopped = true;
    st.stop_tcp_last_W = c.sim.X_WTcp().p;
    st.stop_base_last_W = c.sim.BaseTruePose_W();
    st.q_hold = r.q_rad;
    st.late_goal_pending = false;
    c.sim.SetWheelRateCommand(0.0, 0.0);  // the wheel servo holds the platform where it is
    std::ostringstream why;
    why << "safety stop at t = " << t << " s: " << c.safety_monitor->trip().cause;
    if (c.faults) {
      const std::string active = c.faults->ActiveNames(t);
      why << " (injected faults acting: " << (active.empty() ? "none" : active) << ")";
    }
    st.safety_stop_warning = why.str();
  }
  safety::SafetyEnvelope::Sample e;
  e.t_s = t;
  e.tcp_speed_mps = st.v_tcp_W.norm();
  c.sim.BaseTrueVelocity_W(&e.platform_speed_mps, &e.platform_rate_radps);
  e.operator_force_N = c.op->last_wrench_W().force_N.norm();
  const sim::ArmVector ratio =
      c.sim.ArmTorqueDemand_Nm().cwiseAbs().cwiseQuotient(c.sim.ArmTorqueLimit_Nm());
  int joint = 0;
  e.joint_torque_ratio = ratio.maxCoeff(&joint);
  e.joint = joint + 1;
  if (c.envelope->Check(e)) return "safety envelope crossed: " + c.envelope->violation().what;
  return "";
}

/// Trajectory row, state record and video frame of instant `tick`, each at its own rate.
void Record(RunComponents& c, std::int64_t tick, LoopState& st, RunFiles& files,
            const RunOptions& options) {
  if (files.trajectory && tick % c.clock.log_ticks == 0) {
    RowInputs r;
    r.t_s = c.clock.t_s(tick);
    r.odometry_W = c.odometry->pose();
    r.base_true_W = c.sim.BaseTruePose_W();
    r.X_WTcp = c.sim.X_WTcp();
    r.q_rad = c.sim.ArmQ_rad();
    r.q_goal_rad = c.arm_bridge->goal();
    r.tau_Nm = c.sim.ArmTorque_Nm();
    r.ft_S = st.ft_reading_S;
    r.operator_P = c.op->last_wrench_P();
    r.control = &st.control;
    r.gripper_width_m = 2.0 * c.sim.GripperOpening_m();
    r.op_phase = c.op->sideways_phase();
    if (c.handover) r.tone_hz = c.handover->ToneHzAt(r.t_s);
    MakeTrajectoryRow(r, st.row);
    files.trajectory->Write(st.row);
  }
  if (files.state && tick % c.clock.state_ticks == 0) files.state->Append(c.sim.data());
  if (options.on_frame && options.frame_period_ticks > 0 &&
      tick % options.frame_period_ticks == 0) {
    FrameContext f;
    f.tick = tick;
    f.t_s = c.clock.t_s(tick);
    f.sim = &c.sim;
    f.control = &st.control;
    f.operator_W = c.op->last_wrench_W();
    f.operator_phase = c.op->sideways_phase();
    f.odometry_W = c.odometry->pose();
    if (c.handover) {
      f.tone_hz = c.handover->ToneHzAt(f.t_s);
      f.tone_amplitude = c.handover->tone_amplitude();
    }
    options.on_frame(f);
  }
}

/// The metrics that only the run as a whole gives.
void AddRunMetrics(RunComponents& c, const LoopState& st, RunResult& result) {
  auto& m = result.metrics;
  m["sim_time_s"] = result.sim_time_s;
  m["operator_done_time_s"] = st.operator_done_time_s;
  // Where a lead ends, how far the tool is from its last waypoint (position and heading).
  for (const auto& seg : c.s.operator_.segments) {
    if (seg.shape != scenario::OperatorShape::kLead || seg.waypoints.empty()) continue;
    const auto& w = seg.waypoints.back();
    const Transform X_WT = c.sim.X_WTcp();
    m["lead_final_position_error_m"] = (X_WT.p - Eigen::Vector3d(w[0], w[1], w[2])).norm();
    m["lead_final_yaw_error_rad"] = std::abs(WrapAngle(ToolYaw_rad(X_WT.R) - w[3]));
  }
  m["user_max_force_no_contact_N"] = st.user_max_force_no_contact_N;
  m["user_max_torque_no_contact_Nm"] = st.user_max_torque_no_contact_Nm;
  if (c.replay && c.replay->truth_body() >= 0 && c.replay->container_body() >= 0)
    c.replay->SetTruthAtEnd(c.sim.BodyPose_W(c.replay->truth_body()),
                            c.sim.BodyPose_W(c.replay->container_body()));
  m["head_scans"] = static_cast<double>(c.head_scans);
  const safety::SafetyMonitor& sm = *c.safety_monitor;
  m["safety_stopped"] = st.safety_stopped ? 1.0 : 0.0;
  m["safety_stop_time_s"] = st.safety_stopped ? sm.trip().t_s : -1.0;
  double first_fault_s = -1.0;
  for (const auto& f : c.s.faults) {
    if (first_fault_s < 0.0 || f.start_s < first_fault_s) first_fault_s = f.start_s;
  }
  m["safety_stop_delay_s"] =
      st.safety_stopped && first_fault_s >= 0.0 ? sm.trip().t_s - first_fault_s : -1.0;
  m["safety_stop_tcp_travel_m"] = st.stop_tcp_travel_m;
  m["safety_stop_base_travel_m"] = st.stop_base_travel_m;
  m["safety_ft_step_rms_max_N"] = sm.peaks().ft_step_rms_N;
  m["safety_ft_step_rms_max_Nm"] = sm.peaks().ft_step_rms_Nm;
  m["safety_user_force_max_N"] = sm.peaks().user_force_N;
  m["safety_tracking_error_max_rad"] = sm.peaks().tracking_error_rad;
  m["safety_bridge_gap_max_periods"] = sm.peaks().bridge_gap_periods;
  const safety::SafetyEnvelope::Peaks& ep = c.envelope->peaks();
  m["envelope_tcp_speed_max_mps"] = ep.tcp_speed_mps;
  m["envelope_platform_speed_max_mps"] = ep.platform_speed_mps;
  m["envelope_platform_rate_max_radps"] = ep.platform_rate_radps;
  m["envelope_operator_force_max_N"] = ep.operator_force_N;
  m["envelope_joint_torque_ratio_max"] = ep.joint_torque_ratio;
  m["envelope_torque_saturation_max_s"] = ep.torque_saturation_s;
  if (!st.safety_stop_warning.empty()) result.warnings.push_back(st.safety_stop_warning);
  c.skills->AddMetrics(m);
  if (c.object) c.object->AddMetrics(c.sim, m);
  if (c.handover_watch) c.handover_watch->AddMetrics(m);
  const LawReports& r = st.reports;
  m["law_input_rejected_periods"] = static_cast<double>(r.input_rejected);
  m["admittance_saturated_periods"] = static_cast<double>(r.admittance_saturated);
  m["odometry_jump_periods"] = static_cast<double>(r.odometry_jump);
  m["pref_offset_clamped_periods"] = static_cast<double>(r.pref_offset_clamped);
  m["platform_saturated_periods"] = static_cast<double>(r.platform_saturated);
  auto warn = [&result](double count, const std::string& what) {
    if (count > 0) {
      std::ostringstream line;
      line << what << " in " << count << " control period" << (count == 1 ? "" : "s");
      result.warnings.push_back(line.str());
    }
  };
  warn(m["ik_clamped_ticks"],
       "the tool goal was out of the arm's reach (goal reset to the reachable)");
  warn(m["platform_singular_ticks"],
       "the preferred point was on the wheel axis (platform stopped)");
  warn(static_cast<double>(r.input_rejected), "a control law rejected a non-finite input");
  warn(static_cast<double>(r.odometry_jump), "odometry jumped more than plausible");
  warn(static_cast<double>(r.pref_offset_clamped), "the preferred point's offset hit its limit");
  const double path = m["tcp_guided_path_length_m"];
  m["lateral_per_tool_path"] = path > 0 ? std::abs(m["base_lateral_displacement_m"]) / path : 0.0;
  for (const auto& seg : c.s.operator_.segments) {
    if (seg.shape == scenario::OperatorShape::kSideways)
      m["sideways_goal_error_m"] = m["base_lateral_displacement_m"] - seg.lateral_goal_m;
  }
}

}  // namespace

RunResult Run(const Scenario& s, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  CheckExpectationMetrics(s);  // a misspelled metric fails before the run, not after it
  RunComponents c(s);          // bad input fails here, before any output is written
  RunFiles files = OpenOutputs(s, options, c.sim);
  MetricsAccumulator metrics(s, c.sim, c.base_init_W);
  LoopState st;
  st.ft_reading_S = c.ft_sensor->Measure(c.sim.FtIdeal_S());
  // Not given to the controllers: a reading from before the physics ran (issue 20).
  st.control = c.controller->Initial();
  c.limiter->Reset();
  RunResult result;
  Record(c, 0, st, files, options);

  const RunClock& clock = c.clock;
  std::int64_t tick = 0;
  for (; tick < clock.total_ticks; ++tick) {
    if (ApplyEvents(c, tick)) break;
    if (tick % clock.control_ticks == 0 && !st.safety_stopped) {
      SkillStatus status = ControlTick(c, tick, st, metrics, options);
      if (status.ok() && !c.head_scan_failure.empty())
        status = SkillStatus::Fail(c.head_scan_failure);
      if (!status.ok()) {
        result.failure = status.failure;
        break;
      }
      if (options.on_progress) options.on_progress(clock.t_s(tick), s.duration_s);
    }
    DeliverLateGoal(c, tick, st, metrics);
    StepPhysics(c, tick, st, options);
    const auto& health = c.monitor->Check(c.sim.data(), clock.t_s(tick + 1));
    if (!health.ok) {
      std::ostringstream why;
      why << "physics became unstable at t = " << health.time_s << " s: " << health.cause;
      result.failure = why.str();
      ++tick;
      break;
    }
    const std::int64_t now = tick + 1;
    ReadSensors(c, now, st, metrics);
    const std::string violation = CheckSafety(c, now, st);
    Record(c, now, st, files, options);
    if (!violation.empty()) {
      result.failure = violation;
      tick = now;
      break;
    }
    // The goal error is the controllers': periods under a skill do not count.
    if (now % clock.control_ticks == 0 && !st.skill_has_arm)
      metrics.OnControlPeriodEnd(c.sim, c.odometry->pose(), st.control);
    if (clock.stop_after_done_ticks >= 0 && st.operator_done_tick >= 0 &&
        now >= st.operator_done_tick + clock.stop_after_done_ticks) {
      tick = now;
      break;
    }
    if (options.stop_requested && options.stop_requested()) {
      std::ostringstream why;
      why << "stopped by the caller at t = " << clock.t_s(now) << " s";
      result.failure = why.str();
      tick = now;
      break;
    }
  }

  result.steps = static_cast<long>(tick);
  result.sim_time_s = clock.t_s(tick);
  // A teaching run that taught nothing has no result to write (and must not pass for one).
  if (result.failure.empty() && c.teach) result.failure = c.teach->Problem();
  result.complete = result.failure.empty();
  result.metrics = metrics.Finish(c.sim, c.odometry->pose(), *c.controller);
  result.warnings = metrics.warnings();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  AddRunMetrics(c, st, result);
  result.expectations = EvaluateExpectations(s.expect, result.metrics);
  result.skipped_expectations = options.skipped_expectations;
  result.skipped_reason = options.skipped_reason;
  result.passed = result.complete;
  for (const auto& e : result.expectations) result.passed = result.passed && e.passed;

  // The hand-over's sound beside the trajectory (temporary name, then renamed), before the
  // recorder finishes: it muxes the file into the video.
  // The taught motion and the object's model beside the trajectory (the teaching run's product).
  if (options.write_outputs && c.teach && result.complete)
    c.teach->WriteOutputs(options.out_dir, s.source_file);
  if (options.write_outputs && c.replay) c.replay->WriteOutputs(options.out_dir);
  if (options.write_outputs) {
    for (const auto& rec : c.scan_records) {
      const fs::path ply = fs::path(options.out_dir) / rec.info.cloud_file;
      perception::WritePly(ply.string(), rec.cloud_W);
      perception::WriteScanInfo(fs::path(ply).replace_extension(".json").string(), rec.info);
    }
  }
  if (options.write_outputs && c.handover)
    c.handover->audio_track().WriteWav((fs::path(options.out_dir) / "audio.wav").string(),
                                       std::max(result.sim_time_s, c.clock.dt_s));
  if (options.on_finish) options.on_finish(result.complete);
  if (options.write_outputs) {
    // Every file written in full first, then the renames, the summary last: a write that fails
    // (a full disk) leaves only temporaries, which the writers remove; the summary marks a run
    // whose files are all there. A failed run's trajectory is kept under a name that cannot pass
    // for a complete one.
    const std::string summary = (fs::path(options.out_dir) / "summary.json").string();
    files.trajectory->Close();
    if (files.state) files.state->Close();
    WriteTemporary(summary, SummaryJson(s, result));
    files.trajectory->Commit(
        result.complete ? "" : (fs::path(options.out_dir) / "trajectory.partial.csv").string());
    if (files.state) files.state->Commit();
    CommitTemporary(summary);
  }
  return result;
}

}  // namespace clever::runner
