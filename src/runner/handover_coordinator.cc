#include "clever/runner/handover_coordinator.h"

#include <algorithm>
#include <cmath>

#include "clever/core/error.h"
#include "clever/core/ticks.h"

namespace clever::runner {

namespace {

skills::HandoverParams SkillParams(const scenario::Scenario& s) {
  const auto& h = s.handover;
  skills::HandoverParams p;
  p.dt_s = s.timestep_s;
  p.f_c_hz = s.control.f_c_hz;
  p.confirmation_s = h.confirmation_s;
  p.approach_timeout_s = h.approach_timeout_s;
  p.support_timeout_s = h.support_timeout_s;
  p.walk_away_s = h.walk_away_s;
  p.max_horizontal_force_N = h.max_horizontal_force_N;
  p.max_moment_Nm = h.max_moment_Nm;
  p.max_support_rate_N_per_s = h.max_support_rate_N_per_s;
  try {
    p.Validate();
  } catch (const InputError& e) {
    throw InputError(s.source_file, 0, "handover", e.what());
  }
  return p;
}

audio::ToneMapping::Params ToneParams(const skills::HandoverParams& p) {
  audio::ToneMapping::Params t;
  t.full_fraction = p.full_on_fraction;  // the pulses' pitch is the pitch of full support
  return t;
}

ArmVector Offsets(const std::vector<double>& list, const std::string& file,
                  const std::string& key) {
  ArmVector q = ArmVector::Zero();
  if (list.empty()) return q;
  if (list.size() != 7)
    throw InputError(file, 0, key,
                     "expected 7 joint offsets or none, got " + std::to_string(list.size()));
  for (int j = 0; j < 7; ++j) q[j] = list[static_cast<std::size_t>(j)];
  return q;
}

audio::ToneKind KindOf(skills::HandoverTone tone) {
  switch (tone) {
    case skills::HandoverTone::kSilent:
      return audio::ToneKind::kSilent;
    case skills::HandoverTone::kPitch:
      return audio::ToneKind::kPitch;
    case skills::HandoverTone::kFullSupportPulses:
      return audio::ToneKind::kFullSupportPulses;
  }
  return audio::ToneKind::kSilent;
}

}  // namespace

HandoverCoordinator::HandoverCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim)
    : hs_(s.handover),
      dt_s_(s.timestep_s),
      control_ticks_(std::max<std::int64_t>(1, ToTicks(1.0 / s.control.f_c_hz, s.timestep_s))),
      max_opening_m_(sim.geometry().gripper_max_opening_m),
      gripper_alone_(sim.DistalMass("")),
      skill_(SkillParams(s)),
      tone_map_(ToneParams(skill_.params())) {
  if (hs_.object_body.empty())
    throw InputError(s.source_file, 0, "handover.object_body",
                     "name the MJCF body of the object in the gripper");
  try {
    (void)sim.BodyId(hs_.object_body);
  } catch (const InputError&) {
    throw InputError(s.source_file, 0, "handover.object_body",
                     "the model '" + sim.model_path() + "' has no body '" + hs_.object_body + "'");
  }
  (void)Offsets(hs_.pose_offset_rad, s.source_file, "handover.pose_offset_rad");
  (void)Offsets(hs_.retract_offset_rad, s.source_file, "handover.retract_offset_rad");
  // The first control tick at or after start_s.
  const std::int64_t k = ToTicks(hs_.start_s, dt_s_);
  start_at_tick_ = (k + control_ticks_ - 1) / control_ticks_ * control_ticks_;
}

ArmVector HandoverCoordinator::StepTowards(const ArmVector& goal, const ArmVector& target) const {
  const double max_step = hs_.joint_speed_radps * static_cast<double>(control_ticks_) * dt_s_;
  const ArmVector d = target - goal;
  const double largest = d.cwiseAbs().maxCoeff();
  if (largest <= max_step) return target;
  return goal + d * (max_step / largest);
}

bool HandoverCoordinator::AtPose(const ControlInput& in, const ArmVector& target) const {
  return goal_ == target && (in.q - target).cwiseAbs().maxCoeff() <= hs_.reach_tolerance_rad;
}

SkillStatus HandoverCoordinator::BeginPeriod(const ControlInput& in, SkillHost& host,
                                             PeriodClaim& claim) {
  if (start_tick_ < 0 && in.tick >= start_at_tick_ && claim.arm_taken_by != nullptr) {
    // Another skill (the payload calibration) has the arm: start once it has finished, with the
    // payload model it leaves.
    ++deferred_periods_;
    return SkillStatus::Ok();
  }
  if (start_tick_ < 0 && in.tick >= start_at_tick_) {
    if (skill_.Start(in.tick) != skills::HandoverStartStatus::kStarted)
      return SkillStatus::Fail("the hand-over could not start at t = " + std::to_string(in.t_s));
    start_tick_ = in.tick;
    model_ = host.payload_model();
    calibration::PayloadParams alone = model_;
    alone.mass_kg = gripper_alone_.mass_kg;
    alone.com_S_m = gripper_alone_.com_S_m;
    object_ = skills::ObjectFromCalibrations(alone, model_);
    q_start_ = in.q_goal_prev;
    goal_ = q_start_;
    q_pose_ = q_start_ + Offsets(hs_.pose_offset_rad, "", "");
    q_retract_ = q_start_ + Offsets(hs_.retract_offset_rad, "", "");
  }
  // From the start to the end of the run: finished as timed out or aborted, the arm stays put.
  claim.has_arm = start_tick_ >= 0;
  return SkillStatus::Ok();
}

void HandoverCoordinator::OnPhysicsTick(const PhysicsSample& sample) {
  skills::HandoverSample s;
  s.R_WS = sample.R_WS;
  s.reading_S = sample.ft_S;
  skill_.Sample(s);
  R_WS_ = sample.R_WS;
}

SkillStatus HandoverCoordinator::EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                                           ControlOutput& out) {
  if (!has_arm) return SkillStatus::Ok();
  skills::HandoverInput hin;
  hin.tick = in.tick;
  hin.R_WS = R_WS_;
  hin.reading_S = in.ft_S;
  hin.model = model_;
  hin.object = object_;
  hin.at_handover_pose = AtPose(in, q_pose_);
  hin.gripper_open =
      release_tick_ >= 0 &&
      in.gripper_opening_m >= std::min(max_opening_m_ - 1e-3, opening_at_release_m_ + 0.01);
  hin.at_retract_pose = AtPose(in, q_retract_);
  const skills::HandoverOutput h = skill_.Step(hin);

  switch (h.arm) {
    case skills::HandoverArmCommand::kToHandoverPose:
      goal_ = StepTowards(goal_, q_pose_);
      break;
    case skills::HandoverArmCommand::kToRetractPose:
      goal_ = StepTowards(goal_, q_retract_);
      break;
    case skills::HandoverArmCommand::kHold:
      break;
  }
  out.q_goal = goal_;
  out.mode = static_cast<Mode>(h.mode);
  out.support = h.supported_fraction;
  last_support_ = h.supported_fraction;
  if (skill_.active() || h.phase == skills::HandoverPhase::kDone)
    max_support_ = std::max(max_support_, h.supported_fraction);
  if (h.gripper == skills::HandoverGripperCommand::kOpen && release_tick_ < 0) {
    release_tick_ = in.tick;
    opening_at_release_m_ = in.gripper_opening_m;
    support_at_release_ = h.estimate.supported_fraction;
    out.gripper_command_m = max_opening_m_;
    // The object leaves the gripper: the controllers and the servos' load data carry the gripper
    // alone from now on.
    calibration::PayloadParams alone = host.payload_model();
    alone.mass_kg = gripper_alone_.mass_kg;
    alone.com_S_m = gripper_alone_.com_S_m;
    host.SetPayloadModel(alone);
  }
  if (h.tone == skills::HandoverTone::kFullSupportPulses) ++pulse_periods_;
  for (const audio::ToneEvent& e : tone_map_.Events(in.t_s, KindOf(h.tone), h.supported_fraction))
    tone_add_failures_ += track_.Add(e) == audio::AddStatus::kAdded ? 0 : 1;
  return SkillStatus::Ok();
}

double HandoverCoordinator::ToneHzAt(double t_s) {
  const auto& events = track_.events();
  while (tone_cursor_ < events.size() && events[tone_cursor_].t_s <= t_s) {
    const audio::ToneEvent& e = events[tone_cursor_];
    tone_now_hz_ = e.amplitude > 0.0 ? e.tone_hz : 0.0;
    tone_now_amplitude_ = e.amplitude > 0.0 ? e.amplitude : 0.0;
    ++tone_cursor_;
  }
  return tone_now_hz_;
}

void HandoverCoordinator::AddMetrics(std::map<std::string, double>& m) {
  const skills::HandoverOutcome& o = skill_.state().outcome;
  m["handover_started"] = start_tick_ >= 0 ? 1.0 : 0.0;
  m["handover_start_t_s"] = start_tick_ >= 0 ? static_cast<double>(start_tick_) * dt_s_ : -1.0;
  m["handover_start_deferred_s"] = static_cast<double>(deferred_periods_ * control_ticks_) * dt_s_;
  m["handover_result"] = static_cast<double>(static_cast<int>(o.result));
  m["handover_cause"] = static_cast<double>(static_cast<int>(o.cause));
  m["handover_outcome_t_s"] = o.tick >= 0 ? o.t_s : -1.0;
  m["handover_released"] = release_tick_ >= 0 ? 1.0 : 0.0;
  m["handover_release_t_s"] =
      release_tick_ >= 0 ? static_cast<double>(release_tick_) * dt_s_ : -1.0;
  m["handover_support_at_release"] = release_tick_ >= 0 ? support_at_release_ : -1.0;
  m["handover_max_support"] = max_support_;
  m["handover_final_mode"] = static_cast<double>(skills::ModeOf(skill_.state().phase));
  m["handover_pulse_periods"] = static_cast<double>(pulse_periods_);
  m["handover_release_held_periods"] = static_cast<double>(skill_.state().held_periods);
  m["handover_object_mass_kg"] = object_.mass_kg;
  m["handover_tone_events_refused"] = static_cast<double>(tone_add_failures_);
}

}  // namespace clever::runner
