#include "clever/control/dls_ik.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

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

// The two task levels as masks over (x, y, z, ω_x, ω_y, ω_z): the weighted primary axes, and
// the rest. Without primary axes the second level is every axis (the weights remove the unused).
struct Levels {
  DlsIk::Vector6d primary = DlsIk::Vector6d::Zero();
  DlsIk::Vector6d secondary = DlsIk::Vector6d::Ones();
  bool has_primary = false;
};

Levels MakeLevels(const DlsIk::Params& P) {
  Levels levels;
  for (int i = 0; i < 6; ++i) {
    if (P.primary_axes[static_cast<std::size_t>(i)] && P.task_weights[i] > 0) {
      levels.primary[i] = 1.0;
      levels.secondary[i] = 0.0;
      levels.has_primary = true;
    }
  }
  return levels;
}

struct TaskError {
  DlsIk::Vector6d e = DlsIk::Vector6d::Zero();  // (p_target - p, rotation vector of R_target Rᵀ)
  double position_m = 0.0;                      // over the weighted axes
  double orientation_rad = 0.0;
  double primary_position_m = 0.0;  // over the weighted primary axes
  double primary_orientation_rad = 0.0;
};

TaskError ComputeError(const Transform& X_target, const Transform& X_tip,
                       const DlsIk::Vector6d& weights, const Levels& levels) {
  TaskError err;
  err.e << X_target.p - X_tip.p, RotationVector(X_target.R * X_tip.R.transpose());
  for (int i = 0; i < 3; ++i) {
    if (weights[i] > 0) err.position_m += err.e[i] * err.e[i];
    if (weights[i + 3] > 0) err.orientation_rad += err.e[i + 3] * err.e[i + 3];
    if (levels.primary[i] > 0) err.primary_position_m += err.e[i] * err.e[i];
    if (levels.primary[i + 3] > 0) err.primary_orientation_rad += err.e[i + 3] * err.e[i + 3];
  }
  err.position_m = std::sqrt(err.position_m);
  err.orientation_rad = std::sqrt(err.orientation_rad);
  err.primary_position_m = std::sqrt(err.primary_position_m);
  err.primary_orientation_rad = std::sqrt(err.primary_orientation_rad);
  return err;
}

bool WithinTolerance(const TaskError& err, const DlsIk::Params& P) {
  return err.position_m <= P.position_tolerance_m &&
         err.orientation_rad <= P.orientation_tolerance_rad;
}

bool PrimaryWithinTolerance(const TaskError& err, const DlsIk::Params& P) {
  return err.primary_position_m <= P.position_tolerance_m &&
         err.primary_orientation_rad <= P.orientation_tolerance_rad;
}

// The IK's vectors and matrices over the joints, of at most MaxN joints (Eigen::Dynamic: any
// number, on the heap). Solve takes MaxN = kMaxFixedJoints for chains up to that size: no
// allocation inside a call.
constexpr int kMaxFixedJoints = 8;

template <int MaxN>
struct Dims {
  using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxN, 1>;
  using MatNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxN, MaxN>;
  using Mat6N = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, MaxN>;
  using Flags = Eigen::Array<bool, Eigen::Dynamic, 1, 0, MaxN, 1>;
};

// The box for one call: joint limits intersected with the per-call step bound.
template <int MaxN>
struct JointBox {
  typename Dims<MaxN>::VecN lo, hi;  // the box
  typename Dims<MaxN>::VecN q_min,
      q_max;  // the joint limits (the elbow's bound on its side included)
};

// The elbow's side: the sign of its start, or of q_pref at a start of exactly 0 (+ without one).
// The side's bound is elbow_min_bend_rad from 0, or the start itself when that is nearer 0 (no
// jump, never further in).
template <int MaxN>
void BoundElbow(const DlsIk::Params& P, const Eigen::VectorXd& q_start, JointBox<MaxN>& box) {
  const int e = P.elbow_joint;
  if (e < 0) return;
  const double q = std::clamp(q_start[e], box.q_min[e], box.q_max[e]);
  double side = q > 0 ? 1.0 : (q < 0 ? -1.0 : 0.0);
  if (side == 0.0) {
    side = (P.q_pref_rad.size() == q_start.size() && P.q_pref_rad[e] < 0) ? -1.0 : 1.0;
  }
  if (side > 0) {
    box.q_min[e] = std::max(box.q_min[e], std::min(q, P.elbow_min_bend_rad));
  } else {
    box.q_max[e] = std::min(box.q_max[e], std::max(q, -P.elbow_min_bend_rad));
  }
}

template <int MaxN>
JointBox<MaxN> MakeBox(const SerialChain& chain, const DlsIk::Params& P,
                       const Eigen::VectorXd& q_start) {
  const int n = chain.num_joints();
  using VecN = typename Dims<MaxN>::VecN;
  JointBox<MaxN> box{VecN(n), VecN(n), VecN(n), VecN(n)};
  for (int i = 0; i < n; ++i) {
    box.q_min[i] = chain.joints()[i].q_min_rad;
    box.q_max[i] = chain.joints()[i].q_max_rad;
  }
  BoundElbow(P, q_start, box);
  for (int i = 0; i < n; ++i) {
    const double start = std::clamp(q_start[i], box.q_min[i], box.q_max[i]);
    box.lo[i] = std::max(box.q_min[i], start - P.max_joint_step_rad);
    box.hi[i] = std::min(box.q_max[i], start + P.max_joint_step_rad);
  }
  return box;
}

// Null-space goal: posture and joint-limit margin.
template <int MaxN>
typename Dims<MaxN>::VecN NullSpaceGoal(const DlsIk::Params& P, bool has_posture,
                                        const typename Dims<MaxN>::VecN& q,
                                        const JointBox<MaxN>& box) {
  using VecN = typename Dims<MaxN>::VecN;
  const int n = static_cast<int>(q.size());
  // Built in place, not assigned: GCC 12 reports a false -Wuse-after-free for a resizing
  // assignment here once this is inlined into Solve.
  VecN goal = has_posture ? VecN(P.null_space_gain * (P.q_pref_rad - q)) : VecN(VecN::Zero(n));
  for (int i = 0; i < n; ++i) {
    const double into_lower = P.limit_margin_rad - (q[i] - box.q_min[i]);
    const double into_upper = P.limit_margin_rad - (box.q_max[i] - q[i]);
    if (into_lower > 0) goal[i] += P.limit_avoidance_gain * into_lower;
    if (into_upper > 0) goal[i] -= P.limit_avoidance_gain * into_upper;
  }
  return goal;
}

template <int MaxN>
struct Step {
  typename Dims<MaxN>::VecN dq;       // task + null-space step, scaled to max_iteration_step_rad
  typename Dims<MaxN>::VecN dq_null;  // its null-space part
  // |Jᵀ e| / (σ_max |e|) of each level (J projected for the second): 0 when its error is
  // orthogonal to every motion left to it. 1 for a level without axes.
  double primary_gradient_cosine = 1.0;
  double gradient_cosine = 1.0;
};

// Adds to `dq` the damped least-squares solution of `J dq = e` (J: the level's rows, columns of
// frozen joints zero, already projected into what higher levels leave free) and removes J's row
// space from `N`. `rank_max` is the rank J has away from singularities. Returns the level's
// gradient cosine. The rows of J and e outside `level` (and those of weight 0) are zero and left
// out of the decomposition: their singular values are 0 and their directions unused, so the
// solution is that of the whole J, at the cost of a decomposition of the level's rows only (3 of
// 6 for the arm's two levels).
template <int MaxN>
double AddLevel(const DlsIk::Params& P, const DlsIk::Vector6d& level,
                const typename Dims<MaxN>::Mat6N& J, const DlsIk::Vector6d& e, int rank_max,
                typename Dims<MaxN>::VecN& dq, typename Dims<MaxN>::MatNN& N, int* rank = nullptr) {
  using MatRN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, MaxN>;
  using VecR = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  std::array<int, 6> row_of{};
  int rows = 0;
  for (int i = 0; i < 6; ++i) {
    if (level[i] > 0 && P.task_weights[i] > 0) row_of[static_cast<std::size_t>(rows++)] = i;
  }
  if (rank) *rank = 0;
  if (rows == 0) return 0.0;  // no axes: J is zero, nothing to add
  MatRN Jr(rows, J.cols());
  VecR er(rows);
  for (int k = 0; k < rows; ++k) {
    Jr.row(k) = J.row(row_of[static_cast<std::size_t>(k)]);
    er[k] = e[row_of[static_cast<std::size_t>(k)]];
  }
  const Eigen::JacobiSVD<MatRN> svd(Jr, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  const double sigma_min = rank_max > 0 ? sigma[rank_max - 1] : 0.0;
  double lambda2 = 0.0;
  if (sigma_min < P.singular_value_threshold) {
    const double ratio = sigma_min / P.singular_value_threshold;
    lambda2 = P.damping_max * P.damping_max * (1.0 - ratio * ratio);
  }
  const VecR uTe = svd.matrixU().transpose() * er;
  const double sigma_tol = 1e-9 * std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  int r = 0;
  for (int k = 0; k < sigma.size(); ++k) {
    if (sigma[k] <= sigma_tol) continue;
    const typename Dims<MaxN>::VecN v = svd.matrixV().col(k);
    dq += v * (sigma[k] / (sigma[k] * sigma[k] + lambda2) * uTe[k]);
    N -= v * v.transpose();
    ++r;
  }
  if (rank) *rank = r;
  const double e_norm = e.norm();
  if (!(e_norm > 0 && sigma.size() > 0 && sigma[0] > 0)) return 0.0;
  // |Jᵀ e| summed by hand: GCC 12 reports a false -Wmaybe-uninitialized for Eigen's vectorised
  // norm of a fixed-capacity vector (the packet past its size).
  const typename Dims<MaxN>::VecN JTe = Jr.transpose() * er;
  double JTe2 = 0.0;
  for (Eigen::Index k = 0; k < JTe.size(); ++k) JTe2 += JTe[k] * JTe[k];
  return std::sqrt(JTe2) / (sigma[0] * e_norm);
}

// One damped least-squares step, primary level first, with the columns of the frozen joints
// removed. `ew` is the weighted error of all axes.
template <int MaxN>
Step<MaxN> DampedStep(const DlsIk::Params& P, const Levels& levels,
                      const typename Dims<MaxN>::Mat6N& Jw, const DlsIk::Vector6d& ew,
                      const typename Dims<MaxN>::VecN& goal,
                      const typename Dims<MaxN>::Flags& frozen) {
  using D = Dims<MaxN>;
  const int n = static_cast<int>(frozen.size());
  Step<MaxN> step;
  typename D::Mat6N Jl = Jw;
  int free_cols = 0;
  for (int i = 0; i < n; ++i) {
    if (frozen[i]) {
      Jl.col(i).setZero();
    } else {
      ++free_cols;
    }
  }
  auto rows = [&](const DlsIk::Vector6d& mask) {
    int count = 0;
    for (int i = 0; i < 6; ++i) count += (mask[i] > 0 && P.task_weights[i] > 0) ? 1 : 0;
    return count;
  };
  typename D::VecN dq_task = D::VecN::Zero(n);
  typename D::MatNN N = D::MatNN::Identity(n, n);
  if (levels.has_primary) {
    const typename D::Mat6N J1 = levels.primary.asDiagonal() * Jl;
    const DlsIk::Vector6d e1 = levels.primary.asDiagonal() * ew;
    int rank1 = 0;
    step.primary_gradient_cosine = AddLevel<MaxN>(
        P, levels.primary, J1, e1, std::min(rows(levels.primary), free_cols), dq_task, N, &rank1);
    // What the primary leaves free: J_2 N_1, toward the error the primary step leaves.
    const typename D::Mat6N J2 = levels.secondary.asDiagonal() * Jl;
    const DlsIk::Vector6d e2 = levels.secondary.asDiagonal() * ew - J2 * dq_task;
    step.gradient_cosine =
        AddLevel<MaxN>(P, levels.secondary, typename D::Mat6N(J2 * N), e2,
                       std::min(rows(levels.secondary), free_cols - rank1), dq_task, N);
  } else {
    step.gradient_cosine = AddLevel<MaxN>(P, levels.secondary, Jl, ew,
                                          std::min(rows(levels.secondary), free_cols), dq_task, N);
  }
  typename D::VecN g = goal;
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
  return step;
}

// The step of one iteration within the box. Sets `step_limited` when a joint is frozen on the
// per-call step bound.
template <int MaxN>
Step<MaxN> StepWithinBox(const DlsIk::Params& P, const Levels& levels,
                         const typename Dims<MaxN>::Mat6N& Jw, const DlsIk::Vector6d& ew,
                         const typename Dims<MaxN>::VecN& goal, const typename Dims<MaxN>::VecN& q,
                         const JointBox<MaxN>& box, bool& step_limited) {
  using D = Dims<MaxN>;
  const int n = static_cast<int>(q.size());
  typename D::Flags frozen = D::Flags::Constant(n, false);
  Step<MaxN> step{D::VecN::Zero(n), D::VecN::Zero(n), 1.0, 1.0};
  for (int pass = 0; pass <= n; ++pass) {
    step = DampedStep<MaxN>(P, levels, Jw, ew, goal, frozen);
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

template <int MaxN>
struct Trial {
  bool accepted = false;
  typename Dims<MaxN>::VecN q;
  TaskError err;
};

// The error of one iteration: the position and orientation parts of each level clamped to the
// per-iteration bounds (one level: the whole position and orientation errors).
DlsIk::Vector6d ClampedError(const DlsIk::Params& P, const Levels& levels,
                             const DlsIk::Vector6d& e) {
  DlsIk::Vector6d out;
  if (!levels.has_primary) {
    out << ClampNorm(e.head<3>(), P.max_position_error_per_iteration_m),
        ClampNorm(e.tail<3>(), P.max_orientation_error_per_iteration_rad);
    return out;
  }
  out.setZero();
  for (const DlsIk::Vector6d* mask : {&levels.primary, &levels.secondary}) {
    const DlsIk::Vector6d part = mask->asDiagonal() * e;
    out.head<3>() += ClampNorm(part.head<3>(), P.max_position_error_per_iteration_m);
    out.tail<3>() += ClampNorm(part.tail<3>(), P.max_orientation_error_per_iteration_rad);
  }
  return out;
}

// Back onto the primary axes after a step: the step is of first order in the primary's null
// space, but its curvature moves the primary axes by O(|dq|²), which would make the line search
// halve every step that makes progress on the other axes. A few damped Gauss-Newton steps on the
// primary axes alone (within the box) remove that before the step is judged.
template <int MaxN>
void RestorePrimary(const SerialChain& chain, const Transform& X_base_target,
                    const DlsIk::Params& P, const Levels& levels, const JointBox<MaxN>& box,
                    typename Dims<MaxN>::VecN& q, TaskError& err) {
  using D = Dims<MaxN>;
  const int n = static_cast<int>(q.size());
  typename D::Mat6N J(6, n);
  for (int pass = 0; pass < 3 && !PrimaryWithinTolerance(err, P); ++pass) {
    chain.Jacobian(q, J);
    const typename D::Mat6N J1 = levels.primary.asDiagonal() * (P.task_weights.asDiagonal() * J);
    const DlsIk::Vector6d e1 = levels.primary.asDiagonal() *
                               (P.task_weights.asDiagonal() * ClampedError(P, levels, err.e));
    typename D::VecN dq = D::VecN::Zero(n);
    typename D::MatNN N = D::MatNN::Identity(n, n);
    int rows = 0;
    for (int i = 0; i < 6; ++i) rows += levels.primary[i] > 0 ? 1 : 0;
    AddLevel<MaxN>(P, levels.primary, J1, e1, std::min(rows, n), dq, N);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > P.max_iteration_step_rad) dq *= P.max_iteration_step_rad / largest;
    q = (q + dq).cwiseMax(box.lo).cwiseMin(box.hi);
    err = ComputeError(X_base_target, chain.ForwardKinematics(q), P.task_weights, levels);
  }
}

// Backtracking, level by level (each trial first restored onto the primary axes): a step is
// taken if it keeps the task within tolerance (posture steps); or if it decreases the weighted
// primary error while that is not yet within tolerance; or if it does not increase the weighted
// error of the other axes while the primary error does not grow (or stays within tolerance). So
// over a call the primary error never grows beyond max(its start, tolerance), and the other error
// never grows while the primary is met. Without primary axes: a step is taken if it does not
// increase the weighted error.
template <int MaxN>
Trial<MaxN> Backtrack(const SerialChain& chain, const Transform& X_base_target,
                      const DlsIk::Params& P, const Levels& levels,
                      const typename Dims<MaxN>::VecN& q, typename Dims<MaxN>::VecN dq,
                      const TaskError& err, const JointBox<MaxN>& box) {
  const DlsIk::Vector6d& weights = P.task_weights;
  const DlsIk::Vector6d w1 = weights.cwiseProduct(levels.primary);
  const DlsIk::Vector6d w2 = weights.cwiseProduct(levels.secondary);
  const double old_primary = (w1.asDiagonal() * err.e).norm();
  const double old_secondary = (w2.asDiagonal() * err.e).norm();
  const bool primary_was_met = PrimaryWithinTolerance(err, P);
  Trial<MaxN> trial{false, q, err};
  for (int halving = 0; halving < 12 && !trial.accepted; ++halving, dq *= 0.5) {
    trial.q = (q + dq).cwiseMax(box.lo).cwiseMin(box.hi);
    trial.err = ComputeError(X_base_target, chain.ForwardKinematics(trial.q), weights, levels);
    if (levels.has_primary)
      RestorePrimary<MaxN>(chain, X_base_target, P, levels, box, trial.q, trial.err);
    const double primary = (w1.asDiagonal() * trial.err.e).norm();
    const bool primary_holds = primary <= old_primary || PrimaryWithinTolerance(trial.err, P);
    trial.accepted = WithinTolerance(trial.err, P) || (!primary_was_met && primary < old_primary) ||
                     (primary_holds && (w2.asDiagonal() * trial.err.e).norm() <= old_secondary);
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

// Solve's iterations on a checked input (q_start of the chain's size, finite).
template <int MaxN>
DlsIk::Result SolveChecked(const SerialChain& chain, const DlsIk::Params& P,
                           const Transform& X_base_target, const Eigen::VectorXd& q_start) {
  using D = Dims<MaxN>;
  const int n = chain.num_joints();
  DlsIk::Result result;
  const DlsIk::Vector6d& weights = P.task_weights;
  const bool has_posture = P.q_pref_rad.size() == n;
  const Levels levels = MakeLevels(P);

  const JointBox<MaxN> box = MakeBox<MaxN>(chain, P, q_start);
  typename D::VecN q = q_start.cwiseMax(box.lo).cwiseMin(box.hi);

  TaskError err = ComputeError(X_base_target, chain.ForwardKinematics(q), weights, levels);
  bool stalled = false;
  bool step_limited = false;
  typename D::Mat6N J(6, n);
  int it = 0;
  for (; it < P.max_iterations; ++it) {
    const bool task_done = WithinTolerance(err, P);
    if (task_done && !has_posture) break;

    chain.Jacobian(q, J);
    const typename D::Mat6N Jw = weights.asDiagonal() * J;
    const DlsIk::Vector6d ew = weights.asDiagonal() * ClampedError(P, levels, err.e);
    const typename D::VecN goal = NullSpaceGoal<MaxN>(P, has_posture, q, box);

    const Step<MaxN> step = StepWithinBox<MaxN>(P, levels, Jw, ew, goal, q, box, step_limited);
    if (task_done && step.dq_null.cwiseAbs().maxCoeff() < P.null_space_tolerance_rad) break;
    const Trial<MaxN> trial =
        Backtrack<MaxN>(chain, X_base_target, P, levels, q, step.dq, err, box);
    const double moved = trial.accepted ? (trial.q - q).cwiseAbs().maxCoeff() : 0.0;
    if (trial.accepted) {
      q = trial.q;
      err = trial.err;
    }
    // A local minimum of the error: on each level the error is met or orthogonal to every
    // feasible motion left to it, or nothing moves.
    const bool primary_stuck =
        PrimaryWithinTolerance(err, P) || step.primary_gradient_cosine < 1e-6;
    if (!WithinTolerance(err, P) &&
        ((primary_stuck && step.gradient_cosine < 1e-6) || moved < 1e-12)) {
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
  result.primary_position_error_m = err.primary_position_m;
  result.primary_orientation_error_rad = err.primary_orientation_rad;
  result.primary_converged = PrimaryWithinTolerance(err, P);
  result.step_limited = step_limited && !result.converged;
  if (!result.converged) {
    const bool beyond_reach = BeyondReach(chain, X_base_target, weights);
    result.clamped_to_reach = beyond_reach || (stalled && !result.step_limited);
  }
  return result;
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
  if (elbow_joint < -1) {
    throw InputError("DlsIk.elbow_joint must be a joint index or -1 (none), got " +
                     std::to_string(elbow_joint));
  }
  RequireNonNegative("elbow_min_bend_rad", elbow_min_bend_rad);
}

DlsIk::DlsIk(const SerialChain& chain, const Params& params) : chain_(chain), params_(params) {
  params_.Validate();
  if (params_.q_pref_rad.size() != 0 && params_.q_pref_rad.size() != chain_.num_joints()) {
    throw InputError("DlsIk.q_pref_rad has " + std::to_string(params_.q_pref_rad.size()) +
                     " entries, the chain has " + std::to_string(chain_.num_joints()) + " joints");
  }
  const int e = params_.elbow_joint;
  if (e >= chain_.num_joints()) {
    throw InputError("DlsIk.elbow_joint is " + std::to_string(e) + ", the chain has " +
                     std::to_string(chain_.num_joints()) + " joints");
  }
  if (e >= 0) {
    const RevoluteJoint& elbow = chain_.joints()[static_cast<std::size_t>(e)];
    if (!(elbow.q_min_rad < -params_.elbow_min_bend_rad &&
          elbow.q_max_rad > params_.elbow_min_bend_rad)) {
      throw InputError("DlsIk.elbow_min_bend_rad " + std::to_string(params_.elbow_min_bend_rad) +
                       " leaves the elbow (joint " + std::to_string(e) + ", limits " +
                       std::to_string(elbow.q_min_rad) + " .. " + std::to_string(elbow.q_max_rad) +
                       ") no room on one side");
    }
  }
}

DlsIk::Result DlsIk::Solve(const Transform& X_base_target, const Eigen::VectorXd& q_start) const {
  const int n = chain_.num_joints();
  if (q_start.size() != n || !q_start.allFinite() || !X_base_target.R.allFinite() ||
      !X_base_target.p.allFinite()) {
    Result result;
    result.q = q_start;
    result.status = q_start.size() != n ? Status::kSizeMismatch : Status::kNonFiniteInput;
    return result;
  }
  if (n <= kMaxFixedJoints)
    return SolveChecked<kMaxFixedJoints>(chain_, params_, X_base_target, q_start);
  return SolveChecked<Eigen::Dynamic>(chain_, params_, X_base_target, q_start);
}

Transform WithPlanarPartOf(const Transform& X_goal, const Transform& X_reached) {
  // The twist about z of R_reached R_goalᵀ: with its quaternion (w, x, y, z), 2 atan2(z, w).
  const Eigen::Quaterniond turn(Eigen::Matrix3d(X_reached.R * X_goal.R.transpose()));
  const double twist_rad = 2.0 * std::atan2(turn.z(), turn.w());
  Transform out;
  out.R = Eigen::AngleAxisd(twist_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_goal.R;
  out.p = Eigen::Vector3d(X_reached.p.x(), X_reached.p.y(), X_goal.p.z());
  return out;
}

}  // namespace clever::control
