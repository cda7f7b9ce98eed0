#include "clever/runner/runner.h"

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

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

namespace clever::runner {

namespace fs = std::filesystem;
using scenario::Scenario;

namespace {

std::int64_t ToTicks(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

double Yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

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

  sim::StabilityParams stp;
  stp.max_kinetic_energy_J = s.stability.max_kinetic_energy_J;
  stp.max_penetration_m = s.stability.max_penetration_m;
  sim::StabilityMonitor monitor(sim.model(), stp);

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
    for (const char* f : {"trajectory.csv", "trajectory.partial.csv", "summary.json",
                          "scenario.resolved.yaml", "state.bin"}) {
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
      }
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
      ctrl_out = controller.Step(in);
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

    const std::int64_t done = tick + 1;
    if (done % log_ticks == 0 && traj) log_row(done);
    if (state_file && done % state_ticks == 0) state_file->Append(sim.data());
    emit_frame(done);
    if (done % control_ticks == 0) metrics.OnControlPeriodEnd(sim, odometry.pose(), ctrl_out);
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
