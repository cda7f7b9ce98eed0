#pragma once
/// A ring buffer of observations indexed by integer tick: what the operator saw `delay` ticks ago.
#include <cstdint>
#include <vector>

#include "clever/operator/observation.h"

namespace clever::op {

class ObservationDelayLine {
 public:
  /// Keeps the last max_delay_ticks + 1 observations (max_delay_ticks >= 0).
  explicit ObservationDelayLine(std::int64_t max_delay_ticks);

  /// Stores the observation of `tick`. Ticks must follow each other by one (the first may be any);
  /// otherwise throws clever::RunError, since the buffer would hold stale slots.
  void Push(std::int64_t tick, const Observation& obs);

  /// The observation of tick (newest - delay_ticks); before that much history exists, the first one
  /// pushed (the hand assumes the world was as it first saw it). Requires a Push() and
  /// 0 <= delay_ticks <= max_delay_ticks.
  [[nodiscard]] const Observation& Delayed(std::int64_t delay_ticks) const;

  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] std::int64_t newest_tick() const { return newest_tick_; }

 private:
  [[nodiscard]] std::size_t Slot(std::int64_t tick) const;

  std::vector<Observation> slots_;
  std::int64_t newest_tick_ = 0;
  std::int64_t first_tick_ = 0;
  std::int64_t count_ = 0;
};

}  // namespace clever::op
