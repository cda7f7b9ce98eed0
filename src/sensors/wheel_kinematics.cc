#include "clever/sensors/wheel_kinematics.h"

#include <cmath>
#include <sstream>
#include <string>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {
void RequirePositiveFinite(double v, const char* key) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream s;
    s << "must be finite and > 0, got " << v;
    throw InputError("", 0, key, s.str());
  }
}
}  // namespace

void WheelKinematics::Params::Validate() const {
  RequirePositiveFinite(wheel_radius_m, "wheel_radius_m");
  RequirePositiveFinite(track_m, "track_m");
}

WheelKinematics::WheelKinematics(const Params& params) : params_(params) { params_.Validate(); }

WheelRates WheelKinematics::ToWheelRates(const PlatformVelocity& v_P) const {
  const double half_track_m = 0.5 * params_.track_m;
  return {(v_P.v_lin_mps - v_P.v_rot_radps * half_track_m) / params_.wheel_radius_m,
          (v_P.v_lin_mps + v_P.v_rot_radps * half_track_m) / params_.wheel_radius_m};
}

PlatformVelocity WheelKinematics::ToPlatformVelocity(const WheelRates& rates) const {
  const double r = params_.wheel_radius_m;
  return {0.5 * r * (rates.right_radps + rates.left_radps),
          r * (rates.right_radps - rates.left_radps) / params_.track_m};
}

}  // namespace clever::sensors
