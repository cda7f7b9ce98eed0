#include "run_components.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/core/ticks.h"
#include "clever/runner/calibration_coordinator.h"
#include "clever/runner/operator_builder.h"

namespace clever::runner {

namespace {

sim::ArmVector InitialArm(const scenario::Scenario& s, const sim::CleverSim& sim) {
  sim::ArmVector q = sim.HomeArmQ();
  if (!s.initial.arm_q_rad.empty()) {
    for (int i = 0; i < sim::kArmDof; ++i) q[i] = s.initial.arm_q_rad[static_cast<std::size_t>(i)];
  }
  return q;
}

}  // namespace

RunClock RunClock::FromScenario(const scenario::Scenario& s) {
  RunClock c;
  c.dt_s = s.timestep_s;
  c.control_ticks = ToTicks(1.0 / s.control.f_c_hz, c.dt_s);
  c.total_ticks = ToTicks(s.duration_s, c.dt_s);
  c.log_ticks = s.logging.rate_hz > 0
                    ? std::max<std::int64_t>(1, ToTicks(1.0 / s.logging.rate_hz, c.dt_s))
                    : c.control_ticks;
  c.state_ticks = std::max<std::int64_t>(1, ToTicks(1.0 / s.logging.state_rate_hz, c.dt_s));
  for (const auto& seg : s.operator_.segments) {
    if (seg.shape != scenario::OperatorShape::kSideways || seg.stop_after_done_s < 0) continue;
    const std::int64_t k = ToTicks(seg.stop_after_done_s, c.dt_s);
    c.stop_after_done_ticks =
        c.stop_after_done_ticks < 0 ? k : std::min(c.stop_after_done_ticks, k);
  }
  return c;
}

RunComponents::RunComponents(const scenario::Scenario& scen)
    : s(scen), clock(RunClock::FromScenario(scen)), sim(scen.model_path, scen.timestep_s) {
  const double dt = clock.dt_s;
  q_init = InitialArm(s, sim);
  base_init_W = Pose2{s.initial.base_x_m, s.initial.base_y_m, s.initial.base_yaw_rad};
  std::vector<sim::CleverSim::BodyPlacement> placements;
  for (std::size_t i = 0; i < s.initial.objects.size(); ++i) {
    const auto& o = s.initial.objects[i];
    try {
      (void)sim.BodyId(o.body);
    } catch (const InputError&) {
      throw InputError(s.source_file, 0, "initial.objects." + std::to_string(i) + ".body",
                       "the model '" + sim.model_path() + "' has no body '" + o.body + "'");
    }
    placements.push_back({o.body, o.x_m, o.y_m, o.yaw_deg * kPi / 180.0});
  }
  try {
    sim.Reset(base_init_W, &q_init, placements);
  } catch (const InputError& e) {
    throw InputError(s.source_file, 0, "initial.objects", e.what());
  }
  sim.SetGripperOpening(s.initial.gripper_opening_m);
  sim.SetWheelRateCommand(0.0, 0.0);  // the wheel servo holds the platform from the first tick

  const auto& geo = sim.geometry();
  sensors::ArmBridge::Params abp = s.arm_bridge.bridge;
  abp.q_min_rad = geo.q_min_rad;
  abp.q_max_rad = geo.q_max_rad;
  abp.tick_period_s = dt;
  arm_bridge = std::make_unique<sensors::ArmBridge>(abp, q_init);

  sensors::WheelKinematics::Params wkp;
  wkp.wheel_radius_m = geo.wheel_radius_m;
  wkp.track_m = geo.track_m;
  wheels = std::make_unique<sensors::WheelKinematics>(wkp);
  sensors::PlatformVelocityLimiter::Params plp = s.platform;
  plp.tick_period_s = static_cast<double>(clock.control_ticks) * dt;
  limiter = std::make_unique<sensors::PlatformVelocityLimiter>(plp);

  sensors::WheelOdometry::Params odp = s.sensors.odometry;
  odp.wheel_radius_m = geo.wheel_radius_m;
  odp.track_m = geo.track_m;
  odp.update_period_s = dt;
  odometry = std::make_unique<sensors::WheelOdometry>(odp, base_init_W);
  const auto enc = sim.WheelEncoders_rad();
  odometry->Update(enc[0], enc[1]);  // latch the initial encoder readings

  sensors::FtSensorModel::Params ftp = s.sensors.ft;
  ftp.sample_rate_hz = 1.0 / dt;
  ftp.Validate();
  ft_sensor = std::make_unique<sensors::FtSensorModel>(ftp, Rng(s.seed, "ft_noise"));

  op = BuildOperator(s, dt);
  controller = std::make_unique<MobileManipulator>(s, sim, q_init);
  // The arm's servos are given the payload model as load data, less the arm's own distal bodies
  // (whose weight they already feed forward).
  arm_own_distal_ = sim.DistalMass("");
  SetPayloadModel(controller->payload());

  sim::StabilityParams stp;
  stp.max_kinetic_energy_J = s.stability.max_kinetic_energy_J;
  stp.max_penetration_m = s.stability.max_penetration_m;
  monitor = std::make_unique<sim::StabilityMonitor>(sim.model(), stp);
  if (!s.faults.empty()) {
    safety::FaultInjector::Params fp;
    fp.faults = s.faults;
    try {
      faults = std::make_unique<safety::FaultInjector>(fp, Rng(s.seed, "fault_noise"));
    } catch (const InputError& e) {
      throw InputError(s.source_file, 0, e.key(), e.what());
    }
  }
  safety_monitor = std::make_unique<safety::SafetyMonitor>(s.safety.monitor, dt);
  envelope = std::make_unique<safety::SafetyEnvelope>(s.safety.envelope);

  std::vector<std::unique_ptr<Skill>> list;
  list.push_back(std::make_unique<CalibrationCoordinator>(s, sim, q_init));
  if (s.handover.enabled) {
    auto h = std::make_unique<HandoverCoordinator>(s, sim);
    handover = h.get();
    list.push_back(std::move(h));
    if (s.handover.worker.enabled) {
      op::ObjectHand::Params hp = s.handover.worker.hand;
      hp.dt_s = dt;
      hand_body = sim.BodyId(s.handover.object_body);
      hp.object_mass_kg = sim.model()->body_mass[hand_body];
      try {
        hand = std::make_unique<op::ObjectHand>(hp, s.seed);
      } catch (const InputError& e) {
        throw InputError(s.source_file, 0, "handover.worker." + e.key(), e.what());
      }
    }
    jaws_closed_m = sim.GripperOpening_m();
    handover_watch = std::make_unique<HandoverWatch>(s.handover, sim, *handover, hand.get(),
                                                     clock.control_ticks);
  }
  if (s.teach.enabled) {
    auto t = std::make_unique<TeachCoordinator>(s, sim);
    teach = t.get();
    list.push_back(std::move(t));
  }
  if (s.replay.enabled) {
    auto r = std::make_unique<ReplayCoordinator>(s, sim);
    replay = r.get();
    list.push_back(std::move(r));
  }
  skills = std::make_unique<SkillScheduler>(std::move(list));
  for (const auto& e : s.events) events.push_back({ToTicks(e.at_s, dt), e});
  if (!s.grasp.object_body.empty()) {
    object = std::make_unique<ObjectMetrics>(sim, s.grasp.object_body, s.source_file);
    object->OnStep(sim);
  }
}

void RunComponents::RequestHeadScan(const std::string& skill,
                                    const scenario::HeadScanSettings& scan) {
  if (head_scan_) {
    head_scan_failure =
        "skill " + skill + " asked for a head scan while " + head_scan_skill_ + "'s was running";
    return;
  }
  constexpr double kDeg = kPi / 180.0;
  sensors::LaserRangeModel::Params scanner;
  scanner.angular_resolution_deg = scan.resolution_deg;
  scanner.field_of_view_deg = scan.field_of_view_deg;
  sensors::HeadSweepPlan::Params sweep;
  sweep.start_rad = scan.tilt_start_deg * kDeg;
  sweep.end_rad = scan.tilt_end_deg * kDeg;
  sweep.step_per_line_rad = scan.tilt_step_deg * kDeg;
  sweep.line_period_s = scanner.LinePeriod_s();
  // Each scan of a run its own noise, all of them from the run's seed.
  const std::uint64_t seed = s.seed * 1000003ULL + static_cast<std::uint64_t>(head_scans);
  head_scan_seed_ = seed;
  head_scan_settings_ = scan;
  head_scan_ = std::make_unique<sim::HeadSweepRecorder>(
      sim, sensors::HeadSweepPlan::Create(sweep, clock.dt_s), scanner, seed);
  head_scan_skill_ = skill;
}

void RunComponents::HeadScanBeforeStep() {
  if (head_scan_) head_scan_->BeforeStep(&sim);
}

void RunComponents::HeadScanAfterStep() {
  if (!head_scan_) return;
  head_scan_->AfterStep(sim);
  if (!head_scan_->done()) return;
  const sim::HeadSweep& sweep = head_scan_->sweep();
  HeadScan scan;
  std::vector<Eigen::Vector3d> points_P;
  for (const sim::ScanLine& line : sweep.lines)
    points_P.insert(points_P.end(), line.points_P.begin(), line.points_P.end());
  scan.cloud_P = perception::PointCloud("P", std::move(points_P));
  if (!sweep.lines.empty()) {
    const sim::ScanLine& first = sweep.lines.front();
    const sim::ScanLine& last = sweep.lines.back();
    scan.X_PL_first = first.X_WP.inverse() * first.X_WL;
    scan.X_PL_last = last.X_WP.inverse() * last.X_WL;
    scan.viewpoint_P = scan.X_PL_first.p;
    scan.t_first_s = first.t_s;
    scan.t_last_s = last.t_s;
  }
  scan.lines = sweep.lines.size();
  // The record the run writes (scan.ply and its sidecar scan.json): the cloud in W as the robot
  // places it by odometry, and, for evaluation only, the true poses of the free bodies.
  {
    ScanRecord rec;
    rec.skill = head_scan_skill_;
    const Pose2 p_W = odometry->pose();
    Transform X_WP;
    X_WP.p = Eigen::Vector3d(p_W.x_m, p_W.y_m, 0.0);
    X_WP.R = Eigen::AngleAxisd(p_W.phi_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    rec.cloud_W = scan.cloud_P.Transformed(X_WP, "W");
    perception::ScanInfo& info = rec.info;
    info.cloud_file =
        head_scans == 0 ? "scan.ply" : "scan_" + std::to_string(head_scans + 1) + ".ply";
    info.frame = "W";
    info.points = rec.cloud_W.size();
    info.scene = sim.model_path();
    info.seed = head_scan_seed_;
    info.t_first_line_s = scan.t_first_s;
    info.t_last_line_s = scan.t_last_s;
    info.X_W_scanner_first = X_WP * scan.X_PL_first;
    info.X_W_scanner_last = X_WP * scan.X_PL_last;
    info.X_WP = X_WP;
    info.platform_pose_W = p_W;
    info.scanner = {{"field_of_view_deg", head_scan_settings_.field_of_view_deg},
                    {"angular_resolution_deg", head_scan_settings_.resolution_deg},
                    {"tilt_start_deg", head_scan_settings_.tilt_start_deg},
                    {"tilt_end_deg", head_scan_settings_.tilt_end_deg},
                    {"tilt_step_deg", head_scan_settings_.tilt_step_deg},
                    {"lines", static_cast<double>(scan.lines)}};
    info.X_W_objects = sim.FreeBodyPoses_W();
    for (const sim::ScanLine& line : sweep.lines) {
      info.line_t_s.push_back(line.t_s);
      info.line_points.push_back(line.points_P.size());
    }
    scan_records.push_back(std::move(rec));
  }
  const std::string skill = head_scan_skill_;
  head_scan_.reset();
  head_scan_skill_.clear();
  ++head_scans;
  // The truth at the scan's end, for the localisation metrics only (the skills never see it).
  if (teach && teach->truth_body() >= 0 && skill == teach->name())
    teach->SetTruthAtScan(sim.BodyPose_W(teach->truth_body()));
  if (replay && replay->truth_body() >= 0 && skill == replay->name())
    replay->SetTruthAtScan(sim.BodyPose_W(replay->truth_body()));
  skills->OnHeadScan(skill, scan, odometry->pose());
}

void RunComponents::SetPayloadModel(const calibration::PayloadParams& payload) {
  controller->SetPayload(payload);
  if (!s.arm_bridge.load_feed_forward) return;
  sim::DistalMassTruth total;
  total.mass_kg = payload.mass_kg;
  total.com_S_m = payload.com_S_m;
  sim.SetCarriedLoad(sim::LoadBeyond(total, arm_own_distal_));
}

}  // namespace clever::runner
