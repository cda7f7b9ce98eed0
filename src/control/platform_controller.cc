#include "clever/control/platform_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "clever/core/error.h"

namespace clever::control {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("PlatformController.") + name + " must be finite and > 0, got " +
                     std::to_string(value));
  }
}

}  // namespace

void PlatformController::Params::Validate() const {
  RequirePositive("g_P_per_s", g_P_per_s);
  RequirePositive("min_abs_r_pref_x_m", min_abs_r_pref_x_m);
  RequirePositive("v_lin_max_mps", v_lin_max_mps);
  RequirePositive("v_rot_max_radps", v_rot_max_radps);
  if (!r_pref_P.allFinite()) {
    throw InputError("PlatformController.r_pref_P must be finite");
  }
  if (std::abs(r_pref_P.x()) < min_abs_r_pref_x_m) {
    std::ostringstream msg;
    msg << "PlatformController.r_pref_P: the preferred point lies on the wheel axis: |r_pref_x| = "
        << std::abs(r_pref_P.x()) << " m < min_abs_r_pref_x_m = " << min_abs_r_pref_x_m
        << " m (det Φ = r_pref_x)";
    throw InputError(msg.str());
  }
}

PlatformController::PlatformController(const Params& params) : params_(params) {
  params_.Validate();
}

Eigen::Matrix2d PlatformController::DecouplingMatrix(double phi_rad,
                                                     const Eigen::Vector2d& r_pref_P) {
  const double c = std::cos(phi_rad), s = std::sin(phi_rad);
  const double rx = r_pref_P.x(), ry = r_pref_P.y();
  Eigen::Matrix2d phi;
  phi << c, -rx * s - ry * c,  //
      s, rx * c - ry * s;
  return phi;
}

Eigen::Matrix2d PlatformController::InverseDecouplingMatrix(double phi_rad,
                                                            const Eigen::Vector2d& r_pref_P) {
  const Eigen::Matrix2d phi = DecouplingMatrix(phi_rad, r_pref_P);
  Eigen::Matrix2d inv;
  inv << phi(1, 1), -phi(0, 1),  //
      -phi(1, 0), phi(0, 0);
  return inv / r_pref_P.x();
}

Eigen::Vector2d PlatformController::PreferredPointInWorld(const Pose2& p_W,
                                                          const Eigen::Vector2d& r_pref_P) {
  const double c = std::cos(p_W.phi_rad), s = std::sin(p_W.phi_rad);
  return {p_W.x_m + r_pref_P.x() * c - r_pref_P.y() * s,
          p_W.y_m + r_pref_P.x() * s + r_pref_P.y() * c};
}

PlatformController::Result PlatformController::Step(const Input& input) const {
  Result result;
  if (!std::isfinite(input.p_W.x_m) || !std::isfinite(input.p_W.y_m) ||
      !std::isfinite(input.p_W.phi_rad) || !input.r_tool_W.allFinite() ||
      !input.r_dot_tool_W.allFinite() || !input.delta_r_pref_P.allFinite()) {
    result.status = Status::kNonFiniteInput;
    return result;
  }
  const Eigen::Vector2d r_pref_P = params_.r_pref_P + input.delta_r_pref_P;
  if (std::abs(r_pref_P.x()) < params_.min_abs_r_pref_x_m) {
    result.status = Status::kPreferredPointOnWheelAxis;
    return result;
  }
  const Eigen::Vector2d r_pref_W = PreferredPointInWorld(input.p_W, r_pref_P);  // eq 12
  const Eigen::Vector2d v =
      input.r_dot_tool_W + params_.g_P_per_s * (input.r_tool_W - r_pref_W);            // eq 14
  const Eigen::Vector2d u = InverseDecouplingMatrix(input.p_W.phi_rad, r_pref_P) * v;  // eq 13
  double scale = 1.0;
  if (std::abs(u.x()) > params_.v_lin_max_mps) {
    scale = std::min(scale, params_.v_lin_max_mps / std::abs(u.x()));
  }
  if (std::abs(u.y()) > params_.v_rot_max_radps) {
    scale = std::min(scale, params_.v_rot_max_radps / std::abs(u.y()));
  }
  result.saturated = scale < 1.0;
  // The clamp only removes the last-bit rounding of the scaling, so the limits hold exactly.
  result.v_lin_mps = std::clamp(scale * u.x(), -params_.v_lin_max_mps, params_.v_lin_max_mps);
  result.v_rot_radps = std::clamp(scale * u.y(), -params_.v_rot_max_radps, params_.v_rot_max_radps);
  return result;
}

}  // namespace clever::control
