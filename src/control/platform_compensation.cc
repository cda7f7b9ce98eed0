#include "clever/control/platform_compensation.h"

#include <cmath>
#include <string>

#include "clever/control/rotations.h"
#include "clever/core/error.h"

namespace clever::control {

void PlatformCompensation::Params::Validate() const {
  if (!(std::isfinite(max_translation_m) && max_translation_m > 0.0)) {
    throw InputError("PlatformCompensation.max_translation_m must be finite and > 0, got " +
                     std::to_string(max_translation_m));
  }
  if (!(std::isfinite(max_rotation_rad) && max_rotation_rad > 0.0)) {
    throw InputError("PlatformCompensation.max_rotation_rad must be finite and > 0, got " +
                     std::to_string(max_rotation_rad));
  }
}

PlatformCompensation::PlatformCompensation(const Params& params) : params_(params) {
  params_.Validate();
}

PlatformCompensation::Result PlatformCompensation::Step(const Eigen::Vector2d& r_P,
                                                        const Pose2& p_prev_W,
                                                        const Pose2& p_now_W) const {
  Result result;
  if (!r_P.allFinite() || !std::isfinite(p_prev_W.x_m) || !std::isfinite(p_prev_W.y_m) ||
      !std::isfinite(p_prev_W.phi_rad) || !std::isfinite(p_now_W.x_m) ||
      !std::isfinite(p_now_W.y_m) || !std::isfinite(p_now_W.phi_rad)) {
    result.status = Status::kNonFiniteInput;
    return result;
  }
  const double r_x = r_P.x(), r_y = r_P.y();
  const double phi = p_now_W.phi_rad;
  const double dphi = p_now_W.phi_rad - p_prev_W.phi_rad;  // W p_phi(t) - W p_phi(t - 1/f_c)
  // Equation 6.
  result.delta_r_P.x() = -r_x + r_x * std::cos(dphi) + r_y * std::sin(dphi) +
                         (-p_now_W.x_m + p_prev_W.x_m) * std::cos(phi) +
                         (-p_now_W.y_m + p_prev_W.y_m) * std::sin(phi);
  // Equation 7.
  result.delta_r_P.y() = -r_y - r_x * std::sin(dphi) + r_y * std::cos(dphi) +
                         (p_now_W.x_m - p_prev_W.x_m) * std::sin(phi) +
                         (-p_now_W.y_m + p_prev_W.y_m) * std::cos(phi);
  // Equation 8.
  result.delta_w_z_rad = WrapAngle(dphi);

  const double moved_m = std::hypot(p_now_W.x_m - p_prev_W.x_m, p_now_W.y_m - p_prev_W.y_m);
  if (moved_m > params_.max_translation_m ||
      std::abs(result.delta_w_z_rad) > params_.max_rotation_rad) {
    result.status = Status::kOdometryJump;
  }
  return result;
}

TcpPose PlatformCompensation::Apply(const Result& offset, const TcpPose& target) {
  TcpPose out = target;
  out.r_P.x() += offset.delta_r_P.x();
  out.r_P.y() += offset.delta_r_P.y();
  out.A_P = RotationXYZ(0.0, 0.0, -offset.delta_w_z_rad) * target.A_P;
  return out;
}

}  // namespace clever::control
