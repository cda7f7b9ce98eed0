#include "clever/skills/handover.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "clever/core/error.h"

namespace clever::skills {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", x);
  return buf;
}

std::int64_t Ticks(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

void CheckIn(double value, double lo, double hi, const char* name) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(std::string("handover: ") + name + " must be in [" + Num(lo) + ", " + Num(hi) +
                     "], got " + Num(value));
  }
}

void CheckBelow(double a, const char* a_name, double b, const char* b_name) {
  if (!(a < b)) {
    throw InputError(std::string("handover: ") + a_name + " (" + Num(a) + ") must be below " +
                     b_name + " (" + Num(b) + ")");
  }
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

bool FinitePayload(const calibration::PayloadParams& p) {
  return p.f_bias_N.allFinite() && p.t_bias_Nm.allFinite() && std::isfinite(p.mass_kg) &&
         p.com_S_m.allFinite();
}

}  // namespace

int ModeOf(HandoverPhase phase) {
  switch (phase) {
    case HandoverPhase::kIdle:
      return 0;
    case HandoverPhase::kPresent:
      return kModeHandoverPresent;
    case HandoverPhase::kWait:
      return kModeHandoverWait;
    case HandoverPhase::kConfirm:
      return kModeHandoverConfirm;
    case HandoverPhase::kRelease:
      return kModeHandoverRelease;
    case HandoverPhase::kRetract:
      return kModeHandoverRetract;
    case HandoverPhase::kDone:
      return kModeHandoverDone;
    case HandoverPhase::kTimedOut:
      return kModeHandoverTimedOut;
    case HandoverPhase::kAborted:
      return kModeHandoverAborted;
  }
  return 0;
}

const char* ToString(HandoverPhase phase) {
  switch (phase) {
    case HandoverPhase::kIdle:
      return "idle";
    case HandoverPhase::kPresent:
      return "present";
    case HandoverPhase::kWait:
      return "wait";
    case HandoverPhase::kConfirm:
      return "confirm";
    case HandoverPhase::kRelease:
      return "release";
    case HandoverPhase::kRetract:
      return "retract";
    case HandoverPhase::kDone:
      return "done";
    case HandoverPhase::kTimedOut:
      return "timed out";
    case HandoverPhase::kAborted:
      return "aborted";
  }
  return "?";
}

const char* ToString(HandoverResult result) {
  switch (result) {
    case HandoverResult::kNone:
      return "none";
    case HandoverResult::kReleased:
      return "released";
    case HandoverResult::kTimedOut:
      return "timed out";
    case HandoverResult::kAborted:
      return "aborted";
  }
  return "?";
}

const char* ToString(HandoverCause cause) {
  switch (cause) {
    case HandoverCause::kNone:
      return "none";
    case HandoverCause::kFullSupportConfirmed:
      return "full support confirmed";
    case HandoverCause::kPresentTimeout:
      return "hand-over pose not reached";
    case HandoverCause::kNoWorker:
      return "no worker";
    case HandoverCause::kSupportNotFull:
      return "support not full";
    case HandoverCause::kSupportNotSettled:
      return "support not settled";
    case HandoverCause::kWorkerWalkedAway:
      return "worker walked away";
    case HandoverCause::kHorizontalPush:
      return "horizontal push";
    case HandoverCause::kMomentPush:
      return "moment push";
    case HandoverCause::kInvalidModel:
      return "invalid object model";
    case HandoverCause::kExternalAbort:
      return "external abort";
  }
  return "?";
}

HandoverObject ObjectFromCalibrations(const calibration::PayloadParams& gripper_only,
                                      const calibration::PayloadParams& gripper_and_object) {
  HandoverObject object;
  object.mass_kg = gripper_and_object.mass_kg - gripper_only.mass_kg;
  if (object.mass_kg > 0.0) {
    object.com_S_m = (gripper_and_object.mass_kg * gripper_and_object.com_S_m -
                      gripper_only.mass_kg * gripper_only.com_S_m) /
                     object.mass_kg;
  }
  return object;
}

SupportEstimate EstimateSupport(const calibration::PayloadParams& model,
                                const HandoverObject& object, const Eigen::Matrix3d& R_WS,
                                const Wrench& reading_S) {
  SupportEstimate e;
  if (!(std::isfinite(object.mass_kg) && object.mass_kg > 0.0) || !object.com_S_m.allFinite() ||
      !FinitePayload(model) || !R_WS.allFinite() || !reading_S.force_N.allFinite() ||
      !reading_S.torque_Nm.allFinite()) {
    return e;
  }
  const Wrench ext_S = calibration::ExternalWrench_S(model, R_WS, reading_S);
  const Eigen::Vector3d F_hand_S = -ext_S.force_N;
  const Eigen::Vector3d M_hand_S = -ext_S.torque_Nm;
  e.F_hand_W_N = R_WS * F_hand_S;
  e.supported_fraction = e.F_hand_W_N.z() / (object.mass_kg * kGravity_mps2);
  e.horizontal_force_N = e.F_hand_W_N.head<2>().norm();
  e.M_object_S_Nm = M_hand_S - object.com_S_m.cross(F_hand_S);
  e.valid = true;
  return e;
}

void HandoverParams::Validate() const {
  CheckIn(dt_s, 1e-6, 0.1, "dt_s");
  CheckIn(f_c_hz, 0.1, 0.5 / dt_s, "f_c_hz (up to 1 / (2 dt_s))");
  CheckIn(full_on_fraction, 0.8, 1.0, "full_on_fraction");
  CheckIn(full_off_fraction, 0.5, 1.0, "full_off_fraction");
  CheckBelow(full_off_fraction, "full_off_fraction", full_on_fraction, "full_on_fraction");
  CheckIn(full_max_on_fraction, 1.0, 1.5, "full_max_on_fraction");
  CheckBelow(full_on_fraction, "full_on_fraction", full_max_on_fraction, "full_max_on_fraction");
  CheckIn(full_max_off_fraction, 1.0, 2.0, "full_max_off_fraction");
  CheckBelow(full_max_on_fraction, "full_max_on_fraction", full_max_off_fraction,
             "full_max_off_fraction");
  CheckIn(zero_fraction, 0.001, 0.2, "zero_fraction");
  CheckIn(touch_fraction, 0.01, 0.5, "touch_fraction");
  CheckBelow(zero_fraction, "zero_fraction", touch_fraction, "touch_fraction");
  CheckBelow(touch_fraction, "touch_fraction", full_off_fraction, "full_off_fraction");
  CheckIn(tone_on_fraction, 0.0, 0.5, "tone_on_fraction");
  CheckIn(confirmation_s, 0.25, 3.0, "confirmation_s");
  if (confirmation_s * f_c_hz < 1.0 - 1e-9) {
    throw InputError("handover: confirmation_s (" + Num(confirmation_s) +
                     ") must last at least one control period (" + Num(1.0 / f_c_hz) + " s)");
  }
  CheckIn(walk_away_s, 0.25, 30.0, "walk_away_s");
  CheckIn(approach_timeout_s, 1.0, 600.0, "approach_timeout_s");
  CheckIn(support_timeout_s, 1.0, 600.0, "support_timeout_s");
  CheckIn(present_timeout_s, 1.0, 600.0, "present_timeout_s");
  CheckIn(release_timeout_s, 0.25, 60.0, "release_timeout_s");
  CheckIn(retract_timeout_s, 1.0, 600.0, "retract_timeout_s");
  CheckIn(max_horizontal_force_N, 1.0, 500.0, "max_horizontal_force_N");
  CheckIn(max_moment_Nm, 0.1, 100.0, "max_moment_Nm");
  CheckIn(max_support_rate_N_per_s, 0.1, 1000.0, "max_support_rate_N_per_s");
}

std::int64_t HandoverParams::control_period_ticks() const {
  return std::max<std::int64_t>(1, Ticks(1.0 / f_c_hz, dt_s));
}

std::int64_t HandoverParams::confirmation_ticks() const {
  // Whole periods; the 1e-9 keeps 0.5 s x 4 Hz = 2 periods from rounding up to 3.
  const auto periods = static_cast<std::int64_t>(std::ceil(confirmation_s * f_c_hz - 1e-9));
  return std::max<std::int64_t>(1, periods) * control_period_ticks();
}

HandoverSkill::HandoverSkill(const HandoverParams& params) : params_(params) {
  params_.Validate();
  confirmation_ticks_ = params_.confirmation_ticks();
  walk_away_ticks_ = Ticks(params_.walk_away_s, params_.dt_s);
  approach_ticks_ = Ticks(params_.approach_timeout_s, params_.dt_s);
  support_ticks_ = Ticks(params_.support_timeout_s, params_.dt_s);
  present_ticks_ = Ticks(params_.present_timeout_s, params_.dt_s);
  release_ticks_ = Ticks(params_.release_timeout_s, params_.dt_s);
  retract_ticks_ = Ticks(params_.retract_timeout_s, params_.dt_s);
}

bool HandoverSkill::active() const { return state_.phase != HandoverPhase::kIdle && !finished(); }

bool HandoverSkill::finished() const {
  return state_.phase == HandoverPhase::kDone || state_.phase == HandoverPhase::kTimedOut ||
         state_.phase == HandoverPhase::kAborted;
}

HandoverStartStatus HandoverSkill::Start(std::int64_t tick) {
  if (active()) return HandoverStartStatus::kAlreadyActive;
  state_ = State{};
  Enter(HandoverPhase::kPresent, tick);
  return HandoverStartStatus::kStarted;
}

void HandoverSkill::Sample(const HandoverSample& sample) {
  if (!active()) return;
  state_.sum_R_WS += sample.R_WS;
  state_.sum_force_N += sample.reading_S.force_N;
  state_.sum_torque_Nm += sample.reading_S.torque_Nm;
  ++state_.samples;
}

void HandoverSkill::Abort(std::int64_t tick, const std::string& why) {
  if (!active() || state_.outcome.result == HandoverResult::kReleased) return;
  Finish(HandoverPhase::kAborted, HandoverResult::kAborted, HandoverCause::kExternalAbort, tick,
         why);
}

void HandoverSkill::Enter(HandoverPhase phase, std::int64_t tick) {
  state_.phase = phase;
  state_.phase_tick = tick;
}

void HandoverSkill::Finish(HandoverPhase phase, HandoverResult result, HandoverCause cause,
                           std::int64_t tick, const std::string& message) {
  Enter(phase, tick);
  state_.full = false;
  state_.outcome.result = result;
  state_.outcome.cause = cause;
  state_.outcome.tick = tick;
  state_.outcome.t_s = static_cast<double>(tick) * params_.dt_s;
  state_.outcome.message = message;
}

SupportEstimate HandoverSkill::PeriodEstimate(const HandoverInput& in) {
  Eigen::Matrix3d R_WS = in.R_WS;
  Wrench reading = in.reading_S;
  if (state_.samples > 0) {
    const double n = static_cast<double>(state_.samples);
    const Eigen::Matrix3d mean_R = state_.sum_R_WS / n;
    reading.force_N = state_.sum_force_N / n;
    reading.torque_Nm = state_.sum_torque_Nm / n;
    // The payload model is linear in R_WS: the mean external wrench is the mean reading minus
    // the model at the mean R_WS. Rebuild a reading with that external wrench at the rotation
    // nearest to the mean, the one it is turned into W with.
    const Wrench ext_S = calibration::ExternalWrench_S(in.model, mean_R, reading);
    R_WS = NearestRotation(mean_R);
    const Wrench predicted = calibration::PredictReading(in.model, R_WS);
    reading.force_N = predicted.force_N + ext_S.force_N;
    reading.torque_Nm = predicted.torque_Nm + ext_S.torque_Nm;
  }
  state_.sum_R_WS.setZero();
  state_.sum_force_N.setZero();
  state_.sum_torque_Nm.setZero();
  state_.samples = 0;
  return EstimateSupport(in.model, in.object, R_WS, reading);
}

void HandoverSkill::UpdateFull(double s) {
  const HandoverParams& p = params_;
  if (!state_.full) {
    state_.full = s >= p.full_on_fraction && s <= p.full_max_on_fraction;
  } else {
    state_.full = !(s < p.full_off_fraction || s > p.full_max_off_fraction);
  }
}

HandoverOutput HandoverSkill::Step(const HandoverInput& in) {
  const HandoverParams& p = params_;
  const std::int64_t tick = in.tick;
  HandoverOutput out;
  out.estimate = PeriodEstimate(in);
  const double s = out.estimate.supported_fraction;
  const std::int64_t in_phase = tick - state_.phase_tick;

  // The object is held in present, wait and confirm: check the model and for pushes there.
  const HandoverPhase phase = state_.phase;
  const bool holding = phase == HandoverPhase::kPresent || phase == HandoverPhase::kWait ||
                       phase == HandoverPhase::kConfirm;
  if (holding) {
    if (!out.estimate.valid) {
      Finish(HandoverPhase::kAborted, HandoverResult::kAborted, HandoverCause::kInvalidModel, tick,
             "object mass " + Num(in.object.mass_kg) +
                 " kg (or a non-finite model or reading): no supported fraction");
    } else if (out.estimate.horizontal_force_N > p.max_horizontal_force_N) {
      Finish(HandoverPhase::kAborted, HandoverResult::kAborted, HandoverCause::kHorizontalPush,
             tick,
             "horizontal force " + Num(out.estimate.horizontal_force_N) + " N > " +
                 Num(p.max_horizontal_force_N) + " N");
    } else if (out.estimate.M_object_S_Nm.norm() > p.max_moment_Nm) {
      Finish(HandoverPhase::kAborted, HandoverResult::kAborted, HandoverCause::kMomentPush, tick,
             "moment about the object's centre " + Num(out.estimate.M_object_S_Nm.norm()) +
                 " N m > " + Num(p.max_moment_Nm) + " N m");
    }
  }

  switch (state_.phase) {
    case HandoverPhase::kIdle:
    case HandoverPhase::kDone:
    case HandoverPhase::kTimedOut:
    case HandoverPhase::kAborted:
      break;
    case HandoverPhase::kPresent:
      if (in.at_handover_pose) {
        Enter(HandoverPhase::kWait, tick);
        state_.wait_tick = tick;
      } else if (in_phase >= present_ticks_) {
        Finish(HandoverPhase::kTimedOut, HandoverResult::kTimedOut, HandoverCause::kPresentTimeout,
               tick, "hand-over pose not reached within " + Num(p.present_timeout_s) + " s");
      }
      break;
    case HandoverPhase::kWait:
    case HandoverPhase::kConfirm: {
      UpdateFull(s);
      state_.max_fraction = std::max(state_.max_fraction, s);
      if (s > p.touch_fraction) state_.touched = true;
      if (s < p.zero_fraction) {
        if (state_.low_since_tick < 0) state_.low_since_tick = tick;
      } else {
        state_.low_since_tick = -1;
      }
      const double lift_N = out.estimate.F_hand_W_N.z();
      state_.lift_rate_N_per_s =
          std::isnan(state_.prev_lift_N) ? 0.0 : (lift_N - state_.prev_lift_N) * p.f_c_hz;
      state_.prev_lift_N = lift_N;
      const bool settled = std::abs(state_.lift_rate_N_per_s) <= p.max_support_rate_N_per_s;
      const std::int64_t since_presented = tick - state_.wait_tick;
      if (state_.phase == HandoverPhase::kConfirm) {
        if (!state_.full) {
          Enter(HandoverPhase::kWait, tick);  // support lost: keep holding, wait again
        } else if (tick - state_.confirm_tick >= confirmation_ticks_ && settled &&
                   s >= p.full_on_fraction && s <= p.full_max_on_fraction) {
          Finish(HandoverPhase::kRelease, HandoverResult::kReleased,
                 HandoverCause::kFullSupportConfirmed, tick,
                 "full support (" + Num(s) + ") held for " +
                     Num(static_cast<double>(tick - state_.confirm_tick) * p.dt_s) +
                     " s, settled (" + Num(state_.lift_rate_N_per_s) + " N/s)");
          break;
        } else if (since_presented >= support_ticks_) {
          // Confirming but never released: a lift that keeps changing, or one that stays in the
          // hysteresis band below (or above) where full support begins. Kept.
          if (!settled) {
            Finish(HandoverPhase::kTimedOut, HandoverResult::kTimedOut,
                   HandoverCause::kSupportNotSettled, tick,
                   "support full but not settled within " + Num(p.support_timeout_s) +
                       " s (last change " + Num(state_.lift_rate_N_per_s) + " N/s > " +
                       Num(p.max_support_rate_N_per_s) + " N/s)");
          } else {
            Finish(HandoverPhase::kTimedOut, HandoverResult::kTimedOut,
                   HandoverCause::kSupportNotFull, tick,
                   "support not full within " + Num(p.support_timeout_s) + " s (" + Num(s) +
                       ", outside [" + Num(p.full_on_fraction) + ", " +
                       Num(p.full_max_on_fraction) + "])");
          }
          break;
        } else {
          if (tick - state_.confirm_tick >= confirmation_ticks_) ++state_.held_periods;
          out.tone = HandoverTone::kSilent;
          break;
        }
      } else if (state_.full) {
        Enter(HandoverPhase::kConfirm, tick);
        state_.confirm_tick = tick;
        out.tone = HandoverTone::kFullSupportPulses;
        break;
      }
      // Waiting.
      if (state_.touched && state_.low_since_tick >= 0 &&
          tick - state_.low_since_tick >= walk_away_ticks_) {
        Finish(HandoverPhase::kAborted, HandoverResult::kAborted, HandoverCause::kWorkerWalkedAway,
               tick,
               "support back below " + Num(p.zero_fraction) + " for " + Num(p.walk_away_s) +
                   " s after rising to " + Num(state_.max_fraction));
      } else if (!state_.touched && since_presented >= approach_ticks_) {
        Finish(HandoverPhase::kTimedOut, HandoverResult::kTimedOut, HandoverCause::kNoWorker, tick,
               "support never above " + Num(p.touch_fraction) + " within " +
                   Num(p.approach_timeout_s) + " s");
      } else if (since_presented >= support_ticks_) {
        Finish(HandoverPhase::kTimedOut, HandoverResult::kTimedOut, HandoverCause::kSupportNotFull,
               tick,
               "support not full within " + Num(p.support_timeout_s) + " s (largest " +
                   Num(state_.max_fraction) + ")");
      } else {
        out.tone = s >= p.tone_on_fraction ? HandoverTone::kPitch : HandoverTone::kSilent;
      }
      break;
    }
    case HandoverPhase::kRelease:
      if (in.gripper_open || in_phase >= release_ticks_) Enter(HandoverPhase::kRetract, tick);
      break;
    case HandoverPhase::kRetract:
      if (in.at_retract_pose || in_phase >= retract_ticks_) Enter(HandoverPhase::kDone, tick);
      break;
  }

  out.phase = state_.phase;
  out.mode = ModeOf(state_.phase);
  out.full_support = state_.full;
  out.outcome = state_.outcome;
  const bool released = state_.outcome.result == HandoverResult::kReleased;
  out.gripper = released ? HandoverGripperCommand::kOpen : HandoverGripperCommand::kHold;
  if (state_.phase == HandoverPhase::kPresent) out.arm = HandoverArmCommand::kToHandoverPose;
  if (state_.phase == HandoverPhase::kRetract) out.arm = HandoverArmCommand::kToRetractPose;
  // After the release the object leaves the model: its "support" would read as the whole weight.
  out.supported_fraction = (state_.phase == HandoverPhase::kIdle || released) ? 0.0 : s;
  if (state_.phase != HandoverPhase::kWait && state_.phase != HandoverPhase::kConfirm)
    out.tone = HandoverTone::kSilent;
  return out;
}

}  // namespace clever::skills
