#pragma once
/// A 6-DOF mass-damper-spring admittance in P: an alternative to the force guidance of equation 1.
#include <Eigen/Core>

#include "clever/control/axis_mask.h"
#include "clever/control/tcp_pose.h"
#include "clever/core/types.h"

namespace clever::control {

/// Per axis of P: `M ẍ + D ẋ + K (x - x_ref) = scale * F_user`, for translation (x = TCP position)
/// and rotation (x = rotation vector of `A_P A_ref_P^T`, per component). The wrench is held over
/// one control period (zero-order hold) and the law is discretized exactly for it: the sampled
/// response equals the continuous one at every step, for any f_c. Velocities are then limited per
/// axis.
class Admittance {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  /// Defaults match ForceGuidance at steady state: D = F_max / v_max = 40 / 0.15 ≈ 267 -> 250 N
  /// s/m, and 8 / 0.4 = 20 N m s/rad; masses give time constants M/D of about one 4 Hz period (0.24
  /// s, 0.25 s), the feel of a heavy but free arm. No spring (K = 0) unless a reference should pull
  /// the tool back.
  struct Params {
    double f_c_hz = 4.0;
    Eigen::Vector3d mass_kg = Eigen::Vector3d::Constant(60.0);
    Eigen::Vector3d damping_Ns_per_m = Eigen::Vector3d::Constant(250.0);
    Eigen::Vector3d stiffness_N_per_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Constant(5.0);
    Eigen::Vector3d damping_Nms_per_rad = Eigen::Vector3d::Constant(20.0);
    Eigen::Vector3d stiffness_Nm_per_rad = Eigen::Vector3d::Zero();
    double v_max_mps = 0.15;       ///< per-axis TCP speed limit in P.
    double omega_max_radps = 0.4;  ///< per-axis TCP rotation speed limit in P.
    AxisMask axes = AxisMask::All();
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  struct State {
    Vector6d velocity_P = Vector6d::Zero();  ///< (`P v` m/s, `P ω` rad/s) of the TCP.
  };

  enum class Status {
    kOk,
    kNonFiniteInput,  ///< pose held, velocity reset to zero.
  };

  struct Result {
    TcpPose next;
    Vector6d velocity_P = Vector6d::Zero();
    bool saturated = false;  ///< a velocity or step limit was applied on some axis.
    Status status = Status::kOk;
  };

  /// Validates `params` (throws InputError) and precomputes the exact discrete maps.
  explicit Admittance(const Params& params);

  /// The spring's rest pose x_ref (only matters where the stiffness is non-zero). Default: identity
  /// at 0.
  void SetReference(const TcpPose& reference_P) { reference_P_ = reference_P; }

  /// One control period: from the measured TCP pose and the user wrench in P (moment about the TCP)
  /// to the next TCP pose. `scale` in [0, 1] multiplies the wrench (the 1 - kappa of section 4.6).
  /// Rotations are applied about the axes of P (`A_next = Exp(Δθ_P) A_P`).
  [[nodiscard]] Result Step(const TcpPose& current, const Wrench& user_P, double scale = 1.0);

  void Reset() { state_ = State{}; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  struct AxisMap {  // (e, v)_{k+1} = Ad (e, v)_k + Bd F_k
    Eigen::Matrix2d Ad = Eigen::Matrix2d::Identity();
    Eigen::Vector2d Bd = Eigen::Vector2d::Zero();
  };
  Params params_;
  State state_;
  TcpPose reference_P_;
  AxisMap axis_[6];
};

}  // namespace clever::control
