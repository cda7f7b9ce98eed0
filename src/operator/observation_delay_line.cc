#include "clever/operator/observation_delay_line.h"

#include <algorithm>
#include <string>

#include "clever/core/error.h"

namespace clever::op {

ObservationDelayLine::ObservationDelayLine(std::int64_t max_delay_ticks)
    : slots_(static_cast<std::size_t>(std::max<std::int64_t>(max_delay_ticks, 0) + 1)) {}

std::size_t ObservationDelayLine::Slot(std::int64_t tick) const {
  const auto n = static_cast<std::int64_t>(slots_.size());
  return static_cast<std::size_t>(((tick % n) + n) % n);
}

void ObservationDelayLine::Push(std::int64_t tick, const Observation& obs) {
  if (count_ > 0 && tick != newest_tick_ + 1) {
    throw RunError("operator: tick " + std::to_string(tick) + " does not follow tick " +
                   std::to_string(newest_tick_) + " (Step must be called once per tick, in order)");
  }
  if (count_ == 0) first_tick_ = tick;
  slots_[Slot(tick)] = obs;
  newest_tick_ = tick;
  ++count_;
}

const Observation& ObservationDelayLine::Delayed(std::int64_t delay_ticks) const {
  const std::int64_t wanted = std::max(newest_tick_ - delay_ticks, first_tick_);
  return slots_[Slot(wanted)];
}

}  // namespace clever::op
