#pragma once
/// The safety envelope (issue 18): limits on what the robot does, checked every physics tick on
/// the simulation's truth. Crossing one fails the run, naming the time, the limit and the value
/// (unlike the monitor, which stops the robot on an implausible reading and lets the run go on).
/// MuJoCo-free.
#include <string>

namespace clever::safety {

class SafetyEnvelope {
 public:
  /// Defaults and their sources: docs/robustness.md, "Safety envelope".
  struct Params {
    bool enabled = true;
    double max_tcp_speed_mps = 1.5;        ///< |TCP velocity| in W, platform motion included
    double max_platform_speed_mps = 1.3;   ///< |platform velocity| in W
    double max_platform_rate_radps = 4.5;  ///< |platform yaw rate|
    double max_operator_force_N = 140.0;   ///< |the hand's force on the gripper|
    /// A joint whose torque demand stays above its rated torque this long (s) is stalled against
    /// something or asked for more than it has.
    double max_torque_saturation_s = 0.5;
  };

  struct Sample {
    double t_s = 0.0;
    double tcp_speed_mps = 0.0;
    double platform_speed_mps = 0.0;
    double platform_rate_radps = 0.0;
    double operator_force_N = 0.0;
    double joint_torque_ratio = 0.0;  ///< |torque demand| / rated torque, the largest of the seven
    int joint = 0;                    ///< 1..7: whose
  };

  struct Violation {
    double t_s = -1.0;
    std::string what;  ///< "TCP speed 1.3 m/s above its limit 1 m/s at t = ..."
  };

  SafetyEnvelope() = default;
  explicit SafetyEnvelope(const Params& params) : params_(params) {}

  /// Checks one tick; returns true at the first violation (afterwards it stays violated).
  bool Check(const Sample& s);

  [[nodiscard]] bool violated() const { return violation_.t_s >= 0.0; }
  [[nodiscard]] const Violation& violation() const { return violation_; }

  /// The largest values seen, for the summary.
  struct Peaks {
    double tcp_speed_mps = 0.0;
    double platform_speed_mps = 0.0;
    double platform_rate_radps = 0.0;
    double operator_force_N = 0.0;
    double joint_torque_ratio = 0.0;
    double torque_saturation_s = 0.0;  ///< longest time a joint's demand stayed above rated
  };
  [[nodiscard]] const Peaks& peaks() const { return peaks_; }

 private:
  Params params_;
  Violation violation_;
  double saturated_since_s_ = -1.0;  ///< when the demand last rose above rated (-1: not now)
  Peaks peaks_;
};

}  // namespace clever::safety
