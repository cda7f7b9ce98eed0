#include "clever/safety/safety_envelope.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace clever::safety {

bool SafetyEnvelope::Check(const Sample& s) {
  peaks_.tcp_speed_mps = std::max(peaks_.tcp_speed_mps, s.tcp_speed_mps);
  peaks_.platform_speed_mps = std::max(peaks_.platform_speed_mps, s.platform_speed_mps);
  peaks_.platform_rate_radps =
      std::max(peaks_.platform_rate_radps, std::abs(s.platform_rate_radps));
  peaks_.operator_force_N = std::max(peaks_.operator_force_N, s.operator_force_N);
  peaks_.joint_torque_ratio = std::max(peaks_.joint_torque_ratio, s.joint_torque_ratio);
  if (s.joint_torque_ratio > 1.0) {
    if (saturated_since_s_ < 0.0) saturated_since_s_ = s.t_s;
  } else {
    saturated_since_s_ = -1.0;
  }
  const double saturated_s = saturated_since_s_ < 0.0 ? 0.0 : s.t_s - saturated_since_s_;
  peaks_.torque_saturation_s = std::max(peaks_.torque_saturation_s, saturated_s);
  if (!params_.enabled || violated()) return false;
  std::ostringstream what;
  auto over = [&](const char* name, double value, double limit, const char* unit) {
    if (!(value > limit) && std::isfinite(value)) return false;
    what << name << " " << value << " " << unit << " above its limit " << limit << " " << unit
         << " at t = " << s.t_s << " s";
    return true;
  };
  std::ostringstream joint_name;
  joint_name << "joint " << s.joint << "'s torque demand above its rated torque for";
  if (over("TCP speed", s.tcp_speed_mps, params_.max_tcp_speed_mps, "m/s") ||
      over("platform speed", s.platform_speed_mps, params_.max_platform_speed_mps, "m/s") ||
      over("platform yaw rate", std::abs(s.platform_rate_radps), params_.max_platform_rate_radps,
           "rad/s") ||
      over("operator force", s.operator_force_N, params_.max_operator_force_N, "N") ||
      over(joint_name.str().c_str(), saturated_s, params_.max_torque_saturation_s, "s")) {
    violation_.t_s = s.t_s;
    violation_.what = what.str();
    return true;
  }
  return false;
}

}  // namespace clever::safety
