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
  // The checks first, the message only for a violation (a stream costs more than the checks).
  auto over = [](double value, double limit) { return value > limit || !std::isfinite(value); };
  const char* name = nullptr;
  double value = 0.0, limit = 0.0;
  const char* unit = "";
  if (over(s.tcp_speed_mps, params_.max_tcp_speed_mps)) {
    name = "TCP speed", value = s.tcp_speed_mps, limit = params_.max_tcp_speed_mps, unit = "m/s";
  } else if (over(s.platform_speed_mps, params_.max_platform_speed_mps)) {
    name = "platform speed", value = s.platform_speed_mps, limit = params_.max_platform_speed_mps;
    unit = "m/s";
  } else if (over(std::abs(s.platform_rate_radps), params_.max_platform_rate_radps)) {
    name = "platform yaw rate", value = std::abs(s.platform_rate_radps);
    limit = params_.max_platform_rate_radps, unit = "rad/s";
  } else if (over(s.operator_force_N, params_.max_operator_force_N)) {
    name = "operator force", value = s.operator_force_N, limit = params_.max_operator_force_N;
    unit = "N";
  } else if (over(saturated_s, params_.max_torque_saturation_s)) {
    name = "", value = saturated_s, limit = params_.max_torque_saturation_s, unit = "s";
  }
  if (name == nullptr) return false;
  std::ostringstream what;
  if (*name == '\0') {
    what << "joint " << s.joint << "'s torque demand above its rated torque for";
  } else {
    what << name;
  }
  what << " " << value << " " << unit << " above its limit " << limit << " " << unit
       << " at t = " << s.t_s << " s";
  violation_.t_s = s.t_s;
  violation_.what = what.str();
  return true;
}

}  // namespace clever::safety
