#include "clever/sensors/wheel_odometry.h"

#include <cmath>
#include <sstream>
#include <string>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {
std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void RequirePositiveFinite(double v, const char* key) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError("", 0, key, "must be finite and > 0, got " + Num(v));
}

// sin(x) / x, by its Taylor series where the quotient loses precision.
double Sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;  // next term x^4/120 < 1e-18
  return std::sin(x) / x;
}
}  // namespace

void WheelOdometry::Params::Validate() const {
  RequirePositiveFinite(wheel_radius_m, "wheel_radius_m");
  RequirePositiveFinite(track_m, "track_m");
  RequirePositiveFinite(left_scale, "left_scale");
  RequirePositiveFinite(right_scale, "right_scale");
  if (!(encoder_resolution_rad >= 0.0) || !std::isfinite(encoder_resolution_rad)) {
    throw InputError("", 0, "encoder_resolution_rad",
                     "must be 0 (ideal) or a finite value > 0, got " + Num(encoder_resolution_rad));
  }
  RequirePositiveFinite(update_period_s, "update_period_s");
}

WheelOdometry::WheelOdometry(const Params& params, const Pose2& start_W)
    : params_(params), pose_W_(start_W) {
  params_.Validate();
  pose_W_.phi_rad = WrapAngle(pose_W_.phi_rad);
}

double WheelOdometry::Quantize(double q_rad) const {
  const double res = params_.encoder_resolution_rad;
  return res > 0.0 ? res * std::floor(q_rad / res) : q_rad;
}

void WheelOdometry::Update(double enc_left_rad, double enc_right_rad) {
  const double q_l = Quantize(enc_left_rad);
  const double q_r = Quantize(enc_right_rad);
  if (!latched_) {
    q_left_rad_ = q_l;
    q_right_rad_ = q_r;
    latched_ = true;
    v_lin_mps_ = v_rot_radps_ = 0.0;
    return;
  }
  const double d_l_m = params_.left_scale * params_.wheel_radius_m * (q_l - q_left_rad_);
  const double d_r_m = params_.right_scale * params_.wheel_radius_m * (q_r - q_right_rad_);
  q_left_rad_ = q_l;
  q_right_rad_ = q_r;

  const double ds_m = 0.5 * (d_r_m + d_l_m);
  const double dphi_rad = (d_r_m - d_l_m) / params_.track_m;
  const double chord_m = ds_m * Sinc(0.5 * dphi_rad);
  const double heading_rad = pose_W_.phi_rad + 0.5 * dphi_rad;
  pose_W_.x_m += chord_m * std::cos(heading_rad);
  pose_W_.y_m += chord_m * std::sin(heading_rad);
  pose_W_.phi_rad = WrapAngle(pose_W_.phi_rad + dphi_rad);

  v_lin_mps_ = ds_m / params_.update_period_s;
  v_rot_radps_ = dphi_rad / params_.update_period_s;
}

void WheelOdometry::Reset(const Pose2& pose_W) {
  pose_W_ = pose_W;
  pose_W_.phi_rad = WrapAngle(pose_W_.phi_rad);
  latched_ = false;
  v_lin_mps_ = v_rot_radps_ = 0.0;
}

}  // namespace clever::sensors
