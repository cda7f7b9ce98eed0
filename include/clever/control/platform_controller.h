#pragma once
/// Closed-loop platform controller, equations 10-14 (section 4.4): drives the preferred point
/// `P r_pref` (a point of the platform ahead of the wheel axis) to the tool position in W.
#include <Eigen/Core>

#include "clever/core/types.h"

namespace clever::control {

class PlatformController {
 public:
  struct Params {
    double g_P_per_s = 1.0;  ///< gain g_P of equation 14 (section 4.7: 1).
    /// `P r_pref` (x, y). x must be away from the wheel axis: det Φ = r_pref_x. The default 0.6 m
    /// ahead of the axis is a mid-reach point for an arm mounted at the front of the platform.
    Eigen::Vector2d r_pref_P = Eigen::Vector2d(0.6, 0.0);
    double min_abs_r_pref_x_m = 0.05;  ///< |r_pref_x| below this makes Φ ill-conditioned.
    double v_lin_max_mps = 0.3;        ///< forward speed limit of the platform.
    double v_rot_max_radps = 0.6;      ///< turn rate limit of the platform.
    /// Throws InputError naming the field and its bound, e.g. a preferred point on the wheel axis.
    void Validate() const;
  };

  enum class Status {
    kOk,
    kPreferredPointOnWheelAxis,  ///< |r_pref_x + delta_x| < min_abs_r_pref_x_m: zero command.
    kNonFiniteInput,             ///< zero command.
  };

  struct Input {
    Pose2 p_W;  ///< `W p(t)`, from odometry.
    Eigen::Vector2d r_tool_W =
        Eigen::Vector2d::Zero();  ///< `W r(t + 1/f_c)` (x, y): the tool target.
    Eigen::Vector2d r_dot_tool_W =
        Eigen::Vector2d::Zero();  ///< `W ṙ`, feed-forward (section 4.7: 0).
    /// Offset added to `P r_pref`: (0, `P Δr_pref,y`) from equation 16 (VirtualPreferredPoint).
    Eigen::Vector2d delta_r_pref_P = Eigen::Vector2d::Zero();
  };

  struct Result {
    double v_lin_mps = 0.0;
    double v_rot_radps = 0.0;
    bool saturated = false;  ///< both were scaled down by one factor to meet the limits.
    Status status = Status::kOk;
  };

  /// Validates `params` (throws InputError).
  explicit PlatformController(const Params& params);

  /// Equations 13-14: `(v_lin, v_rot) = Φ^-1 (W ṙ + g_P (W r - W r_pref))`, then scaled by
  /// `min(1, v_lin_max/|v_lin|, v_rot_max/|v_rot|)` so the direction of the command is kept.
  [[nodiscard]] Result Step(const Input& input) const;

  /// Φ of equations 10-11 for heading `phi_rad` and preferred point `r_pref_P`: maps (v_lin, v_rot)
  /// to the W velocity of the preferred point. det Φ = r_pref_x.
  static Eigen::Matrix2d DecouplingMatrix(double phi_rad, const Eigen::Vector2d& r_pref_P);

  /// Analytic Φ^-1 = (1 / r_pref_x) [Φ22, -Φ12; -Φ21, Φ11]. Precondition: r_pref_x != 0.
  static Eigen::Matrix2d InverseDecouplingMatrix(double phi_rad, const Eigen::Vector2d& r_pref_P);

  /// Equation 12: `W r_pref` = `W p` + R(p_phi) `P r_pref` (x, y).
  static Eigen::Vector2d PreferredPointInWorld(const Pose2& p_W, const Eigen::Vector2d& r_pref_P);

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace clever::control
