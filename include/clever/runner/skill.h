#pragma once
/// The one interface through which the runner schedules skills: tick-driven state machines that
/// may take the arm for a while (payload calibration today; teaching, hand-over and missions next).
///
/// Per control tick the runner calls, in this order:
///   1. BeginPeriod() of every skill: start what is due, say whether the skill has the arm this
///      period (at most one skill may) and whether it let go of it since the last period;
///   2. the controllers (MobileManipulator), which estimate the user wrench in every period and
///      command the arm and platform only when no skill has the arm;
///   3. EndPeriod() of every skill: the one with the arm writes its joint goal and mode into the
///      control output; outcomes are decided here.
/// After every physics step: OnPhysicsTick() with the readings of the new instant. Events of a tick
/// reach OnEvent() before that tick's control step. A skill changes the payload model the user
/// wrench is compensated with (and the servos' load data) through SkillHost::SetPayloadModel, at
/// the moment it decides to.
///
/// Skills see readings (joint encoders, odometry, the F/T model's reading), never the simulator.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "clever/calibration/payload_model.h"
#include "clever/perception/point_cloud.h"
#include "clever/runner/control_io.h"
#include "clever/scenario/scenario.h"

namespace clever::runner {

/// A time as whole physics ticks (rounded to the nearest).
inline std::int64_t TicksOf(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

/// A head scan a skill asked for (SkillHost::RequestHeadScan), as the robot has it: the points in
/// the platform frame P (the platform stands while the head sweeps), the scanner's position in P
/// at the first line, and when the lines were taken.
struct HeadScan {
  perception::PointCloud cloud_P;
  Eigen::Vector3d viewpoint_P = Eigen::Vector3d::Zero();
  Transform X_PL_first;  ///< the scanner in P at the first and the last line
  Transform X_PL_last;
  double t_first_s = 0.0;
  double t_last_s = 0.0;
  std::size_t lines = 0;
};

/// What the runner lets a skill change besides the arm's goal.
class SkillHost {
 public:
  virtual ~SkillHost() = default;
  /// A 3D scan by the head: the tilt servo sweeps as `scan` says from the next physics tick on,
  /// the laser takes its lines as the run goes on; when the last is taken the cloud reaches the
  /// skill named `skill` through OnHeadScan (before a control tick). One scan at a time: a second
  /// request while one runs fails the run.
  virtual void RequestHeadScan(const std::string& skill,
                               const scenario::HeadScanSettings& scan) = 0;
  /// The payload model the controllers compensate the user wrench with, and the servos' load data.
  virtual void SetPayloadModel(const calibration::PayloadParams& payload) = 0;
  [[nodiscard]] virtual const calibration::PayloadParams& payload_model() const = 0;
};

/// A skill's answer at the start of a control period.
struct PeriodClaim {
  /// In: the skill that has claimed the arm for this period before this one was asked (the
  /// scheduler asks in its order), or null. A skill due to start waits while it is set.
  const char* arm_taken_by = nullptr;
  bool has_arm = false;       ///< the skill drives the arm in this period
  bool released_arm = false;  ///< it had the arm and let go: the controllers resume from here
};

/// The readings of one instant, after a physics step.
struct PhysicsSample {
  std::int64_t tick = 0;  ///< the tick of this instant (the step just done was tick - 1)
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();    ///< sensor orientation (arm kinematics)
  Wrench ft_S;                                           ///< the F/T model's reading
  Eigen::Vector3d w_WS_radps = Eigen::Vector3d::Zero();  ///< angular rate of the sensor frame
  bool operator_active = false;  ///< the scripted operator touches the gripper
};

/// A status of the real-time path: empty `failure` is success; a failure ends the run with it.
struct [[nodiscard]] SkillStatus {
  std::string failure;
  [[nodiscard]] bool ok() const { return failure.empty(); }
  static SkillStatus Ok() { return {}; }
  static SkillStatus Fail(std::string why) { return {std::move(why)}; }
};

class Skill {
 public:
  virtual ~Skill() = default;
  [[nodiscard]] virtual const char* name() const = 0;
  /// A scenario event due at `tick` (before that tick's control step).
  virtual void OnEvent(std::int64_t /*tick*/, const scenario::Event& /*event*/) {}
  [[nodiscard]] virtual SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host,
                                                PeriodClaim& claim) = 0;
  /// After the controllers ran; `has_arm` repeats this skill's claim of the period.
  [[nodiscard]] virtual SkillStatus EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                                              ControlOutput& out) = 0;
  /// Whether the skill needs OnPhysicsTick() now (the sample costs kinematics every physics tick,
  /// so it is made only when some skill wants it).
  [[nodiscard]] virtual bool WantsPhysicsTicks() const { return false; }
  virtual void OnPhysicsTick(const PhysicsSample& /*sample*/) {}
  /// The head scan this skill asked for, once its last line is taken.
  virtual void OnHeadScan(const HeadScan& /*scan*/, const Pose2& /*p_W*/) {}
  /// When the run ends (complete or not): the skill's metrics.
  virtual void AddMetrics(std::map<std::string, double>& /*metrics*/) {}
};

}  // namespace clever::runner
