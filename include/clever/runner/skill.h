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
#include <cstdint>
#include <map>
#include <string>

#include "clever/calibration/payload_model.h"
#include "clever/runner/control_io.h"
#include "clever/scenario/scenario.h"

namespace clever::runner {

/// What the runner lets a skill change besides the arm's goal.
class SkillHost {
 public:
  virtual ~SkillHost() = default;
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
  /// When the run ends (complete or not): the skill's metrics.
  virtual void AddMetrics(std::map<std::string, double>& /*metrics*/) {}
};

}  // namespace clever::runner
