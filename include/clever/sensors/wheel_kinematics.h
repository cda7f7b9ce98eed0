#pragma once
/// Differential drive kinematics between the platform velocity in P and the two wheel rates.
///
/// Conventions: v_lin_mps along P x (forward), v_rot_radps about P z (counter-clockwise positive);
/// wheel rates in rad/s, positive when the wheel rolls the platform forward. Left wheel at +track/2
/// along P y.
///   inverse:  w_l = (v - w_z track/2) / r,   w_r = (v + w_z track/2) / r
///   forward:  v = r (w_r + w_l) / 2,         w_z = r (w_r - w_l) / track
namespace clever::sensors {

/// Platform velocity in P: forward speed and yaw rate.
struct PlatformVelocity {
  double v_lin_mps = 0.0;
  double v_rot_radps = 0.0;
};

/// Wheel angular rates, rad/s, positive rolling forward.
struct WheelRates {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

class WheelKinematics {
 public:
  struct Params {
    double wheel_radius_m = 0.1;  ///< > 0
    double track_m = 0.5;         ///< Distance between the wheel contact points, > 0.
    /// Throws clever::InputError naming the field and the bound.
    void Validate() const;
  };

  /// Validates `params`.
  explicit WheelKinematics(const Params& params);

  /// Inverse kinematics: wheel rates that realise the platform velocity.
  [[nodiscard]] WheelRates ToWheelRates(const PlatformVelocity& v_P) const;
  /// Forward kinematics: platform velocity from the wheel rates.
  [[nodiscard]] PlatformVelocity ToPlatformVelocity(const WheelRates& rates) const;

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace clever::sensors
