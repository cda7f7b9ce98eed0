#pragma once
/// Compensation of platform movements, equations 4-8 (section 4.2): the TCP target in P is offset
/// so that the TCP stays put in W while the platform moves.
#include <Eigen/Core>

#include "clever/control/tcp_pose.h"
#include "clever/core/types.h"

namespace clever::control {

class PlatformCompensation {
 public:
  /// Plausibility bounds on the odometry change over one control period. At 4 Hz a platform at 0.5
  /// m/s and 1 rad/s moves 0.125 m and 0.25 rad, so the defaults (0.5 m, 1 rad) flag only real
  /// jumps (odometry reset, missed periods).
  struct Params {
    double max_translation_m = 0.5;
    double max_rotation_rad = 1.0;
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  enum class Status {
    kOk,
    kOdometryJump,    ///< the platform moved more than Params allow; the offsets are still exact.
    kNonFiniteInput,  ///< zero offsets returned.
  };

  struct Result {
    Eigen::Vector2d delta_r_P =
        Eigen::Vector2d::Zero();  ///< (`P Δr_x`, `P Δr_y`) of equations 6, 7.
    double delta_w_z_rad =
        0.0;  ///< `Δw_z` of equation 8: the platform rotation, wrapped to (-pi, pi].
    Status status = Status::kOk;
  };

  /// Validates `params` (throws InputError).
  explicit PlatformCompensation(const Params& params);

  /// Equations 6-8, literally. `r_P` is (`P r_x(t)`, `P r_y(t)`), `p_prev_W` is `W p(t - 1/f_c)`,
  /// `p_now_W` is `W p(t)`. The new TCP position in P is `r_P + delta_r_P`; it equals
  /// `X_WP(t)^-1 X_WP(t - 1/f_c) r` (checked in the tests).
  [[nodiscard]] Result Step(const Eigen::Vector2d& r_P, const Pose2& p_prev_W,
                            const Pose2& p_now_W) const;

  /// Adds a Result to a TCP target: `r_P.xy += delta_r_P` and `A_P = Rz(-delta_w_z) A_P`.
  /// Sign: equation 8 gives the platform's rotation in W; to keep the TCP orientation constant in
  /// W, the TCP must turn by the opposite angle about the z axis of P (`R_WP(t) A_new = R_WP(t-1)
  /// A_old`).
  static TcpPose Apply(const Result& offset, const TcpPose& target);

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace clever::control
