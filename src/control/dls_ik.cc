#include "clever/control/dls_ik.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "clever/control/rotations.h"
#include "clever/core/error.h"

namespace clever::control {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("DlsIk.") + name + " must be finite and > 0, got " +
                     std::to_string(value));
  }
}

void RequireNonNegative(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw InputError(std::string("DlsIk.") + name + " must be finite and >= 0, got " +
                     std::to_string(value));
  }
}

Eigen::Vector3d ClampNorm(const Eigen::Vector3d& v, double max) {
  const double n = v.norm();
  return n > max ? Eigen::Vector3d(v * (max / n)) : v;
}

struct TaskError {
  DlsIk::Vector6d e = DlsIk::Vector6d::Zero();  // (p_target - p, rotation vector of R_target Rᵀ)
  double position_m = 0.0;
  double orientation_rad = 0.0;
};

TaskError ComputeError(const Transform& X_target, const Transform& X_tip,
                       const DlsIk::Vector6d& weights) {
  TaskError err;
  err.e << X_target.p - X_tip.p, RotationVector(X_target.R * X_tip.R.transpose());
  for (int i = 0; i < 3; ++i) {
    if (weights[i] > 0) err.position_m += err.e[i] * err.e[i];
    if (weights[i + 3] > 0) err.orientation_rad += err.e[i + 3] * err.e[i + 3];
  }
  err.position_m = std::sqrt(err.position_m);
  err.orientation_rad = std::sqrt(err.orientation_rad);
  return err;
}

}  // namespace

void DlsIk::Params::Validate() const {
  if (max_iterations < 1) {
    throw InputError("DlsIk.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  }
  RequirePositive("position_tolerance_m", position_tolerance_m);
  RequirePositive("orientation_tolerance_rad", orientation_tolerance_rad);
  for (int i = 0; i < 6; ++i) {
    if (!(std::isfinite(task_weights[i]) && task_weights[i] >= 0.0)) {
      throw InputError("DlsIk.task_weights[" + std::to_string(i) +
                       "] must be finite and >= 0, got " + std::to_string(task_weights[i]));
    }
  }
  if (task_weights.maxCoeff() <= 0.0) throw InputError("DlsIk.task_weights must have a weight > 0");
  RequireNonNegative("damping_max", damping_max);
  RequirePositive("singular_value_threshold", singular_value_threshold);
  RequirePositive("max_joint_step_rad", max_joint_step_rad);
  RequirePositive("max_iteration_step_rad", max_iteration_step_rad);
  RequirePositive("max_position_error_per_iteration_m", max_position_error_per_iteration_m);
  RequirePositive("max_orientation_error_per_iteration_rad",
                  max_orientation_error_per_iteration_rad);
  RequireNonNegative("null_space_gain", null_space_gain);
  if (null_space_gain > 1.0) {
    throw InputError("DlsIk.null_space_gain must be <= 1, got " + std::to_string(null_space_gain));
  }
  RequireNonNegative("limit_margin_rad", limit_margin_rad);
  RequireNonNegative("limit_avoidance_gain", limit_avoidance_gain);
  RequirePositive("null_space_tolerance_rad", null_space_tolerance_rad);
  if (!q_pref_rad.allFinite()) throw InputError("DlsIk.q_pref_rad must be finite");
}

DlsIk::DlsIk(const SerialChain& chain, const Params& params) : chain_(chain), params_(params) {
  params_.Validate();
  if (params_.q_pref_rad.size() != 0 && params_.q_pref_rad.size() != chain_.num_joints()) {
    throw InputError("DlsIk.q_pref_rad has " + std::to_string(params_.q_pref_rad.size()) +
                     " entries, the chain has " + std::to_string(chain_.num_joints()) + " joints");
  }
}

DlsIk::Result DlsIk::Solve(const Transform& X_base_target, const Eigen::VectorXd& q_start) const {
  const int n = chain_.num_joints();
  Result result;
  result.q = q_start;
  if (q_start.size() != n) {
    result.status = Status::kSizeMismatch;
    return result;
  }
  if (!q_start.allFinite() || !X_base_target.R.allFinite() || !X_base_target.p.allFinite()) {
    result.status = Status::kNonFiniteInput;
    return result;
  }
  const Params& P = params_;
  const Vector6d& weights = P.task_weights;
  const bool has_posture = P.q_pref_rad.size() == n;

  // The box for this call: joint limits intersected with the per-call step bound.
  Eigen::VectorXd lo(n), hi(n), q_min(n), q_max(n);
  for (int i = 0; i < n; ++i) {
    q_min[i] = chain_.joints()[i].q_min_rad;
    q_max[i] = chain_.joints()[i].q_max_rad;
    const double start = std::clamp(q_start[i], q_min[i], q_max[i]);
    lo[i] = std::max(q_min[i], start - P.max_joint_step_rad);
    hi[i] = std::min(q_max[i], start + P.max_joint_step_rad);
  }
  Eigen::VectorXd q = q_start.cwiseMax(lo).cwiseMin(hi);

  int active_rows = 0;
  for (int i = 0; i < 6; ++i) active_rows += weights[i] > 0 ? 1 : 0;

  TaskError err = ComputeError(X_base_target, chain_.ForwardKinematics(q), weights);
  bool stalled = false;
  bool step_limited = false;
  int it = 0;
  for (; it < P.max_iterations; ++it) {
    const bool task_done = err.position_m <= P.position_tolerance_m &&
                           err.orientation_rad <= P.orientation_tolerance_rad;
    if (task_done && !has_posture) break;

    const SerialChain::Jacobian6 Jw = weights.asDiagonal() * chain_.Jacobian(q);
    Vector6d e_step;
    e_step << ClampNorm(err.e.head<3>(), P.max_position_error_per_iteration_m),
        ClampNorm(err.e.tail<3>(), P.max_orientation_error_per_iteration_rad);
    const Vector6d ew = weights.asDiagonal() * e_step;

    // Null-space goal: posture and joint-limit margin.
    Eigen::VectorXd goal = Eigen::VectorXd::Zero(n);
    if (has_posture) goal = P.null_space_gain * (P.q_pref_rad - q);
    for (int i = 0; i < n; ++i) {
      const double into_lower = P.limit_margin_rad - (q[i] - q_min[i]);
      const double into_upper = P.limit_margin_rad - (q_max[i] - q[i]);
      if (into_lower > 0) goal[i] += P.limit_avoidance_gain * into_lower;
      if (into_upper > 0) goal[i] -= P.limit_avoidance_gain * into_upper;
    }

    std::vector<bool> frozen(n, false);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n), dq_null = Eigen::VectorXd::Zero(n);
    double gradient_cosine = 1.0;
    for (int pass = 0; pass <= n; ++pass) {
      Eigen::MatrixXd Jl = Jw;
      int free_cols = 0;
      for (int i = 0; i < n; ++i) {
        if (frozen[i]) {
          Jl.col(i).setZero();
        } else {
          ++free_cols;
        }
      }
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jl, Eigen::ComputeThinU | Eigen::ComputeFullV);
      const Eigen::VectorXd& sigma = svd.singularValues();
      const int rank_max = std::min(active_rows, free_cols);
      const double sigma_min = rank_max > 0 ? sigma[rank_max - 1] : 0.0;
      double lambda2 = 0.0;
      if (sigma_min < P.singular_value_threshold) {
        const double ratio = sigma_min / P.singular_value_threshold;
        lambda2 = P.damping_max * P.damping_max * (1.0 - ratio * ratio);
      }
      const Eigen::VectorXd uTe = svd.matrixU().transpose() * ew;
      Eigen::VectorXd dq_task = Eigen::VectorXd::Zero(n);
      Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
      const double sigma_tol = 1e-9 * std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
      for (int k = 0; k < sigma.size(); ++k) {
        if (sigma[k] <= sigma_tol) continue;
        const Eigen::VectorXd v = svd.matrixV().col(k);
        dq_task += v * (sigma[k] / (sigma[k] * sigma[k] + lambda2) * uTe[k]);
        N -= v * v.transpose();
      }
      Eigen::VectorXd g = goal;
      for (int i = 0; i < n; ++i) {
        if (frozen[i]) g[i] = 0.0;
      }
      dq_null = N * g;
      for (int i = 0; i < n; ++i) {
        if (frozen[i]) dq_null[i] = dq_task[i] = 0.0;
      }
      dq = dq_task + dq_null;
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > P.max_iteration_step_rad) dq *= P.max_iteration_step_rad / largest;
      const double ew_norm = ew.norm();
      gradient_cosine = (ew_norm > 0 && sigma.size() > 0 && sigma[0] > 0)
                            ? (Jl.transpose() * ew).norm() / (sigma[0] * ew_norm)
                            : 0.0;
      // Freeze the joints that sit on a bound of the box and push out of it, then solve again.
      bool newly_frozen = false;
      for (int i = 0; i < n; ++i) {
        const bool at_lo = q[i] <= lo[i] + 1e-12 && dq[i] < 0.0;
        const bool at_hi = q[i] >= hi[i] - 1e-12 && dq[i] > 0.0;
        if (!frozen[i] && (at_lo || at_hi)) {
          frozen[i] = true;
          newly_frozen = true;
          // A bound that is tighter than the joint limit is the per-call step bound.
          if ((at_lo && lo[i] > q_min[i]) || (at_hi && hi[i] < q_max[i])) step_limited = true;
        }
      }
      if (!newly_frozen) break;
    }
    if (task_done && dq_null.cwiseAbs().maxCoeff() < P.null_space_tolerance_rad) break;
    // Backtracking: a step is taken only if it does not increase the weighted error, or keeps the
    // task within tolerance (posture steps). So the error never grows over a call.
    const double old_weighted = (weights.asDiagonal() * err.e).norm();
    Eigen::VectorXd q_next = q;
    TaskError err_next = err;
    bool accepted = false;
    for (int halving = 0; halving < 12 && !accepted; ++halving, dq *= 0.5) {
      q_next = (q + dq).cwiseMax(lo).cwiseMin(hi);
      err_next = ComputeError(X_base_target, chain_.ForwardKinematics(q_next), weights);
      const bool within = err_next.position_m <= P.position_tolerance_m &&
                          err_next.orientation_rad <= P.orientation_tolerance_rad;
      accepted = within || (weights.asDiagonal() * err_next.e).norm() <= old_weighted;
    }
    const double moved = accepted ? (q_next - q).cwiseAbs().maxCoeff() : 0.0;
    if (accepted) {
      q = q_next;
      err = err_next;
    }
    const bool done_now = err.position_m <= P.position_tolerance_m &&
                          err.orientation_rad <= P.orientation_tolerance_rad;
    // A local minimum of the error: the error is orthogonal to every feasible motion, or nothing
    // moves.
    if (!done_now && (gradient_cosine < 1e-6 || moved < 1e-12)) {
      stalled = true;
      ++it;
      break;
    }
  }

  result.q = q;
  result.iterations = it;
  result.position_error_m = err.position_m;
  result.orientation_error_rad = err.orientation_rad;
  result.converged = err.position_m <= P.position_tolerance_m &&
                     err.orientation_rad <= P.orientation_tolerance_rad;
  result.step_limited = step_limited && !result.converged;
  if (!result.converged) {
    double masked_distance2 = 0.0;
    const Eigen::Vector3d d = X_base_target.p - chain_.FirstJointOrigin();
    for (int i = 0; i < 3; ++i) {
      if (weights[i] > 0) masked_distance2 += d[i] * d[i];
    }
    const bool beyond_reach = std::sqrt(masked_distance2) > chain_.ReachBound_m();
    result.clamped_to_reach = beyond_reach || (stalled && !result.step_limited);
  }
  return result;
}

}  // namespace clever::control
