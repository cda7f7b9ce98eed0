#pragma once
/// Simulated time in physics ticks: every duration and instant of a scenario becomes a whole
/// number of timesteps, the nearest one. The scenario loader bounds every time to
/// scenario::kMaxTimeMagnitude_s (1e6 s, field_visit.h), so the quotient fits an int64 with room
/// to spare.
#include <cmath>
#include <cstdint>

namespace clever {

/// The tick nearest to `t_s` with timestep `dt_s` (> 0).
inline std::int64_t ToTicks(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

}  // namespace clever
