#pragma once
/// Dead reckoning of the platform pose `W p = (x, y, phi)` from the two drive wheel encoders.
///
/// Wheel angles are in rad, positive when the wheel rolls the platform forward (+x of P). Each
/// update moves the pose by the exact arc of a constant-curvature motion between two readings (not
/// Runge-Kutta):
///   d_l = left_scale r (q_l - q_l'),  d_r = right_scale r (q_r - q_r')     (q quantized encoder
///   readings) ds = (d_r + d_l) / 2,  dphi = (d_r - d_l) / track chord = ds sinc(dphi / 2),  x +=
///   chord cos(phi + dphi/2),  y += chord sin(phi + dphi/2),  phi += dphi
/// which is exact for any update interval during which the wheel speeds are constant, and reduces
/// to the straight line for dphi = 0 without a special case (sinc is evaluated by its series near
/// 0). phi is wrapped to (-pi, pi].
#include "clever/core/types.h"

namespace clever::sensors {

class WheelOdometry {
 public:
  struct Params {
    double wheel_radius_m = 0.1;  ///< Nominal wheel radius the odometry believes (> 0).
    double track_m = 0.5;         ///< Distance between the wheel contact points (> 0).
    /// Travel per encoder radian is scale * wheel_radius_m for that wheel: a value other than 1
    /// models a radius error or a steady slip (the odometry over- (> 1) or under- (< 1) estimates
    /// that wheel's travel).
    double left_scale = 1.0;
    double right_scale = 1.0;
    /// 0 = ideal readings; else the reading is res * floor(q / res), like an incremental encoder's
    /// count.
    double encoder_resolution_rad = 0.0;
    double update_period_s =
        0.001;  ///< Time between Update() calls, for the velocity estimates (> 0).
    /// Throws clever::InputError naming the field and the bound.
    void Validate() const;
  };

  /// Validates `params`. The first Update() only latches the encoder readings.
  explicit WheelOdometry(const Params& params, const Pose2& start_W = Pose2{});

  /// Integrates to the new encoder angles (rad, cumulative, not wrapped).
  void Update(double enc_left_rad, double enc_right_rad);

  /// Sets the pose; the next Update() latches the encoder readings again and the velocities are
  /// zero.
  void Reset(const Pose2& pose_W);

  /// The estimated pose `W p`.
  [[nodiscard]] const Pose2& pose() const { return pose_W_; }
  /// Forward speed of the platform reference point over the last update interval, m/s (0 before two
  /// updates).
  [[nodiscard]] double v_lin_mps() const { return v_lin_mps_; }
  /// Yaw rate over the last update interval, rad/s, counter-clockwise positive.
  [[nodiscard]] double v_rot_radps() const { return v_rot_radps_; }

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  [[nodiscard]] double Quantize(double q_rad) const;

  Params params_;
  Pose2 pose_W_;
  bool latched_ = false;
  double q_left_rad_ = 0.0;  // last quantized readings
  double q_right_rad_ = 0.0;
  double v_lin_mps_ = 0.0;
  double v_rot_radps_ = 0.0;
};

}  // namespace clever::sensors
