#include "clever/control/serial_chain.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "clever/core/error.h"

namespace clever::control {
namespace {

std::string JointField(std::size_t i, const char* field) {
  return "SerialChain.joints[" + std::to_string(i) + "]." + field;
}

void ValidateTransform(const Transform& X, const std::string& name) {
  if (!X.R.allFinite() || !X.p.allFinite()) throw InputError(name + " must be finite");
  const double orthonormality = (X.R.transpose() * X.R - Eigen::Matrix3d::Identity()).norm();
  if (orthonormality > 1e-9 || X.R.determinant() < 0.0) {
    std::ostringstream msg;
    msg << name << ".R must be a rotation (|RᵀR - I| = " << orthonormality << " > 1e-9 or det < 0)";
    throw InputError(msg.str());
  }
}

Transform JointRotation(const Eigen::Vector3d& axis_J, double q_rad) {
  Transform X;
  X.R = Eigen::AngleAxisd(q_rad, axis_J).toRotationMatrix();
  return X;
}

}  // namespace

SerialChain::SerialChain(std::vector<RevoluteJoint> joints, const Transform& X_last_tip)
    : joints_(std::move(joints)), X_last_tip_(X_last_tip) {
  if (joints_.empty()) throw InputError("SerialChain.joints must hold at least one joint");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    RevoluteJoint& joint = joints_[i];
    ValidateTransform(joint.X_parent_joint, JointField(i, "X_parent_joint"));
    const double norm = joint.axis_J.norm();
    if (!std::isfinite(norm) || norm < 1e-9) {
      throw InputError(JointField(i, "axis_J") + " must be a finite non-zero vector, got norm " +
                       std::to_string(norm));
    }
    joint.axis_J /= norm;
    if (!std::isfinite(joint.q_min_rad) || !std::isfinite(joint.q_max_rad) ||
        !(joint.q_min_rad < joint.q_max_rad)) {
      throw InputError(
          JointField(i, "q_min_rad") + " must be finite and < q_max_rad, got q_min_rad = " +
          std::to_string(joint.q_min_rad) + ", q_max_rad = " + std::to_string(joint.q_max_rad));
    }
    if (i > 0) reach_bound_m_ += joint.X_parent_joint.p.norm();
  }
  ValidateTransform(X_last_tip_, "SerialChain.X_last_tip");
  reach_bound_m_ += X_last_tip_.p.norm();
}

void SerialChain::CheckSize(Eigen::Index size) const {
  if (size != num_joints()) {
    throw std::invalid_argument("SerialChain: q has " + std::to_string(size) +
                                " entries, the chain has " + std::to_string(num_joints()) +
                                " joints");
  }
}

Transform SerialChain::ForwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  CheckSize(q.size());
  Transform X;
  for (int i = 0; i < num_joints(); ++i) {
    X = X * joints_[i].X_parent_joint * JointRotation(joints_[i].axis_J, q[i]);
  }
  return X * X_last_tip_;
}

SerialChain::Jacobian6 SerialChain::Jacobian(const Eigen::VectorXd& q) const {
  CheckSize(q.size());
  Jacobian6 J(6, num_joints());
  Jacobian(q, J);
  return J;
}

void SerialChain::Jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                           Eigen::Ref<Jacobian6> J) const {
  CheckSize(q.size());
  CheckSize(J.cols());
  const int n = num_joints();
  // The joint origins in rows 0-2 until the tip is known, the axes in rows 3-5.
  Transform X;
  for (int i = 0; i < n; ++i) {
    X = X * joints_[i].X_parent_joint;
    J.block<3, 1>(0, i) = X.p;
    J.block<3, 1>(3, i) = X.R * joints_[i].axis_J;
    X = X * JointRotation(joints_[i].axis_J, q[i]);
  }
  const Eigen::Vector3d p_tip = (X * X_last_tip_).p;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d o_i = J.block<3, 1>(0, i);
    J.block<3, 1>(0, i) = J.block<3, 1>(3, i).cross(p_tip - o_i);
  }
}

double ManipulabilityOf(const SerialChain::Jacobian6& J, const std::array<bool, 6>& task_rows) {
  const int rows = static_cast<int>(std::count(task_rows.begin(), task_rows.end(), true));
  if (rows == 0 || J.cols() < rows) return 0.0;
  Eigen::MatrixXd Js(rows, J.cols());
  for (int i = 0, r = 0; i < 6; ++i) {
    if (task_rows[i]) Js.row(r++) = J.row(i);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js);
  return svd.singularValues().prod();
}

double SerialChain::Manipulability(const Eigen::VectorXd& q) const {
  return ManipulabilityOf(Jacobian(q), {true, true, true, true, true, true});
}

double SerialChain::Manipulability(const Eigen::VectorXd& q,
                                   const std::array<bool, 6>& task_rows) const {
  return ManipulabilityOf(Jacobian(q), task_rows);
}

Eigen::VectorXd SerialChain::ClampToLimits(const Eigen::VectorXd& q) const {
  CheckSize(q.size());
  Eigen::VectorXd out = q;
  for (int i = 0; i < num_joints(); ++i)
    out[i] = std::clamp(q[i], joints_[i].q_min_rad, joints_[i].q_max_rad);
  return out;
}

bool SerialChain::WithinLimits(const Eigen::VectorXd& q) const {
  CheckSize(q.size());
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= joints_[i].q_min_rad && q[i] <= joints_[i].q_max_rad)) return false;
  }
  return true;
}

}  // namespace clever::control
