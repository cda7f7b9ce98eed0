#pragma once
/// Damped least-squares inverse kinematics on a SerialChain, for a 6D target in the chain's base
/// frame (P for the arm).
#include <Eigen/Core>
#include <array>

#include "clever/control/serial_chain.h"
#include "clever/core/types.h"

namespace clever::control {

/// Iterates `dq = J_1^# W e_1 + (J_2 N_1)^# (W e_2 - J_2 dq_1) + N_12 (k_pref (q_pref - q) + k_lim
/// g_lim)` with
/// - W: per-task weights (0 removes a task axis, e.g. x, y, ω_z only for a planar chain);
/// - two priority levels (Siciliano and Slotine): the primary axes (e_1, J_1) are solved first, the
///   other weighted axes (e_2, J_2) only with the joint motion the primary leaves free (N_1, the
///   null-space projector of J_1). When the target is out of reach the primary axes are still met
///   exactly whenever they can be, and only the secondary ones are given up (least squares). The
///   arm uses HeightAndTilt() as primary: the platform can make up for x, y and yaw by driving (it
///   drives the preferred point to the tool), never for the tool's height or tilt. Priorities,
///   not weights: a weighted compromise only shrinks the height and tilt miss of an unreachable
///   goal, and a goal reset to what was reached accumulates it period after period. Without
///   primary axes (the default) this is one damped least-squares task over all weighted axes;
/// - a line search per level: each trial step is first brought back onto the primary axes (a few
///   Gauss-Newton steps on them alone: the step's curvature moves them by O(|dq|²)), then taken if
///   it reduces the primary error, or keeps it met (or not growing) without increasing the rest;
/// - J^#: damped pseudo-inverse, damping rising as the smallest singular value of the level falls
///   below a threshold (λ² = λ_max² (1 - (σ_min/σ_0)²), Maciejewski/Chiaverini), so steps stay
///   bounded at singularities;
/// - N_12: the exact null-space projector of both levels (redundancy resolution toward q_pref);
/// - joint limits: the joints that would cross a limit are frozen (their column removed) and the
///   step recomputed, then the result is clamped; a null-space term pushes joints out of a margin
///   near limits;
/// - the elbow (optional): the straight arm (elbow angle 0) is the boundary singularity of the
///   reach, which no redundancy avoids; stretched toward a target beyond reach, DLS would carry
///   the elbow through it to the mirrored branch. The elbow is treated as limited to its side,
///   at least elbow_min_bend_rad from 0 (a limit like the others, frozen on it, pushed out of the
///   margin above it), so a stretched arm stops bent and reports the target out of reach;
/// - a per-call bound on each joint's change (never a jump): call again on the next period to go
///   on.
class DlsIk {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using AxisSet = std::array<bool, 6>;  ///< (x, y, z, ω_x, ω_y, ω_z) of the base frame

  /// z, ω_x, ω_y: the axes a planar task (x, y, ω_z) leaves, the tool's height and tilt.
  static AxisSet HeightAndTilt() { return {false, false, true, true, true, false}; }

  struct Params {
    int max_iterations = 100;
    double position_tolerance_m = 1e-5;
    double orientation_tolerance_rad = 1e-4;
    /// (x, y, z [1/m], ω_x, ω_y, ω_z [1/rad]) in the base frame. 0 removes an axis from the task.
    Vector6d task_weights = Vector6d::Ones();
    /// The axes solved first; the other weighted axes are solved in the null space of these.
    /// None (the default): one task level.
    AxisSet primary_axes{};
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
    /// Index of the elbow joint, whose angle 0 is the straight arm; -1: none. Its side is the sign
    /// of q_start (of q_pref_rad when q_start is 0, else +); it never crosses 0.
    int elbow_joint = -1;
    /// The elbow is kept at least this far from 0 on its side (a start inside keeps its value as
    /// bound). 0.3 rad: sin 0.3 = 0.30 of the best two-link position manipulability l1 l2 sin q,
    /// for a reach of cos(0.15) = 99 % of the straight arm's.
    double elbow_min_bend_rad = 0.3;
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
    /// The same two errors over the weighted primary axes only (0 without primary axes).
    double primary_position_error_m = 0.0;
    double primary_orientation_error_rad = 0.0;
    bool primary_converged = true;  ///< the primary errors within tolerance.
    /// Not converged because the target is out of reach (beyond the chain's reach bound, or the
    /// error is orthogonal to every feasible joint motion): q is the closest reachable solution
    /// found (on the primary axes first, then on the others).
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

/// A goal reduced to what was reached on the planar axes only: the position of `X_reached` with the
/// height (z) of `X_goal`, and the orientation of `X_goal` turned about z of the base by the twist
/// about z of R_reached R_goalᵀ (its swing-twist decomposition), so the tilt is X_goal's. When
/// the height and tilt were met (the IK's primary axes HeightAndTilt()) this is X_reached up to
/// the IK's tolerance, but it keeps them exactly, so repeated reductions never drift.
[[nodiscard]] Transform WithPlanarPartOf(const Transform& X_goal, const Transform& X_reached);

}  // namespace clever::control
