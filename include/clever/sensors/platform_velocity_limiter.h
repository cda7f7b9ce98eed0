#pragma once
/// Limits a platform velocity command per control tick: first the speed bounds, then the
/// acceleration bounds relative to the last output. Linear and angular parts are limited
/// independently (so a clamp may change the curvature of the commanded motion), as a diff-drive
/// base controller does.
#include "clever/sensors/wheel_kinematics.h"

namespace clever::sensors {

/// Which limits acted on the last command.
struct VelocityLimitStatus {
  bool v_lin = false;  ///< |v_lin| clamped to v_lin_max_mps.
  bool v_rot = false;  ///< |v_rot| clamped to v_rot_max_radps.
  bool a_lin = false;  ///< Change of v_lin clamped to a_lin_max_mps2 * tick_period_s.
  bool a_rot = false;  ///< Change of v_rot clamped to a_rot_max_radps2 * tick_period_s.
  [[nodiscard]] bool any() const { return v_lin || v_rot || a_lin || a_rot; }
};

class PlatformVelocityLimiter {
 public:
  struct Params {
    double v_lin_max_mps = 0.5;     ///< > 0 (infinity allowed: no bound)
    double v_rot_max_radps = 1.0;   ///< > 0
    double a_lin_max_mps2 = 1.0;    ///< > 0
    double a_rot_max_radps2 = 2.0;  ///< > 0
    double tick_period_s = 0.25;    ///< Time between Limit() calls (> 0); 0.25 s is f_c = 4 Hz.
    /// Throws clever::InputError naming the field and the bound.
    void Validate() const;
  };

  /// Validates `params`. The previous output starts at rest.
  explicit PlatformVelocityLimiter(const Params& params);

  /// The limited command for this tick; remembered as the previous output for the next tick.
  PlatformVelocity Limit(const PlatformVelocity& desired_P);

  /// What the last Limit() clamped.
  [[nodiscard]] const VelocityLimitStatus& status() const { return status_; }
  /// The last output (the platform is assumed to follow it).
  [[nodiscard]] const PlatformVelocity& last() const { return last_P_; }

  /// Restarts from a known velocity (e.g. the measured one).
  void Reset(const PlatformVelocity& current_P = PlatformVelocity{});

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  PlatformVelocity last_P_;
  VelocityLimitStatus status_;
};

}  // namespace clever::sensors
