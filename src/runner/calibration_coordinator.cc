#include "clever/runner/calibration_coordinator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "clever/core/error.h"
#include "clever/core/ticks.h"

namespace clever::runner {

namespace {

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

skills::CalibrationSkillParams SkillParams(const scenario::Scenario& s,
                                           const sim::RobotGeometry& geo) {
  const auto& cs = s.calibration;
  skills::CalibrationSkillParams cp;
  cp.dt_s = s.timestep_s;
  cp.f_c_hz = s.control.f_c_hz;
  cp.settle_s = cs.settle_s;
  cp.average_s = cs.average_s;
  cp.pose_offsets_rad =
      PoseOffsets(cs.pose_offsets_rad, skills::DefaultCalibrationPoseOffsets_rad(), s.source_file,
                  "calibration.pose_offsets_rad");
  cp.mass_only_pose_offsets_rad =
      PoseOffsets(cs.mass_only_pose_offsets_rad, skills::DefaultMassOnlyPoseOffsets_rad(),
                  s.source_file, "calibration.mass_only_pose_offsets_rad");
  cp.q_min_rad = geo.q_min_rad;
  cp.q_max_rad = geo.q_max_rad;
  // The skill's goals must pass the bridge unclamped.
  cp.qd_max_radps = cp.qd_max_radps.cwiseMin(s.arm_bridge.bridge.qd_max_radps);
  cp.limit_margin_rad = std::max(cp.limit_margin_rad, s.arm_bridge.bridge.limit_margin_rad);
  return cp;
}

}  // namespace

CalibrationCoordinator::CalibrationCoordinator(const scenario::Scenario& s,
                                               const sim::CleverSim& sim,
                                               const sim::ArmVector& q_init)
    : s_(s), sim_(sim), q_init_(q_init), dt_s_(s.timestep_s) {
  const auto& cs = s.calibration;
  has_recalibrate_ = std::any_of(s.events.begin(), s.events.end(), [](const scenario::Event& e) {
    return e.action == scenario::EventAction::kRecalibrate;
  });
  // Configuration errors of the skill are bad input of the scenario file.
  try {
    if (!cs.payload_body.empty()) payload_body_ = sim.BodyId(cs.payload_body);
  } catch (const InputError& e) {
    throw InputError(s.source_file, 0, "calibration.payload_body", e.what());
  }
  try {
    if (cs.source == scenario::CalibrationSource::kSkill || has_recalibrate_)
      skill_.emplace(SkillParams(s, sim.geometry()));
    if (!cs.recalibrate_home_offset_rad.empty() &&
        cs.recalibrate_home_offset_rad.size() != static_cast<std::size_t>(skills::kArmJoints))
      throw InputError(s.source_file, 0, "calibration.recalibrate_home_offset_rad",
                       "expected 7 joint offsets or none");
  } catch (const InputError& e) {
    if (!e.key().empty()) throw;
    throw InputError(s.source_file, 0, "calibration", e.what());
  }
  online_params_.force_noise_sd_N = std::max(s.sensors.ft.noise_force_N, 0.05);
  online_params_.torque_noise_sd_Nm = std::max(s.sensors.ft.noise_torque_Nm, 0.002);
  wdot_ticks_ = std::max<std::int64_t>(1, ToTicks(0.05, dt_s_));
  w_history_.assign(static_cast<std::size_t>(wdot_ticks_), Eigen::Vector3d::Zero());
}

void CalibrationCoordinator::OnEvent(std::int64_t /*tick*/, const scenario::Event& event) {
  if (event.action == scenario::EventAction::kRecalibrate) {
    recalibrate_pending_ = true;
  } else if (online_ && event.action != scenario::EventAction::kStop) {
    online_->ResetCovariance();  // a grasp or release changes the payload
  }
}

Eigen::Vector3d CalibrationCoordinator::PayloadInSensorFrame() const {
  const double* x = sim_.data()->xpos + 3 * payload_body_;
  return sim_.X_WS().inverse() * Eigen::Vector3d(x[0], x[1], x[2]);
}

SkillStatus CalibrationCoordinator::BeginPeriod(const ControlInput& in, SkillHost& host,
                                                PeriodClaim& claim) {
  const auto& cs = s_.calibration;
  if (skill_ && in.tick == 0 && cs.source == scenario::CalibrationSource::kSkill) {
    const auto r = skill_->Start(in.tick, in.q, q_init_);
    if (!r.started) return SkillStatus::Fail("calibration could not start: " + r.message);
    outcome_handled_ = false;
    if (payload_body_ >= 0) payload_in_S_at_start_ = PayloadInSensorFrame();
  }
  if (skill_ && recalibrate_pending_ && !skill_->active()) {
    recalibrate_pending_ = false;
    // Back to where the controllers had the arm; the bias of the current payload model kept.
    skills::ArmVector recal_home = in.q_goal_prev;
    for (std::size_t j = 0; j < cs.recalibrate_home_offset_rad.size(); ++j)
      recal_home[static_cast<int>(j)] += cs.recalibrate_home_offset_rad[j];
    const auto r =
        skill_->StartMassOnly(in.tick, in.q, recal_home, calibration::BiasOf(host.payload_model()));
    if (!r.started)
      return SkillStatus::Fail("recalibration could not start at t = " + std::to_string(in.t_s) +
                               " s: " + r.message);
    outcome_handled_ = false;
    if (payload_body_ >= 0) payload_in_S_at_start_ = PayloadInSensorFrame();
  }
  claim.released_arm = had_arm_ && skill_ && skill_->done();
  claim.has_arm = SkillActive();
  had_arm_ = claim.has_arm;
  if (!claim.has_arm) {
    if (cs.online && !online_ && cs.source != scenario::CalibrationSource::kSkill)
      online_.emplace(online_params_, host.payload_model());
    if (online_) {
      const calibration::PayloadParams e = online_->Estimate();
      host.SetPayloadModel(e);
      online_mass_set_kg_ = e.mass_kg;
    }
  }
  return SkillStatus::Ok();
}

void CalibrationCoordinator::CopyDoneTick(const skills::CalibrationReport& rep) {
  for (Record* r : {&full_, &re_}) {
    if (r->ran && r->report.start_tick == rep.start_tick) r->report.done_tick = rep.done_tick;
  }
}

SkillStatus CalibrationCoordinator::EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                                              ControlOutput& out) {
  if (!has_arm) return SkillStatus::Ok();
  out.mode = kMode;
  out.q_goal = skill_->Goal(in.tick, in.q);
  const auto& rep = skill_->report();
  if (skill_->done()) CopyDoneTick(rep);
  if (outcome_handled_ || rep.outcome == skills::CalibrationOutcome::kNone)
    return SkillStatus::Ok();
  outcome_handled_ = true;
  const bool full = rep.mode == skills::CalibrationMode::kFull;
  if (rep.outcome != skills::CalibrationOutcome::kSucceeded) {
    std::ostringstream why;
    why << (full ? "calibration " : "recalibration ") << skills::ToString(rep.outcome)
        << " at t = " << in.t_s << " s: " << rep.message;
    return SkillStatus::Fail(why.str());
  }
  Record& rec = full ? full_ : re_;
  rec.ran = true;
  rec.report = rep;
  // A payload body counts as carried when its position in S stayed within 5 mm from the
  // calibration's start to its solve.
  rec.payload_carried =
      payload_body_ >= 0 && (PayloadInSensorFrame() - payload_in_S_at_start_).norm() < 5e-3;
  rec.truth = sim_.DistalMass(rec.payload_carried ? s_.calibration.payload_body : "");
  if (!full) ++recalibrations_;
  host.SetPayloadModel(rep.result.estimate);
  if (s_.calibration.online) {
    if (online_) {
      online_->Reset(rep.result.estimate);
    } else {
      online_.emplace(online_params_, rep.result.estimate);
    }
  }
  return SkillStatus::Ok();
}

void CalibrationCoordinator::OnPhysicsTick(const PhysicsSample& sample) {
  if (SkillActive()) skill_->Sample(sample.tick, sample.R_WS, sample.ft_S);
  if (!online_) return;
  const Eigen::Vector3d& w = sample.w_WS_radps;
  Eigen::Vector3d& w_old = w_history_[static_cast<std::size_t>((sample.tick - 1) % wdot_ticks_)];
  calibration::OnlinePayloadSample s;
  s.R_WS = sample.R_WS;
  s.reading_S = sample.ft_S;
  s.w_WS_radps = w;
  s.wdot_WS_radps2 = (w - w_old) / (static_cast<double>(wdot_ticks_) * dt_s_);
  w_old = w;
  if (SkillActive()) return;
  const calibration::OnlineUpdateResult r = online_->Update(s, sample.operator_active);
  online_too_fast_samples_ += r.motion_too_fast;
  online_contact_samples_ += r.contact_detected;
}

void CalibrationCoordinator::AddRecordMetrics(const std::string& prefix, const Record& r,
                                              std::map<std::string, double>& m) const {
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
  m[prefix + "_time_s"] = static_cast<double>(rep.solve_tick - rep.start_tick) * dt_s_;
  m[prefix + "_total_time_s"] =
      rep.done_tick >= 0 ? static_cast<double>(rep.done_tick - rep.start_tick) * dt_s_ : -1.0;
  m[prefix + "_payload_carried"] = r.payload_carried ? 1.0 : 0.0;
}

void CalibrationCoordinator::AddMetrics(std::map<std::string, double>& m) {
  // The reports were copied at the solve; the last job's return home may have completed since.
  if (skill_ && skill_->done()) CopyDoneTick(skill_->report());
  if (full_.ran) {
    AddRecordMetrics("calibration", full_, m);
    const auto& e = full_.report.result.estimate;
    m["calibration_bias_force_error_N"] = (e.f_bias_N - s_.sensors.ft.bias_force_N).norm();
    m["calibration_bias_torque_error_Nm"] = (e.t_bias_Nm - s_.sensors.ft.bias_torque_Nm).norm();
  }
  if (re_.ran) AddRecordMetrics("recalibration", re_, m);
  if (has_recalibrate_) m["recalibrations"] = static_cast<double>(recalibrations_);
  if (online_) {
    const calibration::PayloadParams e = online_->Estimate();
    const bool carried = payload_body_ >= 0 &&
                         (re_.ran ? re_.payload_carried : (!full_.ran || full_.payload_carried));
    const sim::DistalMassTruth truth = sim_.DistalMass(carried ? s_.calibration.payload_body : "");
    m["online_payload_mass_kg"] = e.mass_kg;
    m["online_payload_mass_set_kg"] = online_mass_set_kg_;
    m["online_payload_mass_error_kg"] = std::abs(e.mass_kg - truth.mass_kg);
    m["online_payload_com_error_m"] = (e.com_S_m - truth.com_S_m).norm();
    m["online_payload_updates"] = static_cast<double>(online_->state().updates);
    m["online_payload_refused"] = static_cast<double>(online_->state().refused);
    m["online_payload_too_fast_samples"] = static_cast<double>(online_too_fast_samples_);
    m["online_payload_contact_samples"] = static_cast<double>(online_contact_samples_);
  }
}

}  // namespace clever::runner
