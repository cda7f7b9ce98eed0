#pragma once
/// Damped least-squares inverse kinematics on a SerialChain, for a 6D target in the chain's base
/// frame (P for the arm).
#include <Eigen/Core>

#include "clever/control/serial_chain.h"
#include "clever/core/types.h"

namespace clever::control {

/// Iterates `dq = J_w^# W e + N (k_pref (q_pref - q) + k_lim g_lim)` with
/// - W: per-task weights (0 removes a task axis, e.g. planar mode: x, y, ω_z);
/// - J_w^#: damped pseudo-inverse, damping rising as the smallest task singular value falls below a
///   threshold (λ² = λ_max² (1 - (σ_min/σ_0)²), Maciejewski/Chiaverini), so steps stay bounded at
///   singularities;
/// - N: the exact null-space projector of the weighted task Jacobian (redundancy resolution toward
/// q_pref);
/// - joint limits: the joints that would cross a limit are frozen (their column removed) and the
/// step
///   recomputed, then the result is clamped; a null-space term pushes joints out of a margin near
///   limits;
/// - a per-call bound on each joint's change (never a jump): call again on the next period to go
/// on.
class DlsIk {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  struct Params {
    int max_iterations = 100;
    double position_tolerance_m = 1e-5;
    double orientation_tolerance_rad = 1e-4;
    /// (x, y, z [1/m], ω_x, ω_y, ω_z [1/rad]) in the base frame. 0 removes an axis from the task.
    Vector6d task_weights = Vector6d::Ones();
    double damping_max = 0.05;  ///< λ_max, reached at a singularity (weighted-Jacobian units).
    double singular_value_threshold = 0.05;  ///< σ_0: below it the damping rises.
    double max_joint_step_rad = 0.25;        ///< per call and joint (1 rad/s at 4 Hz).
    double max_iteration_step_rad =
        0.2;  ///< per iteration and joint: keeps the linearization valid.
    double max_position_error_per_iteration_m = 0.1;
    double max_orientation_error_per_iteration_rad = 0.3;
    /// Preferred posture for the null-space term; empty: no posture task.
    Eigen::VectorXd q_pref_rad;
    double null_space_gain = 0.2;       ///< fraction of (q_pref - q) per iteration.
    double limit_margin_rad = 0.1;      ///< joints closer than this to a limit are pushed inward.
    double limit_avoidance_gain = 0.2;  ///< fraction of the margin intrusion removed per iteration.
    double null_space_tolerance_rad =
        1e-6;  ///< the posture task is done when its step is below this.
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  enum class Status {
    kOk,
    kSizeMismatch,    ///< q_start has the wrong size: q_start returned.
    kNonFiniteInput,  ///< q_start or target not finite: q_start returned.
  };

  struct Result {
    Eigen::VectorXd q;  ///< within the joint limits, within max_joint_step_rad of q_start.
    double position_error_m = 0.0;  ///< |p_target - p_tip| over the weighted axes.
    double orientation_error_rad =
        0.0;                 ///< |rotation vector of R_target R_tipᵀ| over the weighted axes.
    bool converged = false;  ///< both errors within tolerance.
    /// Not converged because the target is out of reach (beyond the chain's reach bound, or the
    /// error is orthogonal to every feasible joint motion): q is the closest reachable solution
    /// found.
    bool clamped_to_reach = false;
    bool step_limited = false;  ///< the per-call joint change bound was hit: call again.
    int iterations = 0;
    Status status = Status::kOk;
  };

  /// Validates `params` against `chain` (throws InputError), e.g. q_pref_rad of the wrong size.
  DlsIk(const SerialChain& chain, const Params& params);

  /// Solves toward `X_base_target` (tip pose in the chain's base frame) from `q_start`.
  [[nodiscard]] Result Solve(const Transform& X_base_target, const Eigen::VectorXd& q_start) const;

  [[nodiscard]] const SerialChain& chain() const { return chain_; }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  SerialChain chain_;
  Params params_;
};

}  // namespace clever::control
