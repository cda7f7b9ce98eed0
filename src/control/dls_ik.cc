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

bool WithinTolerance(const TaskError& err, const DlsIk::Params& P) {
  return err.position_m <= P.position_tolerance_m &&
         err.orientation_rad <= P.orientation_tolerance_rad;
}

// The box for one call: joint limits intersected with the per-call step bound.
struct JointBox {
  Eigen::VectorXd lo, hi;        // the box
  Eigen::VectorXd q_min, q_max;  // the joint limits
};

JointBox MakeBox(const SerialChain& chain, const Eigen::VectorXd& q_start,
                 double max_joint_step_rad) {
  const int n = chain.num_joints();
  JointBox box{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    box.q_min[i] = chain.joints()[i].q_min_rad;
    box.q_max[i] = chain.joints()[i].q_max_rad;
    const double start = std::clamp(q_start[i], box.q_min[i], box.q_max[i]);
    box.lo[i] = std::max(box.q_min[i], start - max_joint_step_rad);
    box.hi[i] = std::min(box.q_max[i], start + max_joint_step_rad);
  }
  return box;
}

// Null-space goal: posture and joint-limit margin.
Eigen::VectorXd NullSpaceGoal(const DlsIk::Params& P, bool has_posture, const Eigen::VectorXd& q,
                              const JointBox& box) {
  const int n = static_cast<int>(q.size());
  // Built in place, not assigned: GCC 12 reports a false -Wuse-after-free for a resizing
  // assignment here once this is inlined into Solve.
  Eigen::VectorXd goal = has_posture ? Eigen::VectorXd(P.null_space_gain * (P.q_pref_rad - q))
                                     : Eigen::VectorXd(Eigen::VectorXd::Zero(n));
  for (int i = 0; i < n; ++i) {
    const double into_lower = P.limit_margin_rad - (q[i] - box.q_min[i]);
    const double into_upper = P.limit_margin_rad - (box.q_max[i] - q[i]);
    if (into_lower > 0) goal[i] += P.limit_avoidance_gain * into_lower;
    if (into_upper > 0) goal[i] -= P.limit_avoidance_gain * into_upper;
  }
  return goal;
}

struct Step {
  Eigen::VectorXd dq;            // task + null-space step, scaled to max_iteration_step_rad
  Eigen::VectorXd dq_null;       // its null-space part
  double gradient_cosine = 1.0;  // |J_lᵀ e_w| / (σ_max |e_w|): 0 when e_w is orthogonal to J_l
};

// One damped least-squares step with the columns of the frozen joints removed.
Step DampedStep(const DlsIk::Params& P, const SerialChain::Jacobian6& Jw, const DlsIk::Vector6d& ew,
                const Eigen::VectorXd& goal, const std::vector<bool>& frozen, int active_rows) {
  const int n = static_cast<int>(frozen.size());
  Step step;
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
  step.dq_null = N * g;
  for (int i = 0; i < n; ++i) {
    if (frozen[i]) step.dq_null[i] = dq_task[i] = 0.0;
  }
  step.dq = dq_task + step.dq_null;
  const double largest = step.dq.cwiseAbs().maxCoeff();
  if (largest > P.max_iteration_step_rad) step.dq *= P.max_iteration_step_rad / largest;
  const double ew_norm = ew.norm();
  step.gradient_cosine = (ew_norm > 0 && sigma.size() > 0 && sigma[0] > 0)
                             ? (Jl.transpose() * ew).norm() / (sigma[0] * ew_norm)
                             : 0.0;
  return step;
}

// The step of one iteration within the box. Sets `step_limited` when a joint is frozen on the
// per-call step bound.
Step StepWithinBox(const DlsIk::Params& P, const SerialChain::Jacobian6& Jw,
                   const DlsIk::Vector6d& ew, const Eigen::VectorXd& goal, const Eigen::VectorXd& q,
                   const JointBox& box, int active_rows, bool& step_limited) {
  const int n = static_cast<int>(q.size());
  std::vector<bool> frozen(n, false);
  Step step{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), 1.0};
  for (int pass = 0; pass <= n; ++pass) {
    step = DampedStep(P, Jw, ew, goal, frozen, active_rows);
    // Freeze the joints that sit on a bound of the box and push out of it, then solve again.
    bool newly_frozen = false;
    for (int i = 0; i < n; ++i) {
      const bool at_lo = q[i] <= box.lo[i] + 1e-12 && step.dq[i] < 0.0;
      const bool at_hi = q[i] >= box.hi[i] - 1e-12 && step.dq[i] > 0.0;
      if (!frozen[i] && (at_lo || at_hi)) {
        frozen[i] = true;
        newly_frozen = true;
        // A bound that is tighter than the joint limit is the per-call step bound.
        if ((at_lo && box.lo[i] > box.q_min[i]) || (at_hi && box.hi[i] < box.q_max[i])) {
          step_limited = true;
        }
      }
    }
    if (!newly_frozen) break;
  }
  return step;
}

struct Trial {
  bool accepted = false;
  Eigen::VectorXd q;
  TaskError err;
};

// Backtracking: a step is taken only if it does not increase the weighted error, or keeps the
// task within tolerance (posture steps). So the error never grows over a call.
Trial Backtrack(const SerialChain& chain, const Transform& X_base_target, const DlsIk::Params& P,
                const Eigen::VectorXd& q, Eigen::VectorXd dq, const TaskError& err,
                const JointBox& box) {
  const DlsIk::Vector6d& weights = P.task_weights;
  const double old_weighted = (weights.asDiagonal() * err.e).norm();
  Trial trial{false, q, err};
  for (int halving = 0; halving < 12 && !trial.accepted; ++halving, dq *= 0.5) {
    trial.q = (q + dq).cwiseMax(box.lo).cwiseMin(box.hi);
    trial.err = ComputeError(X_base_target, chain.ForwardKinematics(trial.q), weights);
    trial.accepted = WithinTolerance(trial.err, P) ||
                     (weights.asDiagonal() * trial.err.e).norm() <= old_weighted;
  }
  return trial;
}

// Whether the target is beyond the chain's reach bound, over the weighted position axes.
bool BeyondReach(const SerialChain& chain, const Transform& X_base_target,
                 const DlsIk::Vector6d& weights) {
  double masked_distance2 = 0.0;
  const Eigen::Vector3d d = X_base_target.p - chain.FirstJointOrigin();
  for (int i = 0; i < 3; ++i) {
    if (weights[i] > 0) masked_distance2 += d[i] * d[i];
  }
  return std::sqrt(masked_distance2) > chain.ReachBound_m();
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

  const JointBox box = MakeBox(chain_, q_start, P.max_joint_step_rad);
  Eigen::VectorXd q = q_start.cwiseMax(box.lo).cwiseMin(box.hi);

  int active_rows = 0;
  for (int i = 0; i < 6; ++i) active_rows += weights[i] > 0 ? 1 : 0;

  TaskError err = ComputeError(X_base_target, chain_.ForwardKinematics(q), weights);
  bool stalled = false;
  bool step_limited = false;
  int it = 0;
  for (; it < P.max_iterations; ++it) {
    const bool task_done = WithinTolerance(err, P);
    if (task_done && !has_posture) break;

    const SerialChain::Jacobian6 Jw = weights.asDiagonal() * chain_.Jacobian(q);
    Vector6d e_step;
    e_step << ClampNorm(err.e.head<3>(), P.max_position_error_per_iteration_m),
        ClampNorm(err.e.tail<3>(), P.max_orientation_error_per_iteration_rad);
    const Vector6d ew = weights.asDiagonal() * e_step;
    const Eigen::VectorXd goal = NullSpaceGoal(P, has_posture, q, box);

    const Step step = StepWithinBox(P, Jw, ew, goal, q, box, active_rows, step_limited);
    if (task_done && step.dq_null.cwiseAbs().maxCoeff() < P.null_space_tolerance_rad) break;
    const Trial trial = Backtrack(chain_, X_base_target, P, q, step.dq, err, box);
    const double moved = trial.accepted ? (trial.q - q).cwiseAbs().maxCoeff() : 0.0;
    if (trial.accepted) {
      q = trial.q;
      err = trial.err;
    }
    // A local minimum of the error: the error is orthogonal to every feasible motion, or nothing
    // moves.
    if (!WithinTolerance(err, P) && (step.gradient_cosine < 1e-6 || moved < 1e-12)) {
      stalled = true;
      ++it;
      break;
    }
  }

  result.q = q;
  result.iterations = it;
  result.position_error_m = err.position_m;
  result.orientation_error_rad = err.orientation_rad;
  result.converged = WithinTolerance(err, P);
  result.step_limited = step_limited && !result.converged;
  if (!result.converged) {
    const bool beyond_reach = BeyondReach(chain_, X_base_target, weights);
    result.clamped_to_reach = beyond_reach || (stalled && !result.step_limited);
  }
  return result;
}

}  // namespace clever::control
