#include "clever/runner/runner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "clever/calibration/online_payload_estimator.h"
#include "clever/core/error.h"
#include "clever/runner/metrics.h"
#include "clever/runner/mobile_manipulator.h"
#include "clever/runner/operator_builder.h"
#include "clever/runner/trajectory_log.h"
#include "clever/scenario/scenario_fields.h"
#include "clever/scenario/scenario_loader.h"
#include "clever/sensors/ft_sensor_model.h"
#include "clever/sensors/platform_velocity_limiter.h"
#include "clever/sensors/wheel_kinematics.h"
#include "clever/sensors/wheel_odometry.h"
#include "clever/sim/arm_bridge.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/stability_monitor.h"
#include "clever/sim/state_file.h"
#include "clever/skills/calibration_skill.h"

namespace clever::runner {

namespace fs = std::filesystem;
using scenario::Scenario;

namespace {

std::int64_t ToTicks(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

double Yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

std::vector<skills::ArmVector> PoseOffsets(const std::vector<std::vector<double>>& lists,
                                           const std::vector<skills::ArmVector>& defaults,
                                           const std::string& source, const std::string& key) {
  if (lists.empty()) return defaults;
  std::vector<skills::ArmVector> out;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    const auto& l = lists[i];
    const std::string path = key + "." + std::to_string(i);
    if (l.size() != static_cast<std::size_t>(skills::kArmJoints))
      throw InputError(source, 0, path,
                       "expected 7 joint offsets, got " + std::to_string(l.size()));
    skills::ArmVector q;
    for (int j = 0; j < skills::kArmJoints; ++j) {
      const double x = l[static_cast<std::size_t>(j)];
      if (!(std::abs(x) <= 3.0))
        throw InputError(source, 0, path, "offsets must be in [-3, 3] rad");
      q[j] = x;
    }
    out.push_back(q);
  }
  return out;
}

// One calibration's outcome and its truth, for the summary metrics.
struct CalibrationRecord {
  bool ran = false;
  skills::CalibrationReport report;
  sim::DistalMassTruth truth;
  bool payload_carried = false;
};

// The body's position in S; a payload body counts as carried by a calibration when this stayed
// within 5 mm from the calibration's start to its solve.
Eigen::Vector3d BodyInSensorFrame(const sim::CleverSim& sim, int body) {
  const double* x = sim.data()->xpos + 3 * body;
  return sim.X_WS().inverse() * Eigen::Vector3d(x[0], x[1], x[2]);
}

void AddCalibrationMetrics(const std::string& prefix, const CalibrationRecord& r, double dt,
                           std::map<std::string, double>& m) {
  const auto& rep = r.report;
  const auto& e = rep.result.estimate;
  m[prefix + "_mass_kg"] = e.mass_kg;
  m[prefix + "_mass_true_kg"] = r.truth.mass_kg;
  m[prefix + "_mass_error_kg"] = std::abs(e.mass_kg - r.truth.mass_kg);
  m[prefix + "_com_error_m"] = (e.com_S_m - r.truth.com_S_m).norm();
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    m[prefix + "_com_" + axes[i] + "_m"] = e.com_S_m[i];
    m[prefix + "_com_true_" + axes[i] + "_m"] = r.truth.com_S_m[i];
  }
  m[prefix + "_force_residual_N"] = rep.result.rms_force_residual_N;
  m[prefix + "_torque_residual_Nm"] = rep.result.rms_torque_residual_Nm;
  m[prefix + "_condition_force"] = rep.result.force_condition_number;
  m[prefix + "_condition_torque"] = rep.result.torque_condition_number;
  m[prefix + "_poses"] = static_cast<double>(rep.samples.size());
  m[prefix + "_time_s"] = static_cast<double>(rep.solve_tick - rep.start_tick) * dt;
  m[prefix + "_total_time_s"] =
      rep.done_tick >= 0 ? static_cast<double>(rep.done_tick - rep.start_tick) * dt : -1.0;
  m[prefix + "_payload_carried"] = r.payload_carried ? 1.0 : 0.0;
}

}  // namespace

std::vector<ExpectationResult> EvaluateExpectations(
    const std::vector<scenario::Expectation>& expect,
    const std::map<std::string, double>& metrics) {
  std::vector<ExpectationResult> out;
  for (const auto& e : expect) {
    ExpectationResult r;
    r.expectation = e;
    const auto it = metrics.find(e.metric);
    r.found = it != metrics.end();
    if (r.found) {
      r.value = it->second;
      switch (e.op) {
        case scenario::CompareOp::kLess:
          r.passed = r.value < e.value;
          break;
        case scenario::CompareOp::kLessEqual:
          r.passed = r.value <= e.value;
          break;
        case scenario::CompareOp::kGreater:
          r.passed = r.value > e.value;
          break;
        case scenario::CompareOp::kGreaterEqual:
          r.passed = r.value >= e.value;
          break;
        case scenario::CompareOp::kNear:
          r.passed = std::abs(r.value - e.value) <= e.tolerance;
          break;
      }
    }
    out.push_back(r);
  }
  return out;
}

RunResult Run(const Scenario& s, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;

  // --- set-up: everything that can fail on bad input fails here, before any output is written ---
  sim::CleverSim sim(s.model_path, s.timestep_s);
  const double dt = s.timestep_s;
  const std::int64_t control_ticks = ToTicks(1.0 / s.control.f_c_hz, dt);
  const std::int64_t total_ticks = ToTicks(s.duration_s, dt);
  const std::int64_t log_ticks =
      s.logging.rate_hz > 0 ? std::max<std::int64_t>(1, ToTicks(1.0 / s.logging.rate_hz, dt))
                            : control_ticks;
  const std::int64_t state_ticks =
      std::max<std::int64_t>(1, ToTicks(1.0 / s.logging.state_rate_hz, dt));

  sim::ArmVector q_init = sim.HomeArmQ();
  if (!s.initial.arm_q_rad.empty()) {
    for (int i = 0; i < sim::kArmDof; ++i)
      q_init[i] = s.initial.arm_q_rad[static_cast<std::size_t>(i)];
  }
  const Pose2 base_init{s.initial.base_x_m, s.initial.base_y_m, s.initial.base_yaw_rad};
  sim.Reset(base_init, &q_init);
  sim.SetGripperOpening(s.initial.gripper_opening_m);

  const auto& geo = sim.geometry();
  sim::ArmBridgeParams abp;
  abp.q_min_rad = geo.q_min_rad;
  abp.q_max_rad = geo.q_max_rad;
  abp.qd_max_radps = s.arm_bridge.qd_max_radps;
  abp.limit_margin_rad = s.arm_bridge.limit_margin_rad;
  abp.policy = s.arm_bridge.limit_policy == scenario::LimitPolicyChoice::kClamp
                   ? sim::LimitPolicy::kClamp
                   : sim::LimitPolicy::kRefuse;
  abp.tick_period_s = dt;
  sim::ArmBridge arm_bridge(abp, q_init);

  sensors::WheelKinematics::Params wkp;
  wkp.wheel_radius_m = geo.wheel_radius_m;
  wkp.track_m = geo.track_m;
  const sensors::WheelKinematics wheels(wkp);
  sensors::PlatformVelocityLimiter::Params plp;
  plp.max_v_lin_mps = s.platform.max_v_lin_mps;
  plp.max_v_rot_radps = s.platform.max_v_rot_radps;
  plp.max_a_lin_mps2 = s.platform.max_a_lin_mps2;
  plp.max_a_rot_radps2 = s.platform.max_a_rot_radps2;
  plp.tick_period_s = static_cast<double>(control_ticks) * dt;
  sensors::PlatformVelocityLimiter limiter(plp);

  sensors::WheelOdometry::Params odp;
  odp.wheel_radius_m = geo.wheel_radius_m;
  odp.track_m = geo.track_m;
  odp.left_scale = s.sensors.odometry.left_scale;
  odp.right_scale = s.sensors.odometry.right_scale;
  odp.encoder_resolution_rad = s.sensors.odometry.encoder_resolution_rad;
  odp.update_period_s = dt;
  sensors::WheelOdometry odometry(odp, base_init);
  {
    const auto enc = sim.WheelEncoders_rad();
    odometry.Update(enc[0], enc[1]);  // latch the initial encoder readings
  }

  sensors::FtSensorModel::Params ftp = s.sensors.ft;
  ftp.sample_rate_hz = 1.0 / dt;
  ftp.Validate();
  sensors::FtSensorModel ft_sensor(ftp, Rng(s.seed, "ft_noise"));

  auto op = BuildOperator(s, dt);
  MobileManipulator controller(s, sim, q_init);
  // The arm's servos are given the payload model as load data, less the arm's own distal bodies
  // (whose weight they already feed forward).
  const sim::DistalMassTruth arm_own_distal = sim.DistalMass("");
  const auto give_load_data = [&](const calibration::PayloadParams& p) {
    if (!s.arm_bridge.load_feed_forward) return;
    sim::DistalMassTruth total;
    total.mass_kg = p.mass_kg;
    total.com_S_m = p.com_S_m;
    sim.SetCarriedLoad(sim::LoadBeyond(total, arm_own_distal));
  };
  give_load_data(controller.payload());

  sim::StabilityParams stp;
  stp.max_kinetic_energy_J = s.stability.max_kinetic_energy_J;
  stp.max_penetration_m = s.stability.max_penetration_m;
  sim::StabilityMonitor monitor(sim.model(), stp);

  // Payload calibration: the skill (source skill, recalibrate events) and the on-line estimator.
  const auto& cs = s.calibration;
  const bool has_recalibrate = std::any_of(
      s.events.begin(), s.events.end(),
      [](const scenario::Event& e) { return e.action == scenario::EventAction::kRecalibrate; });
  std::optional<skills::CalibrationSkill> skill;
  int payload_body = -1;
  // Configuration errors of the skill are bad input of the scenario file.
  try {
    if (!cs.payload_body.empty()) payload_body = sim.BodyId(cs.payload_body);
  } catch (const InputError& e) {
    throw InputError(s.source_file, 0, "calibration.payload_body", e.what());
  }
  try {
    if (cs.source == scenario::CalibrationSource::kSkill || has_recalibrate) {
      skills::CalibrationSkillParams cp;
      cp.dt_s = dt;
      cp.f_c_hz = s.control.f_c_hz;
      cp.settle_s = cs.settle_s;
      cp.average_s = cs.average_s;
      cp.pose_offsets_rad =
          PoseOffsets(cs.pose_offsets_rad, skills::DefaultCalibrationPoseOffsets_rad(),
                      s.source_file, "calibration.pose_offsets_rad");
      cp.mass_only_pose_offsets_rad =
          PoseOffsets(cs.mass_only_pose_offsets_rad, skills::DefaultMassOnlyPoseOffsets_rad(),
                      s.source_file, "calibration.mass_only_pose_offsets_rad");
      cp.q_min_rad = geo.q_min_rad;
      cp.q_max_rad = geo.q_max_rad;
      // The skill's goals must pass the bridge unclamped.
      cp.qd_max_radps = cp.qd_max_radps.cwiseMin(s.arm_bridge.qd_max_radps);
      cp.limit_margin_rad = std::max(cp.limit_margin_rad, s.arm_bridge.limit_margin_rad);
      skill.emplace(cp);
    }
    if (!cs.recalibrate_home_offset_rad.empty() &&
        cs.recalibrate_home_offset_rad.size() != static_cast<std::size_t>(skills::kArmJoints))
      throw InputError(s.source_file, 0, "calibration.recalibrate_home_offset_rad",
                       "expected 7 joint offsets or none");
  } catch (const InputError& e) {
    if (!e.key().empty()) throw;
    throw InputError(s.source_file, 0, "calibration", e.what());
  }
  calibration::OnlinePayloadEstimator::Params opp;
  opp.force_noise_sd_N = std::max(s.sensors.ft.noise_force_N, 0.05);
  opp.torque_noise_sd_Nm = std::max(s.sensors.ft.noise_torque_Nm, 0.002);
  std::optional<calibration::OnlinePayloadEstimator> online;
  const std::int64_t wdot_ticks = std::max<std::int64_t>(1, ToTicks(0.05, dt));
  std::vector<Eigen::Vector3d> w_history(static_cast<std::size_t>(wdot_ticks),
                                         Eigen::Vector3d::Zero());
  CalibrationRecord full_cal, re_cal;
  long recalibrations = 0;
  bool recalibrate_pending = false;
  bool skill_outcome_handled = true;
  Eigen::Vector3d payload_in_S_at_start = Eigen::Vector3d::Zero();
  double user_max_force_no_contact_N = 0.0, user_max_torque_no_contact_Nm = 0.0;
  bool skill_had_period = false;  // the control period just ended was under the skill

  // Events and open-loop scripts as tick ranges.
  struct TickEvent {
    std::int64_t tick;
    scenario::Event event;
  };
  std::vector<TickEvent> events;
  for (const auto& e : s.events) events.push_back({ToTicks(e.at_s, dt), e});

  // --- outputs ---
  std::unique_ptr<TrajectoryWriter> traj;
  std::unique_ptr<sim::StateFileWriter> state_file;
  if (options.write_outputs) {
    fs::create_directories(options.out_dir);
    // Outputs of an earlier run in the same directory must not pass for this run's.
    for (const char* f :
         {"trajectory.csv", "trajectory.partial.csv", "summary.json", "scenario.resolved.yaml",
          "state.bin", "video.mp4", "plot_xy.png", "plot_xy.svg", "plot_wrench.png",
          "plot_wrench.svg", "plot_kappa.png", "plot_kappa.svg"}) {
      fs::remove(fs::path(options.out_dir) / f);
    }
    WriteFileAtomically((fs::path(options.out_dir) / "scenario.resolved.yaml").string(),
                        scenario::ToResolvedYaml(s));
    traj =
        std::make_unique<TrajectoryWriter>((fs::path(options.out_dir) / "trajectory.csv").string());
    if (s.logging.state_file) {
      state_file = std::make_unique<sim::StateFileWriter>(
          (fs::path(options.out_dir) / "state.bin").string(), sim.model());
    }
  }

  MetricsAccumulator metrics(s, sim, base_init);
  TrajectoryRow row;
  Wrench ft_reading_S = ft_sensor.Measure(sim.FtIdeal_S());
  ControlOutput ctrl_out = controller.Initial();
  limiter.Reset();
  bool stop_requested = false;
  std::int64_t tick = 0;
  sensors::WheelRates wheel_rate_cmd;
  std::array<double, 2> wheel_angle_ref = sim.WheelEncoders_rad();
  constexpr double kWheelPositionGain_per_s = 20.0;
  double operator_done_time_s =
      -1.0;  // when a closed-loop operator (lead, sideways) reached its goal

  auto log_row = [&](std::int64_t k) {
    row.Clear();
    const Pose2 odo = odometry.pose();
    const Pose2 truth = sim.BaseTruePose_W();
    const Transform X_WT = sim.X_WTcp();
    const sim::ArmVector q = sim.ArmQ_rad();
    const sim::ArmVector q_goal = arm_bridge.goal();
    row.Set(Column("t"), static_cast<double>(k) * dt);
    row.Set(Column("base_x"), odo.x_m);
    row.Set(Column("base_y"), odo.y_m);
    row.Set(Column("base_yaw"), odo.phi_rad);
    row.Set(Column("base_true_x"), truth.x_m);
    row.Set(Column("base_true_y"), truth.y_m);
    row.Set(Column("base_true_yaw"), truth.phi_rad);
    row.Set(Column("tcp_x"), X_WT.p.x());
    row.Set(Column("tcp_y"), X_WT.p.y());
    row.Set(Column("tcp_z"), X_WT.p.z());
    row.Set(Column("tcp_yaw"), Yaw(X_WT.R));
    row.Set(Column("tcp_goal_x"), ctrl_out.tcp_goal_W.x());
    row.Set(Column("tcp_goal_y"), ctrl_out.tcp_goal_W.y());
    row.Set(Column("tcp_goal_z"), ctrl_out.tcp_goal_W.z());
    row.Set(Column("pref_x"), ctrl_out.pref_W.x());
    row.Set(Column("pref_y"), ctrl_out.pref_W.y());
    for (int i = 0; i < sim::kArmDof; ++i) {
      row.Set(Column("q1") + i, q[i]);
      row.Set(Column("q1_goal") + i, q_goal[i]);
    }
    for (int i = 0; i < 3; ++i) {
      row.Set(Column("ft_fx") + i, ft_reading_S.force_N[i]);
      row.Set(Column("ft_tx") + i, ft_reading_S.torque_Nm[i]);
      row.Set(Column("user_fx") + i, ctrl_out.user_P.force_N[i]);
      row.Set(Column("user_mx") + i, ctrl_out.user_P.torque_Nm[i]);
    }
    const Wrench& op_P = op->last_wrench_P();
    for (int i = 0; i < 3; ++i) {
      row.Set(Column("op_fx") + i, op_P.force_N[i]);
      row.Set(Column("op_mx") + i, op_P.torque_Nm[i]);
    }
    row.Set(Column("v_lin"), ctrl_out.v_lin_mps);
    row.Set(Column("v_rot"), ctrl_out.v_rot_radps);
    row.Set(Column("kappa"), ctrl_out.kappa);
    row.Set(Column("gripper_width"), 2.0 * sim.GripperOpening_m());
    row.Set(Column("tone_hz"), 0.0);
    row.Set(Column("mode"), static_cast<double>(ctrl_out.mode));
    if (traj) traj->Write(row);
  };

  auto emit_frame = [&](std::int64_t k) {
    if (!options.on_frame || options.frame_period_ticks <= 0 || k % options.frame_period_ticks != 0)
      return;
    FrameContext f;
    f.tick = k;
    f.t_s = static_cast<double>(k) * dt;
    f.model = sim.model();
    f.data = sim.data();
    f.control = &ctrl_out;
    f.operator_W = op->last_wrench_W();
    f.odometry_W = odometry.pose();
    options.on_frame(f);
  };

  if (traj) log_row(0);
  if (state_file) state_file->Append(sim.data());
  emit_frame(0);

  for (tick = 0; tick < total_ticks && !stop_requested; ++tick) {
    // Events due at this tick.
    for (const auto& e : events) {
      if (e.tick != tick) continue;
      switch (e.event.action) {
        case scenario::EventAction::kCloseGripper:
          sim.SetGripperOpening(0.0);
          break;
        case scenario::EventAction::kOpenGripper:
          sim.SetGripperOpening(geo.gripper_max_opening_m);
          break;
        case scenario::EventAction::kSetGripper:
          sim.SetGripperOpening(e.event.value);
          break;
        case scenario::EventAction::kStop:
          stop_requested = true;
          break;
        case scenario::EventAction::kRecalibrate:
          recalibrate_pending = true;
          break;
      }
      if (online && e.event.action != scenario::EventAction::kStop &&
          e.event.action != scenario::EventAction::kRecalibrate)
        online->ResetCovariance();  // a grasp or release changes the payload
    }
    if (stop_requested) break;

    // Controllers run on whole control periods.
    if (tick % control_ticks == 0) {
      ControlInput in;
      in.tick = tick;
      in.t_s = static_cast<double>(tick) * dt;
      in.p_W = odometry.pose();
      in.ft_S = ft_reading_S;
      in.q = sim.ArmQ_rad();
      in.q_goal_prev = arm_bridge.goal();
      if (skill && tick == 0 && cs.source == scenario::CalibrationSource::kSkill) {
        const auto r = skill->Start(tick, sim.ArmQ_rad(), q_init);
        if (!r.started) {
          result.failure = "calibration could not start: " + r.message;
          break;
        }
        skill_outcome_handled = false;
        if (payload_body >= 0) payload_in_S_at_start = BodyInSensorFrame(sim, payload_body);
      }
      if (skill && recalibrate_pending && !skill->active()) {
        recalibrate_pending = false;
        // Back to where the controllers had the arm; the bias of the current payload model kept.
        skills::ArmVector recal_home = arm_bridge.goal();
        for (std::size_t j = 0; j < cs.recalibrate_home_offset_rad.size(); ++j)
          recal_home[static_cast<int>(j)] += cs.recalibrate_home_offset_rad[j];
        const auto r = skill->StartMassOnly(tick, sim.ArmQ_rad(), recal_home,
                                            calibration::BiasOf(controller.payload()));
        if (!r.started) {
          result.failure =
              "recalibration could not start at t = " + std::to_string(in.t_s) + " s: " + r.message;
          break;
        }
        skill_outcome_handled = false;
        if (payload_body >= 0) payload_in_S_at_start = BodyInSensorFrame(sim, payload_body);
      }
      if (skill_had_period && skill && skill->done()) controller.ResumeAt(in, arm_bridge.goal());
      skill_had_period = skill && skill->active();
      if (skill_had_period) {
        ctrl_out = controller.StepCalibration(in);
        ctrl_out.q_goal = skill->Goal(tick, in.q);
        const auto& rep = skill->report();
        if (skill->done()) {
          for (CalibrationRecord* r : {&full_cal, &re_cal}) {
            if (r->ran && r->report.start_tick == rep.start_tick)
              r->report.done_tick = rep.done_tick;
          }
        }
        if (!skill_outcome_handled && rep.outcome != skills::CalibrationOutcome::kNone) {
          skill_outcome_handled = true;
          const bool full = rep.mode == skills::CalibrationMode::kFull;
          if (rep.outcome != skills::CalibrationOutcome::kSucceeded) {
            std::ostringstream why;
            why << (full ? "calibration " : "recalibration ") << skills::ToString(rep.outcome)
                << " at t = " << in.t_s << " s: " << rep.message;
            result.failure = why.str();
            break;
          }
          CalibrationRecord& rec = full ? full_cal : re_cal;
          rec.ran = true;
          rec.report = rep;
          rec.payload_carried =
              payload_body >= 0 &&
              (BodyInSensorFrame(sim, payload_body) - payload_in_S_at_start).norm() < 5e-3;
          rec.truth = sim.DistalMass(rec.payload_carried ? cs.payload_body : "");
          if (!full) ++recalibrations;
          controller.SetPayload(rep.result.estimate);
          give_load_data(rep.result.estimate);
          if (cs.online) {
            if (online) {
              online->Reset(rep.result.estimate);
            } else {
              online.emplace(opp, rep.result.estimate);
            }
          }
        }
      } else {
        if (cs.online && !online && cs.source != scenario::CalibrationSource::kSkill)
          online.emplace(opp, controller.payload());
        if (online) {
          controller.SetPayload(online->Estimate());
          give_load_data(online->Estimate());
        }
        ctrl_out = controller.Step(in);
        if (!op->active()) {
          user_max_force_no_contact_N =
              std::max(user_max_force_no_contact_N, ctrl_out.user_P.force_N.norm());
          user_max_torque_no_contact_Nm =
              std::max(user_max_torque_no_contact_Nm, ctrl_out.user_P.torque_Nm.norm());
        }
      }
      const auto cmd = arm_bridge.Command(ctrl_out.q_goal, tick, control_ticks);
      metrics.OnArmCommand(cmd);
      const sensors::PlatformVelocity v = limiter.Limit({ctrl_out.v_lin_mps, ctrl_out.v_rot_radps});
      metrics.OnPlatformCommand(ctrl_out, limiter.status().any());
      ctrl_out.v_lin_mps = v.v_lin_mps;
      ctrl_out.v_rot_radps = v.v_rot_radps;
      wheel_rate_cmd = wheels.ToWheelRates(v);
    }
    // The wheel servos follow the integrated wheel angle of the command (velocity feed-forward plus
    // a position loop), so a standing platform holds its place against a push like a braked drive.
    {
      const auto enc = sim.WheelEncoders_rad();
      wheel_angle_ref[0] += wheel_rate_cmd.left_radps * dt;
      wheel_angle_ref[1] += wheel_rate_cmd.right_radps * dt;
      sim.SetWheelVelocities(
          wheel_rate_cmd.left_radps + kWheelPositionGain_per_s * (wheel_angle_ref[0] - enc[0]),
          wheel_rate_cmd.right_radps + kWheelPositionGain_per_s * (wheel_angle_ref[1] - enc[1]));
    }

    // The operator's hand, every physics tick.
    op::Observation obs;
    obs.X_W_tcp = sim.X_WTcp();
    obs.v_tcp_W = sim.TcpLinearVelocity_W();
    obs.w_tcp_W = sim.TcpAngularVelocity_W();
    obs.platform_W = sim.BaseTruePose_W();
    const Wrench hand_W = op->Step(tick, obs);
    if (operator_done_time_s < 0 && op->lead_done())
      operator_done_time_s = static_cast<double>(tick) * dt;
    sim.SetTcpWrench_W(hand_W.force_N, hand_W.torque_Nm);

    sim.SetArmGoal(arm_bridge.Setpoint(tick + 1));
    sim.SetArmGoalVelocity(arm_bridge.SetpointVelocity(tick));
    sim.Step();

    const auto& st = monitor.Check(sim.data());
    if (!st.ok) {
      std::ostringstream why;
      why << "physics became unstable at t = " << st.time_s << " s: " << st.cause;
      result.failure = why.str();
      ++tick;
      break;
    }

    const auto enc = sim.WheelEncoders_rad();
    odometry.Update(enc[0], enc[1]);
    ft_reading_S = ft_sensor.Measure(sim.FtIdeal_S());
    metrics.OnStep(sim, odometry.pose(), ft_sensor.saturated(), hand_W);
    if (skill && skill->active()) skill->Sample(tick + 1, sim.X_WS().R, ft_reading_S);
    if (online) {
      const Eigen::Vector3d w = sim.TcpAngularVelocity_W();
      Eigen::Vector3d& w_old = w_history[static_cast<std::size_t>(tick % wdot_ticks)];
      calibration::OnlinePayloadSample sample;
      sample.R_WS = sim.X_WS().R;
      sample.reading_S = ft_reading_S;
      sample.w_WS_radps = w;
      sample.wdot_WS_radps2 = (w - w_old) / (static_cast<double>(wdot_ticks) * dt);
      w_old = w;
      if (!(skill && skill->active())) online->Update(sample, op->active());
    }

    const std::int64_t done = tick + 1;
    if (done % log_ticks == 0 && traj) log_row(done);
    if (state_file && done % state_ticks == 0) state_file->Append(sim.data());
    emit_frame(done);
    // The goal error is the controllers': periods under the calibration skill do not count.
    if (done % control_ticks == 0 && !skill_had_period)
      metrics.OnControlPeriodEnd(sim, odometry.pose(), ctrl_out);
  }

  // The reports were copied at the solve; the last job's return home may have completed since.
  if (skill && skill->done()) {
    for (CalibrationRecord* r : {&full_cal, &re_cal}) {
      if (r->ran && r->report.start_tick == skill->report().start_tick)
        r->report.done_tick = skill->report().done_tick;
    }
  }
  result.steps = static_cast<long>(tick);
  result.sim_time_s = static_cast<double>(tick) * dt;
  result.complete = result.failure.empty();
  result.metrics = metrics.Finish(sim, odometry.pose(), controller);
  result.warnings = metrics.warnings();
  const auto wall_end = std::chrono::steady_clock::now();
  result.wall_time_s = std::chrono::duration<double>(wall_end - wall_start).count();
  result.metrics["sim_time_s"] = result.sim_time_s;
  result.metrics["operator_done_time_s"] = operator_done_time_s;
  // Where a lead ends, how far the tool is from its last waypoint (position and heading).
  for (const auto& seg : s.operator_.segments) {
    if (seg.shape != scenario::OperatorShape::kLead || seg.waypoints.empty()) continue;
    const auto& w = seg.waypoints.back();
    const Transform X_WT = sim.X_WTcp();
    result.metrics["lead_final_position_error_m"] =
        (X_WT.p - Eigen::Vector3d(w[0], w[1], w[2])).norm();
    result.metrics["lead_final_yaw_error_rad"] = std::abs(WrapAngle(Yaw(X_WT.R) - w[3]));
  }
  result.metrics["user_max_force_no_contact_N"] = user_max_force_no_contact_N;
  result.metrics["user_max_torque_no_contact_Nm"] = user_max_torque_no_contact_Nm;
  if (full_cal.ran) {
    AddCalibrationMetrics("calibration", full_cal, dt, result.metrics);
    const auto& e = full_cal.report.result.estimate;
    result.metrics["calibration_bias_force_error_N"] =
        (e.f_bias_N - s.sensors.ft.bias_force_N).norm();
    result.metrics["calibration_bias_torque_error_Nm"] =
        (e.t_bias_Nm - s.sensors.ft.bias_torque_Nm).norm();
  }
  if (re_cal.ran) AddCalibrationMetrics("recalibration", re_cal, dt, result.metrics);
  if (has_recalibrate) result.metrics["recalibrations"] = static_cast<double>(recalibrations);
  if (online) {
    const calibration::PayloadParams e = online->Estimate();
    const bool carried =
        payload_body >= 0 &&
        (re_cal.ran ? re_cal.payload_carried : (!full_cal.ran || full_cal.payload_carried));
    const sim::DistalMassTruth truth = sim.DistalMass(carried ? cs.payload_body : "");
    result.metrics["online_payload_mass_kg"] = e.mass_kg;
    result.metrics["online_payload_mass_error_kg"] = std::abs(e.mass_kg - truth.mass_kg);
    result.metrics["online_payload_com_error_m"] = (e.com_S_m - truth.com_S_m).norm();
    result.metrics["online_payload_updates"] = static_cast<double>(online->state().updates);
    result.metrics["online_payload_refused"] = static_cast<double>(online->state().refused);
  }
  {
    const double path = result.metrics["tcp_path_length_m"];
    result.metrics["lateral_per_tool_path"] =
        path > 0 ? std::abs(result.metrics["base_lateral_displacement_m"]) / path : 0.0;
  }
  result.expectations = EvaluateExpectations(s.expect, result.metrics);
  result.passed = result.complete;
  for (const auto& e : result.expectations) result.passed = result.passed && e.passed;

  if (options.on_finish) options.on_finish(result.complete);
  if (options.write_outputs) {
    // A failed run's trajectory is kept under a name that cannot pass for a complete one.
    traj->Finish(result.complete ? ""
                                 : (fs::path(options.out_dir) / "trajectory.partial.csv").string());
    if (state_file) state_file->Finish();
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["scenario_file"] = s.source_file;
    j["model"] = s.model_path;
    j["seed"] = s.seed;
    j["complete"] = result.complete;
    j["passed"] = result.passed;
    j["failure"] = result.failure;
    j["sim_time_s"] = result.sim_time_s;
    j["wall_time_s"] = result.wall_time_s;
    j["real_time_factor"] = result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0;
    j["steps"] = result.steps;
    j["metrics"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : result.metrics) j["metrics"][k] = v;
    j["expectations"] = nlohmann::ordered_json::array();
    for (const auto& e : result.expectations) {
      nlohmann::ordered_json je;
      je["metric"] = e.expectation.metric;
      je["op"] = scenario::EnumToString(e.expectation.op);
      je["value"] = e.expectation.value;
      if (e.expectation.op == scenario::CompareOp::kNear) je["tolerance"] = e.expectation.tolerance;
      je["measured"] = e.found ? nlohmann::ordered_json(e.value) : nlohmann::ordered_json(nullptr);
      je["passed"] = e.passed;
      if (!e.found) je["error"] = "no such metric";
      j["expectations"].push_back(je);
    }
    j["warnings"] = result.warnings;
    WriteFileAtomically((fs::path(options.out_dir) / "summary.json").string(), j.dump(2) + "\n");
  }
  return result;
}

}  // namespace clever::runner
