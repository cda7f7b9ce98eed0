#include "clever/runner/handover_watch.h"

#include <algorithm>

namespace clever::runner {

const char* ToString(DropCause cause) {
  switch (cause) {
    case DropCause::kNone:
      return "none";
    case DropCause::kFellAfterRelease:
      return "fell after the release";
    case DropCause::kWorkerGripTooWeak:
      return "slipped out of the worker's grip";
    case DropCause::kWorkerLetGo:
      return "the worker let go";
    case DropCause::kSlippedInGripper:
      return "slipped in the gripper";
    case DropCause::kReleasedWithNoHand:
      return "released with no hand on it";
    case DropCause::kWorkerLoweredAfterRelease:
      return "the worker lowered its lift as the gripper opened";
  }
  return "?";
}

HandoverWatch::HandoverWatch(const scenario::HandoverSettings& hs, const sim::CleverSim& sim,
                             const HandoverCoordinator& coordinator, const op::ObjectHand* hand,
                             std::int64_t period_ticks)
    : hs_(hs),
      coordinator_(coordinator),
      hand_(hand),
      body_(sim.BodyId(hs.object_body)),
      dt_s_(sim.model()->opt.timestep),
      weight_N_(sim.model()->body_mass[body_] * kGravity_mps2),
      lift_N_(static_cast<std::size_t>(std::max<std::int64_t>(1, period_ticks)), 0.0) {}

void HandoverWatch::Drop(DropCause cause, std::int64_t tick) {
  if (drop_cause_ != DropCause::kNone) return;
  drop_cause_ = cause;
  drop_tick_ = tick;
}

void HandoverWatch::OnStep(const sim::CleverSim& sim, std::int64_t tick) {
  if (!coordinator_.started()) return;
  const Eigen::Vector3d p_W = sim.BodyPosition_W(body_);
  const Eigen::Vector3d p_T = sim.X_WTcp().inverse() * p_W;
  if (!anchored_) {
    anchored_ = true;
    p_T_start_ = p_T;
  }
  // The true support: the hand's vertical force of the step just made, averaged over a period.
  const double lift = hand_ != nullptr ? hand_->lift_force_N() : 0.0;
  lift_sum_N_ += lift - lift_N_[lift_next_];
  lift_N_[lift_next_] = lift;
  lift_next_ = (lift_next_ + 1) % lift_N_.size();
  support_ = lift_sum_N_ / static_cast<double>(lift_N_.size()) / weight_N_;
  const double intended = hand_ != nullptr ? hand_->intended_fraction() : 0.0;

  const bool released = coordinator_.release_tick() >= 0;
  if (!released) {
    if (sim.HeldBody() == body_) {
      hold_slip_max_m_ = std::max(hold_slip_max_m_, (p_T - p_T_start_).norm());
      if (hold_slip_max_m_ > hs_.slip_m) Drop(DropCause::kSlippedInGripper, tick);
    }
    // Full support counts while the skill can still release (not after a time-out or abort).
    const bool full = coordinator_.skill().active() && support_ >= kFullOnFraction &&
                      support_ <= kFullMaxFraction;
    if (full && full_since_tick_ < 0) full_since_tick_ = tick;
    if (!full) full_since_tick_ = -1;
    if (full_since_tick_ >= 0)
      full_max_unreleased_s_ =
          std::max(full_max_unreleased_s_, static_cast<double>(tick - full_since_tick_) * dt_s_);
    return;
  }
  if (!release_seen_) {
    release_seen_ = true;
    support_at_release_ = support_;
    intended_at_release_ = intended;
    if (full_since_tick_ >= 0)
      release_delay_s_ =
          static_cast<double>(coordinator_.release_tick() - full_since_tick_) * dt_s_;
    z_release_m_ = p_W.z();
  }
  if (hand_ != nullptr && hand_->phase() == op::HandPhase::kLifting &&
      intended < kPrematureFraction)
    lowered_after_release_ = true;
  fall_after_release_m_ = std::max(fall_after_release_m_, z_release_m_ - p_W.z());
  if (fall_after_release_m_ > hs_.drop_fall_m) {
    DropCause cause = DropCause::kFellAfterRelease;
    if (hand_ == nullptr || hand_->phase() == op::HandPhase::kAway) {
      cause = DropCause::kReleasedWithNoHand;
    } else if (hand_->phase() == op::HandPhase::kSlipped ||
               hand_->params().grip_strength_N < weight_N_) {
      // Slipped out, or sinking in a grip that cannot hold the weight (before it slips).
      cause = DropCause::kWorkerGripTooWeak;
    } else if (hand_->phase() == op::HandPhase::kLetGo) {
      cause = DropCause::kWorkerLetGo;
    } else if (lowered_after_release_) {
      cause = DropCause::kWorkerLoweredAfterRelease;
    }
    Drop(cause, tick);
  }
}

DropCause HandoverWatch::drop_cause() const {
  // A fall first seen while the hand still gripped, which then slipped out of it, is the grip's:
  // the object sank in a grip at its limit before the slip was declared.
  if (drop_cause_ == DropCause::kFellAfterRelease && hand_ != nullptr && hand_->slip_tick() >= 0)
    return DropCause::kWorkerGripTooWeak;
  return drop_cause_;
}

void HandoverWatch::AddMetrics(std::map<std::string, double>& m) const {
  const bool premature = release_seen_ && support_at_release_ < kPrematureFraction;
  const DropCause cause = drop_cause();
  m["handover_true_support_at_release"] = support_at_release_;
  m["handover_intended_support_at_release"] = intended_at_release_;
  m["handover_premature_release"] = premature ? 1.0 : 0.0;
  m["handover_release_above_full"] =
      release_seen_ && support_at_release_ > kAboveFullFraction ? 1.0 : 0.0;
  m["handover_release_delay_s"] = release_delay_s_;
  m["handover_full_unreleased_max_s"] = full_max_unreleased_s_;
  m["handover_hold_slip_m"] = hold_slip_max_m_;
  m["handover_fall_after_release_m"] = fall_after_release_m_;
  m["handover_dropped"] = dropped() ? 1.0 : 0.0;
  m["handover_drop_t_s"] = drop_tick_ >= 0 ? static_cast<double>(drop_tick_) * dt_s_ : -1.0;
  m["handover_drop_cause"] = static_cast<double>(static_cast<int>(cause));
  // The robot's share: a drop in its gripper, after a premature release, or of an object the
  // worker's hand was still holding as it meant to.
  const bool robot = cause == DropCause::kSlippedInGripper || (dropped() && premature) ||
                     cause == DropCause::kFellAfterRelease ||
                     cause == DropCause::kReleasedWithNoHand;
  m["handover_drop_by_robot"] = robot ? 1.0 : 0.0;
  m["handover_worker_phase"] =
      hand_ != nullptr ? static_cast<double>(static_cast<int>(hand_->phase())) : -1.0;
}

}  // namespace clever::runner
