#include "clever/operator/tremor.h"

#include <cmath>
#include <utility>

#include "check.h"

namespace clever::op {

void Tremor::Params::Validate(double dt_s) const {
  internal::RequireAtLeastZero(force_std_N, "tremor.force_std_N");
  internal::RequireAtLeastZero(torque_std_Nm, "tremor.torque_std_Nm");
  internal::RequirePositive(dt_s, "dt_s");
  if (!(bandwidth_hz > 0.0 && bandwidth_hz < 0.5 / dt_s)) {
    throw InputError("", 0, "tremor.bandwidth_hz",
                     "must lie in (0, " + internal::Num(0.5 / dt_s) +
                         ") Hz (below half the tick rate), got " + internal::Num(bandwidth_hz));
  }
}

Tremor::Tremor(const Params& params, double dt_s, Rng rng) : params_(params), rng_(rng) {
  params_.Validate(dt_s);
  a_ = std::exp(-2.0 * kPi * params_.bandwidth_hz * dt_s);
  innovation_gain_ = std::sqrt(1.0 - a_ * a_);
}

Wrench Tremor::Step() {
  const double gain = started_ ? innovation_gain_ : 1.0;  // first draw: stationary N(0, sigma^2)
  const double keep = started_ ? a_ : 0.0;
  for (int i = 0; i < 6; ++i) {
    const double sigma = i < 3 ? params_.force_std_N : params_.torque_std_Nm;
    y_[i] = keep * y_[i] + sigma * gain * rng_.Normal(0.0, 1.0);
  }
  started_ = true;
  Wrench w_W;
  w_W.force_N = y_.head<3>();
  w_W.torque_Nm = y_.tail<3>();
  return w_W;
}

}  // namespace clever::op
