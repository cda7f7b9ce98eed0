#include "clever/control/force_guidance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clever/control/rotations.h"
#include "clever/control/smooth_dead_band.h"
#include "clever/core/error.h"

namespace clever::control {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("ForceGuidance.") + name + " must be finite and > 0, got " +
                     std::to_string(value));
  }
}

}  // namespace

void ForceGuidance::Params::Validate() const {
  RequirePositive("f_c_hz", f_c_hz);
  RequirePositive("v_max_mps", v_max_mps);
  RequirePositive("omega_max_radps", omega_max_radps);
  RequirePositive("F_max_N", F_max_N);
  RequirePositive("M_max_Nm", M_max_Nm);
}

ForceGuidance::ForceGuidance(const Params& params) : params_(params) { params_.Validate(); }

ForceGuidance::Result ForceGuidance::Step(const TcpPose& current, const Wrench& user_P,
                                          double scale) const {
  Result result;
  result.next = current;
  if (!std::isfinite(scale) || !user_P.force_N.allFinite() || !user_P.torque_Nm.allFinite() ||
      !current.r_P.allFinite() || !current.A_P.allFinite()) {
    result.status = Status::kNonFiniteInput;
    return result;
  }
  const double s = std::clamp(scale, 0.0, 1.0);
  const double translation_step_m = params_.v_max_mps / params_.f_c_hz * s;
  const double rotation_step_rad = params_.omega_max_radps / params_.f_c_hz * s;
  for (int i = 0; i < 3; ++i) {
    if (params_.axes.translation[i]) {
      result.delta_r_P[i] = translation_step_m * SmoothDeadBand(user_P.force_N[i], params_.F_max_N);
    }
    if (params_.axes.rotation[i]) {
      result.w_rad[i] = rotation_step_rad * SmoothDeadBand(user_P.torque_Nm[i], params_.M_max_Nm);
    }
  }
  result.next.r_P = current.r_P + result.delta_r_P;
  result.next.A_P = RotationXYZ(result.w_rad.x(), result.w_rad.y(), result.w_rad.z()) * current.A_P;
  return result;
}

}  // namespace clever::control
