#include "clever/control/smooth_dead_band.h"

#include <algorithm>
#include <cmath>

namespace clever::control {

double SmoothDeadBand(double value, double max) {
  if (value == 0.0 || !std::isfinite(value)) return 0.0;
  const double magnitude = std::min(std::abs(value), max);
  return std::copysign(std::exp(1.0 - max / magnitude), value);
}

}  // namespace clever::control
