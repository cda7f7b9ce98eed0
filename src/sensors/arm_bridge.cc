#include "clever/sensors/arm_bridge.h"

#include <algorithm>

namespace clever::sensors {

ArmBridge::ArmBridge(Params params, const Vector7& q_start)
    : params_(std::move(params)), start_(q_start), goal_(q_start) {}

ArmCommandResult ArmBridge::Command(const Vector7& q_goal, std::int64_t now_tick,
                                    std::int64_t interval_ticks) {
  ArmCommandResult r;
  const Vector7 from = Setpoint(now_tick);
  Vector7 goal = q_goal;
  const Vector7 lo = params_.q_min_rad.array() + params_.limit_margin_rad;
  const Vector7 hi = params_.q_max_rad.array() - params_.limit_margin_rad;
  const Vector7 clamped = goal.cwiseMax(lo).cwiseMin(hi);
  if ((clamped - goal).cwiseAbs().maxCoeff() > 0) {
    r.position_clamped = true;
    goal = clamped;
  }
  const double interval_s =
      static_cast<double>(std::max<std::int64_t>(interval_ticks, 1)) * params_.tick_period_s;
  // The largest joint step allowed within the interval.
  const Vector7 step = goal - from;
  const double max_step = params_.qd_max_radps * interval_s;
  const double worst = step.cwiseAbs().maxCoeff();
  if (worst > max_step) {
    r.velocity_clamped = true;
    goal = from + step * (max_step / worst);  // same direction in joint space, shorter
  }
  if ((r.position_clamped || r.velocity_clamped) && params_.policy == LimitPolicy::kRefuse) {
    r.refused = true;
    ++refusals_;
    goal = from;
  }
  position_clamps_ += r.position_clamped;
  velocity_clamps_ += r.velocity_clamped;
  start_ = from;
  goal_ = goal;
  start_tick_ = now_tick;
  end_tick_ = now_tick + std::max<std::int64_t>(interval_ticks, 1);
  return r;
}

ArmBridge::Vector7 ArmBridge::SetpointVelocity(std::int64_t tick) const {
  if (tick >= end_tick_ || tick < start_tick_) return Vector7::Zero();
  return (goal_ - start_) / (static_cast<double>(end_tick_ - start_tick_) * params_.tick_period_s);
}

ArmBridge::Vector7 ArmBridge::Setpoint(std::int64_t tick) const {
  if (tick >= end_tick_) return goal_;
  if (tick <= start_tick_) return start_;
  const double s =
      static_cast<double>(tick - start_tick_) / static_cast<double>(end_tick_ - start_tick_);
  return start_ + s * (goal_ - start_);
}

}  // namespace clever::sensors
