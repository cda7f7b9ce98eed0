#pragma once
/// The plausibility monitor (issue 18): checks the robot's own readings every physics tick and
/// trips when one is implausible, so that the runner stops the robot (the arm holds where it is,
/// the platform brakes) within one control period, and logs why. MuJoCo-free: readings in,
/// a trip (time and cause) out. It sees only what the robot has (the F/T reading, encoders,
/// setpoints, the bridge's goals, the jaws), never the simulation's truth.
#include <cstdint>
#include <string>
#include <vector>

#include "clever/core/types.h"

namespace clever::safety {

class SafetyMonitor {
 public:
  struct Params {
    bool enabled = true;
    /// F/T noise: the RMS over ft_window_s of the sample-to-sample change of any force axis
    /// above this (N) is not a hand and not the sensor's own noise.
    double ft_max_step_rms_N = 25.0;
    double ft_max_step_rms_Nm = 2.5;  ///< ... of any torque axis (N m)
    double ft_window_s = 0.05;
    /// A noisy sensor never gives the same six numbers twice: this many identical samples in a
    /// row are a stale reading (checked only when the sensor model has noise).
    int ft_stale_samples = 5;
    /// An axis clipped at the sensor's range: the reading says nothing of the load.
    bool trip_on_saturation = true;
    /// The estimated user force (the controllers' gravity-compensated reading) above this is no
    /// worker's hand (N): a drifted or overloaded sensor.
    double max_user_force_N = 250.0;
    /// A joint this far from its servo setpoint (rad) for tracking_time_s has stopped tracking.
    double max_tracking_error_rad = 0.05;
    double tracking_time_s = 0.05;
    /// No goal reached the arm bridge for this many control periods: the 4 Hz link is down.
    double bridge_timeout_periods = 1.5;
    /// The jaws closed this far (per finger, m) past where they stopped on the object they held:
    /// the object has slipped out.
    double grip_loss_m = 0.004;
  };

  /// One physics tick's readings.
  struct Reading {
    double t_s = 0.0;
    Wrench ft_S;                ///< the F/T reading the controllers get
    bool ft_saturated = false;  ///< the sensor model clipped an axis
    bool ft_has_noise = false;  ///< the sensor model adds noise (the stale check applies)
    double user_force_N = 0.0;  ///< |estimated user force| of the last control tick
    Eigen::Matrix<double, 7, 1> q_rad = Eigen::Matrix<double, 7, 1>::Zero();
    Eigen::Matrix<double, 7, 1> q_setpoint_rad =
        Eigen::Matrix<double, 7, 1>::Zero();  ///< what the servos were told to follow
    double since_bridge_goal_s = 0.0;         ///< time since a goal last reached the bridge
    double control_period_s = 0.25;
    double gripper_opening_m = 0.0;  ///< per finger, from the jaw encoder
    bool jaws_commanded_closed = false;
    bool holding = false;  ///< the jaws stopped on an object and grip it
  };

  struct Trip {
    double t_s = -1.0;
    std::string cause;
  };

  SafetyMonitor() : SafetyMonitor(Params{}, 0.001) {}
  /// dt_s: the physics tick (the windows are counted in ticks).
  SafetyMonitor(const Params& params, double dt_s);

  /// Checks one tick; returns true at the tick it trips (once: afterwards it stays tripped).
  bool Check(const Reading& r);

  [[nodiscard]] bool tripped() const { return trip_.t_s >= 0.0; }
  [[nodiscard]] const Trip& trip() const { return trip_; }

  /// The largest values the checks saw (for the summary and for setting the limits).
  struct Peaks {
    double ft_step_rms_N = 0.0;
    double ft_step_rms_Nm = 0.0;
    int ft_identical_samples = 0;
    double user_force_N = 0.0;
    double tracking_error_rad = 0.0;  ///< the worst joint's, at any tick
    double bridge_gap_periods = 0.0;
  };
  [[nodiscard]] Peaks peaks() const;

 private:
  void TripNow(double t_s, std::string cause);

  Params params_;
  int window_ticks_ = 50;
  int tracking_ticks_ = 50;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  std::vector<Vector6> steps_sq_;  ///< ring of the squared sample-to-sample changes
  std::size_t steps_next_ = 0;
  std::size_t steps_count_ = 0;
  Vector6 steps_sq_sum_ = Vector6::Zero();
  Wrench last_ft_S_;
  bool has_last_ft_ = false;
  int identical_ = 0;
  int tracking_over_ticks_ = 0;  ///< ticks in a row with a joint beyond the tracking limit
  double grip_width_m_ = -1.0;   ///< where the jaws stopped on the held object (-1: none)
  Trip trip_;
  Peaks peaks_;               ///< all but the F/T RMS, kept as mean squares:
  double peak_ms_N2_ = 0.0;   ///< largest mean square of a force axis's change
  double peak_ms_Nm2_ = 0.0;  ///< ... of a torque axis's
};

}  // namespace clever::safety
