#pragma once
/// Force/torque guided motion of the manipulator, equations 1-3 (section 4.1).
#include <Eigen/Core>

#include "clever/control/axis_mask.h"
#include "clever/control/tcp_pose.h"
#include "clever/core/types.h"

namespace clever::control {

/// Maps the compensated user wrench to a TCP pose increment per control period, in P.
/// Pure: no state between steps; the 4 Hz scheduling lives outside.
class ForceGuidance {
 public:
  /// Defaults for a worker guiding a heavy arm at the paper's 4 Hz: 0.15 m/s and 0.4 rad/s are slow
  /// enough for a person walking beside a 9-DOF mobile manipulator (ISO 10218 collaborative speeds
  /// are far higher), 40 N and 8 N m are a firm one-handed push/twist, so a full step needs
  /// deliberate effort and the dead band (below ~F_max/10 = 4 N the step is < 1e-4 of the maximum)
  /// ignores sensor noise and tremor.
  struct Params {
    double f_c_hz = 4.0;           ///< control rate f_c (section 4.7).
    double v_max_mps = 0.15;       ///< `P v_max`, the TCP speed at |F| >= F_max.
    double omega_max_radps = 0.4;  ///< `P omega_max`, the TCP rotation speed at |M| >= M_max.
    double F_max_N = 40.0;         ///< force at which the step saturates.
    double M_max_Nm = 8.0;         ///< moment at which the step saturates.
    AxisMask axes = AxisMask::All();
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  enum class Status {
    kOk,
    kNonFiniteInput,  ///< wrench, scale or pose not finite: the pose is held.
  };

  struct Result {
    TcpPose next;                                         ///< `P r(t + 1/f_c)`, `P A_R(t + 1/f_c)`.
    Eigen::Vector3d delta_r_P = Eigen::Vector3d::Zero();  ///< the translation step of equation 1.
    Eigen::Vector3d w_rad = Eigen::Vector3d::Zero();      ///< (w_x, w_y, w_z) of equation 3.
    Status status = Status::kOk;
  };

  /// Validates `params` (throws InputError).
  explicit ForceGuidance(const Params& params);

  /// Equations 1-3: `r + v_max/f_c * scale * SDB(F, F_max)` per axis and `A_next = R_XYZ(w) A` with
  /// `w = omega_max/f_c * scale * SDB(M, M_max)` (R_XYZ as in rotations.h: rotations about the axes
  /// of P). `user_P` is the compensated user wrench in P, moment about the TCP. `scale` is the (1 -
  /// kappa) of section 4.6, clamped to [0, 1]. Disabled axes (Params::axes) do not move. The
  /// platform compensation offsets of equations 6-8 are added afterwards
  /// (PlatformCompensation::Apply).
  [[nodiscard]] Result Step(const TcpPose& current, const Wrench& user_P, double scale = 1.0) const;

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace clever::control
