#include "clever/control/virtual_preferred_point.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clever/control/smooth_dead_band.h"
#include "clever/core/error.h"

namespace clever::control {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("VirtualPreferredPoint.") + name +
                     " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace

void VirtualPreferredPoint::Params::Validate() const {
  RequirePositive("h_m", h_m);
  RequirePositive("F_max_N", F_max_N);
  RequirePositive("offset_limit_m", offset_limit_m);
}

VirtualPreferredPoint::VirtualPreferredPoint(const Params& params) : params_(params) {
  params_.Validate();
}

VirtualPreferredPoint::Result VirtualPreferredPoint::Step(double kappa, double F_y_N) {
  Result result;
  if (!std::isfinite(kappa) || !std::isfinite(F_y_N)) {
    result.input_rejected = true;
    result.delta_r_pref_y_m = state_.delta_r_pref_y_m;
    return result;
  }
  const double k = std::clamp(kappa, 0.0, 1.0);
  const double next_m =
      state_.delta_r_pref_y_m + k * params_.h_m * SmoothDeadBand(F_y_N, params_.F_max_N);
  const double clamped_m = std::clamp(next_m, -params_.offset_limit_m, params_.offset_limit_m);
  result.clamped = clamped_m != next_m;
  state_.delta_r_pref_y_m = clamped_m;
  result.delta_r_pref_y_m = clamped_m;
  return result;
}

}  // namespace clever::control
