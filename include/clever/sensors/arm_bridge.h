#pragma once
/// The arm in position mode, as the paper's arm is driven: at each control tick it takes a goal
/// joint configuration and carries the arm there within the interval 1/f_c (linear interpolation of
/// the servo setpoint at the physics rate). Goals outside the joint limits or needing more than the
/// joint velocity limits are clamped or refused, and counted. MuJoCo-free.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace clever::sensors {

struct ArmCommandResult {
  bool position_clamped = false;  ///< the goal was outside the joint limits
  bool velocity_clamped = false;  ///< the goal needed more than qd_max within the interval
  /// Policy kRefuse and a limit was violated: the arm holds at its current setpoint (the previous
  /// goal when the command comes at the end of the previous interval, as the runner's do).
  bool refused = false;
};

class ArmBridge {
 public:
  using Vector7 = Eigen::Matrix<double, 7, 1>;
  /// What a clamped or too fast goal does: kClamp carries the arm to the nearest allowed goal,
  /// kRefuse holds it where it is.
  enum class LimitPolicy { kClamp, kRefuse };

  /// The joint limits and tick period come from the model; the scenario's `arm_bridge:` map sets
  /// the rest.
  struct Params {
    Eigen::Matrix<double, 7, 1> q_min_rad = Eigen::Matrix<double, 7, 1>::Constant(-3.0);
    Eigen::Matrix<double, 7, 1> q_max_rad = Eigen::Matrix<double, 7, 1>::Constant(3.0);
    double limit_margin_rad = 0.01;  ///< goals are kept this far inside the limits
    double qd_max_radps = 1.0;       ///< per joint; PowerCube modules are rated about 1-2 rad/s
    LimitPolicy policy = LimitPolicy::kClamp;
    double tick_period_s = 0.001;  ///< the physics timestep: ticks are counted at this period
  };

  ArmBridge(Params params, const Vector7& q_start);

  /// A new goal at physics tick `now_tick`, to be reached `interval_ticks` later.
  [[nodiscard]] ArmCommandResult Command(const Vector7& q_goal, std::int64_t now_tick,
                                         std::int64_t interval_ticks);
  /// The servo setpoint for physics tick `tick` (holds the goal after the interval).
  [[nodiscard]] Vector7 Setpoint(std::int64_t tick) const;
  /// The setpoint's rate of change at physics tick `tick` (rad/s), for the servos' velocity
  /// feed-forward.
  [[nodiscard]] Vector7 SetpointVelocity(std::int64_t tick) const;
  [[nodiscard]] const Vector7& goal() const { return goal_; }

  [[nodiscard]] long position_clamps() const { return position_clamps_; }
  [[nodiscard]] long velocity_clamps() const { return velocity_clamps_; }
  [[nodiscard]] long refusals() const { return refusals_; }

 private:
  Params params_;
  Vector7 start_, goal_;
  std::int64_t start_tick_ = 0, end_tick_ = 0;
  long position_clamps_ = 0, velocity_clamps_ = 0, refusals_ = 0;
};

}  // namespace clever::sensors
