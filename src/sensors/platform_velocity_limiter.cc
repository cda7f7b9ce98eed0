#include "clever/sensors/platform_velocity_limiter.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {
void RequirePositive(double v, const char* key) {
  if (!(v > 0.0)) {
    std::ostringstream s;
    s << "must be > 0, got " << v;
    throw InputError("", 0, key, s.str());
  }
}

// Clamps v to [lo, hi] and says whether it had to.
double Clamp(double v, double lo, double hi, bool* clamped) {
  const double c = std::clamp(v, lo, hi);
  *clamped = c != v;
  return c;
}
}  // namespace

void PlatformVelocityLimiter::Params::Validate() const {
  RequirePositive(v_lin_max_mps, "v_lin_max_mps");
  RequirePositive(v_rot_max_radps, "v_rot_max_radps");
  RequirePositive(a_lin_max_mps2, "a_lin_max_mps2");
  RequirePositive(a_rot_max_radps2, "a_rot_max_radps2");
  RequirePositive(tick_period_s, "tick_period_s");
  if (!std::isfinite(tick_period_s)) throw InputError("", 0, "tick_period_s", "must be finite");
}

PlatformVelocityLimiter::PlatformVelocityLimiter(const Params& params) : params_(params) {
  params_.Validate();
}

PlatformVelocity PlatformVelocityLimiter::Limit(const PlatformVelocity& desired_P) {
  status_ = VelocityLimitStatus{};
  PlatformVelocity v = desired_P;
  v.v_lin_mps = Clamp(v.v_lin_mps, -params_.v_lin_max_mps, params_.v_lin_max_mps, &status_.v_lin);
  v.v_rot_radps =
      Clamp(v.v_rot_radps, -params_.v_rot_max_radps, params_.v_rot_max_radps, &status_.v_rot);
  // The last output lies within the speed bounds, so stepping from it toward v stays within them.
  const double dv_max = params_.a_lin_max_mps2 * params_.tick_period_s;
  const double dw_max = params_.a_rot_max_radps2 * params_.tick_period_s;
  v.v_lin_mps =
      Clamp(v.v_lin_mps, last_P_.v_lin_mps - dv_max, last_P_.v_lin_mps + dv_max, &status_.a_lin);
  v.v_rot_radps = Clamp(v.v_rot_radps, last_P_.v_rot_radps - dw_max, last_P_.v_rot_radps + dw_max,
                        &status_.a_rot);
  last_P_ = v;
  return v;
}

void PlatformVelocityLimiter::Reset(const PlatformVelocity& current_P) {
  last_P_ = current_P;
  status_ = VelocityLimitStatus{};
}

}  // namespace clever::sensors
