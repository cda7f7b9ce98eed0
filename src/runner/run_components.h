#pragma once
/// Everything one run is made of, built from a scenario: the physics adapter, the sensor models,
/// the bridges, the operator, the controllers and the skills, with the run's tick counts. Building
/// it is where bad input fails (clever::InputError), before any output is written.
#include <cstdint>
#include <memory>
#include <vector>

#include "clever/operator/object_hand.h"
#include "clever/operator/virtual_operator.h"
#include "clever/perception/scan_info.h"
#include "clever/runner/handover_coordinator.h"
#include "clever/runner/handover_watch.h"
#include "clever/runner/mobile_manipulator.h"
#include "clever/runner/object_metrics.h"
#include "clever/runner/replay_coordinator.h"
#include "clever/runner/skill_scheduler.h"
#include "clever/runner/teach_coordinator.h"
#include "clever/safety/fault_injector.h"
#include "clever/safety/safety_envelope.h"
#include "clever/safety/safety_monitor.h"
#include "clever/scenario/scenario.h"
#include "clever/sensors/arm_bridge.h"
#include "clever/sensors/ft_sensor_model.h"
#include "clever/sensors/platform_velocity_limiter.h"
#include "clever/sensors/wheel_kinematics.h"
#include "clever/sensors/wheel_odometry.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/head_sweep.h"
#include "clever/sim/stability_monitor.h"

namespace clever::runner {

/// The run's rates as whole physics ticks (never float times).
struct RunClock {
  double dt_s = 0.001;
  std::int64_t control_ticks = 250;  ///< one control period, 1/f_c
  std::int64_t total_ticks = 0;
  std::int64_t log_ticks = 250;   ///< trajectory rows
  std::int64_t state_ticks = 33;  ///< state file records
  /// The run ends this many ticks after the closed-loop operator is done (a sideways segment's
  /// stop_after_done_s; -1: at total_ticks).
  std::int64_t stop_after_done_ticks = -1;
  [[nodiscard]] double t_s(std::int64_t tick) const { return static_cast<double>(tick) * dt_s; }
  static RunClock FromScenario(const scenario::Scenario& s);
};

/// A scenario event as the tick it is due at.
struct TickEvent {
  std::int64_t tick = 0;
  scenario::Event event;
};

class RunComponents final : public SkillHost {
 public:
  explicit RunComponents(const scenario::Scenario& s);
  RunComponents(const RunComponents&) = delete;
  RunComponents& operator=(const RunComponents&) = delete;

  // SkillHost: the payload model goes to the controllers and, as load data, to the arm servos.
  void SetPayloadModel(const calibration::PayloadParams& payload) override;
  [[nodiscard]] const calibration::PayloadParams& payload_model() const override {
    return controller->payload();
  }
  // SkillHost: the head sweeps from the next physics tick on (HeadScanBeforeStep/AfterStep).
  void RequestHeadScan(const std::string& skill, const scenario::HeadScanSettings& scan) override;

  /// The run loop's part of a head scan: the tilt goal before the physics step, the line after
  /// it; when the last line is taken the cloud goes to the skill that asked. A failure (a second
  /// request while one runs) is kept in head_scan_failure.
  void HeadScanBeforeStep();
  void HeadScanAfterStep();
  std::string head_scan_failure;
  int head_scans = 0;  ///< scans finished
  /// Every scan a skill took, as the robot has it (the cloud in W by odometry) with its sidecar
  /// (perception/scan_info.h: the true poses of the free bodies for evaluation).
  struct ScanRecord {
    std::string skill;
    perception::PointCloud cloud_W;
    perception::ScanInfo info;
  };
  std::vector<ScanRecord> scan_records;

  const scenario::Scenario& s;
  const RunClock clock;
  sim::CleverSim sim;
  sim::ArmVector q_init;
  Pose2 base_init_W;
  std::unique_ptr<sensors::ArmBridge> arm_bridge;
  std::unique_ptr<sensors::WheelKinematics> wheels;
  std::unique_ptr<sensors::PlatformVelocityLimiter> limiter;
  std::unique_ptr<sensors::WheelOdometry> odometry;
  std::unique_ptr<sensors::FtSensorModel> ft_sensor;
  std::unique_ptr<op::VirtualOperator> op;
  std::unique_ptr<MobileManipulator> controller;
  std::unique_ptr<sim::StabilityMonitor> monitor;
  std::unique_ptr<safety::FaultInjector> faults;  ///< nullptr when the scenario injects none
  std::unique_ptr<safety::SafetyMonitor> safety_monitor;
  std::unique_ptr<safety::SafetyEnvelope> envelope;
  std::unique_ptr<SkillScheduler> skills;
  std::vector<TickEvent> events;
  std::unique_ptr<ObjectMetrics> object;  ///< when the scenario names a `grasp.object_body`
  /// `handover.enabled`: the skill (owned by `skills`), its truth watch and, with
  /// `handover.worker.enabled`, the worker's hand on the object body `hand_body`.
  HandoverCoordinator* handover = nullptr;
  std::unique_ptr<HandoverWatch> handover_watch;
  std::unique_ptr<op::ObjectHand> hand;
  /// `teach.enabled` / `replay.enabled`: the skills (owned by `skills`).
  TeachCoordinator* teach = nullptr;
  ReplayCoordinator* replay = nullptr;
  int hand_body = -1;
  double jaws_closed_m = 0.0;  ///< the jaws' opening at the start (closed on the object)

 private:
  sim::DistalMassTruth arm_own_distal_;  ///< the arm's own bodies distal of the sensor
  std::unique_ptr<sim::HeadSweepRecorder> head_scan_;
  std::string head_scan_skill_;
  std::uint64_t head_scan_seed_ = 0;
  scenario::HeadScanSettings head_scan_settings_;
};

}  // namespace clever::runner
