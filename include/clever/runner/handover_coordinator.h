#pragma once
/// The safe hand-over (skills/handover.h, paper section 6) in a run, as one skill: configured from
/// the scenario's `handover:` section, started at the first control tick at or after
/// `handover.start_s` at which no other skill has the arm (a payload calibration running then is
/// finished first, and the hand-over starts with the model it leaves), it has the arm from then to
/// the end of the run (mode 10-17 in the trajectory): it moves the arm to the hand-over pose, holds
/// it while the state machine waits and confirms, opens the gripper only when the state machine
/// commands it (the switched hold then lets the object go), and retracts. Finished as timed out or
/// aborted it keeps the gripper closed and the arm where it is.
///
/// The object model. The state machine needs the calibrated gripper + object model and the
/// object's mass and centre of gravity: the first is the payload model the run has at the start
/// (SkillHost::payload_model(): the MJCF's with `calibration.source: ideal`, the calibration
/// skill's with `skill`), the object is its difference to the gripper alone
/// (skills::ObjectFromCalibrations) with the gripper alone taken as the MJCF's mass properties
/// distal of the sensor (what an ideal calibration before the grasp gives). At the release command
/// the payload model becomes the gripper alone (the servos' load data with it).
///
/// The tone. Every control period the state machine's tone goes through audio::ToneMapping into an
/// audio::AudioTrack (the run's WAV); ToneHzAt() gives the tone sounding at an instant for the
/// `tone_hz` column.
///
/// MuJoCo-free: `sim` is read at construction for the gripper's mass properties and the jaws'
/// stroke only.
#include <cstdint>
#include <optional>
#include <string>

#include "clever/audio/audio_track.h"
#include "clever/audio/tone_mapping.h"
#include "clever/runner/skill.h"
#include "clever/sim/clever_sim.h"
#include "clever/skills/handover.h"

namespace clever::runner {

class HandoverCoordinator final : public Skill {
 public:
  /// Throws clever::InputError naming the `handover.*` key for bad configuration.
  HandoverCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim);

  [[nodiscard]] const char* name() const override { return "handover"; }
  SkillStatus BeginPeriod(const ControlInput& in, SkillHost& host, PeriodClaim& claim) override;
  SkillStatus EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                        ControlOutput& out) override;
  /// Always: the first period's estimate needs the sensor's orientation before the start.
  [[nodiscard]] bool WantsPhysicsTicks() const override { return true; }
  void OnPhysicsTick(const PhysicsSample& sample) override;
  void AddMetrics(std::map<std::string, double>& metrics) override;

  /// The tone sounding at `t_s` (0: silent), from the events of the periods that began before or at
  /// it. Calls must come in non-decreasing t_s.
  [[nodiscard]] double ToneHzAt(double t_s);
  /// The amplitude (of full scale) of the tone the last ToneHzAt() found sounding (0: silent).
  [[nodiscard]] double tone_amplitude() const { return tone_now_amplitude_; }
  [[nodiscard]] const audio::AudioTrack& audio_track() const { return track_; }
  [[nodiscard]] const skills::HandoverSkill& skill() const { return skill_; }
  [[nodiscard]] bool started() const { return start_tick_ >= 0; }
  /// The tick of the release command (-1: none).
  [[nodiscard]] std::int64_t release_tick() const { return release_tick_; }
  [[nodiscard]] const skills::HandoverObject& object() const { return object_; }
  /// Periods in which the two pulses of full support were played.
  [[nodiscard]] long pulse_periods() const { return pulse_periods_; }

 private:
  /// One period's step of the arm goal towards `target` at joint_speed_radps.
  [[nodiscard]] ArmVector StepTowards(const ArmVector& goal, const ArmVector& target) const;
  [[nodiscard]] bool AtPose(const ControlInput& in, const ArmVector& target) const;

  const scenario::HandoverSettings& hs_;
  double dt_s_ = 0.001;
  std::int64_t control_ticks_ = 250;
  std::int64_t start_at_tick_ = 0;
  double max_opening_m_ = 0.0;
  sim::DistalMassTruth gripper_alone_;
  skills::HandoverSkill skill_;
  audio::ToneMapping tone_map_;
  audio::AudioTrack track_;
  std::size_t tone_cursor_ = 0;
  double tone_now_hz_ = 0.0;
  double tone_now_amplitude_ = 0.0;

  std::int64_t start_tick_ = -1;
  calibration::PayloadParams model_;  ///< gripper + object, at the start
  skills::HandoverObject object_;
  ArmVector q_start_ = ArmVector::Zero(), q_pose_ = ArmVector::Zero();
  ArmVector q_retract_ = ArmVector::Zero(), goal_ = ArmVector::Zero();
  Eigen::Matrix3d R_WS_ = Eigen::Matrix3d::Identity();  ///< of the latest physics sample
  double opening_at_release_m_ = 0.0;
  std::int64_t release_tick_ = -1;
  double support_at_release_ = 0.0;
  double max_support_ = 0.0;
  long pulse_periods_ = 0;
  long deferred_periods_ = 0;  ///< control periods the start waited for another skill
  long tone_add_failures_ = 0;
  double last_support_ = 0.0;
};

}  // namespace clever::runner
