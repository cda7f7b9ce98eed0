#pragma once
/// Pure kinematics of a serial chain of revolute joints (the arm, in its base frame P).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "clever/core/types.h"

namespace clever::control {

/// One revolute joint. `X_parent_joint` places the joint frame J_i in the frame of the previous
/// joint after its rotation (for joint 0: in the chain's base frame). The joint rotates about
/// `axis_J` (a unit vector in J_i, through the origin of J_i) by q_i. From an MJCF body with a
/// hinge at the body origin: X_parent_joint = (body_quat, body_pos), axis_J = jnt_axis; a non-zero
/// jnt_pos must be folded in by the caller (X_parent_joint translated by jnt_pos, the next body's
/// position reduced by it).
struct RevoluteJoint {
  Transform X_parent_joint;
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();
  double q_min_rad = -kPi;
  double q_max_rad = kPi;
};

class SerialChain {
 public:
  using Jacobian6 = Eigen::Matrix<double, 6, Eigen::Dynamic>;

  /// Validates (throws InputError naming the joint and the field): at least one joint, finite
  /// values, rotations orthonormal, axes non-zero (normalized here), q_min < q_max. `X_last_tip`
  /// places the tip (TCP) in the frame of the last joint after its rotation.
  explicit SerialChain(std::vector<RevoluteJoint> joints,
                       const Transform& X_last_tip = Transform{});

  [[nodiscard]] int num_joints() const { return static_cast<int>(joints_.size()); }
  [[nodiscard]] const std::vector<RevoluteJoint>& joints() const { return joints_; }
  [[nodiscard]] const Transform& X_last_tip() const { return X_last_tip_; }

  /// X_base_tip(q). Throws std::invalid_argument when q.size() != num_joints().
  [[nodiscard]] Transform ForwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Geometric Jacobian of the tip in the base frame: rows 0-2 linear velocity of the tip point,
  /// rows 3-5 angular velocity; column i = (z_i × (p_tip - o_i), z_i). Throws on a size mismatch.
  [[nodiscard]] Jacobian6 Jacobian(const Eigen::VectorXd& q) const;
  /// The same into `J`, which must have num_joints() columns (no allocation: J may be a
  /// fixed-capacity matrix). Throws on a size mismatch.
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Jacobian6> J) const;

  /// Yoshikawa's measure sqrt(det(J Jᵀ)), computed as the product of the singular values of J
  /// (0 when J has fewer columns than rows).
  [[nodiscard]] double Manipulability(const Eigen::VectorXd& q) const;

  /// The same measure for the task rows selected (e.g. {x, y, ω_z} for a planar task).
  [[nodiscard]] double Manipulability(const Eigen::VectorXd& q,
                                      const std::array<bool, 6>& task_rows) const;

  /// Each q_i clamped into [q_min_i, q_max_i].
  [[nodiscard]] Eigen::VectorXd ClampToLimits(const Eigen::VectorXd& q) const;
  /// True when every q_i lies in [q_min_i, q_max_i].
  [[nodiscard]] bool WithinLimits(const Eigen::VectorXd& q) const;

  /// An upper bound on the distance from the origin of joint 0 to the tip: the sum of the link
  /// lengths.
  [[nodiscard]] double ReachBound_m() const { return reach_bound_m_; }
  /// The origin of joint 0 in the base frame (fixed: no joint moves it).
  [[nodiscard]] const Eigen::Vector3d& FirstJointOrigin() const {
    return joints_.front().X_parent_joint.p;
  }

 private:
  void CheckSize(Eigen::Index size) const;
  std::vector<RevoluteJoint> joints_;
  Transform X_last_tip_;
  double reach_bound_m_ = 0.0;
};

/// The product of the singular values of J's selected rows (0 if fewer columns than selected rows).
double ManipulabilityOf(const SerialChain::Jacobian6& J, const std::array<bool, 6>& task_rows);

}  // namespace clever::control
