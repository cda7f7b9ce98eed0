#pragma once
// Chains shared by the kinematics tests.
#include <vector>

#include "clever/control/rotations.h"
#include "clever/control/serial_chain.h"
#include "clever/core/rng.h"

namespace clever::control::testing {

/// A random 7-DOF chain: each joint frame rotated arbitrarily and offset by 0.1-0.3 m, random axes,
/// limits ±(2 .. 3) rad, a 0.1 m tool. Reproducible from `seed`.
inline SerialChain RandomChain(std::uint64_t seed, int num_joints = 7, double limit_rad = -1.0) {
  Rng rng(seed, "random_chain");
  std::vector<RevoluteJoint> joints;
  for (int i = 0; i < num_joints; ++i) {
    RevoluteJoint joint;
    joint.X_parent_joint.R =
        RotationXYZ(rng.Uniform(-kPi, kPi), rng.Uniform(-kPi, kPi), rng.Uniform(-kPi, kPi));
    Eigen::Vector3d offset(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1));
    joint.X_parent_joint.p = (i == 0 ? 0.0 : rng.Uniform(0.1, 0.3)) * offset.normalized();
    joint.axis_J =
        Eigen::Vector3d(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1)).normalized();
    const double limit = limit_rad > 0 ? limit_rad : rng.Uniform(2.0, 3.0);
    joint.q_min_rad = -limit;
    joint.q_max_rad = limit;
    joints.push_back(joint);
  }
  Transform tip;
  tip.p = Eigen::Vector3d(0.0, 0.0, 0.1);
  return SerialChain(joints, tip);
}

/// A planar arm in the x-y plane of its base: joints about z, links of `lengths` along x.
inline SerialChain PlanarChain(const std::vector<double>& lengths_m) {
  std::vector<RevoluteJoint> joints;
  double previous_m = 0.0;
  for (double length_m : lengths_m) {
    RevoluteJoint joint;
    joint.X_parent_joint.p = Eigen::Vector3d(previous_m, 0.0, 0.0);
    joint.axis_J = Eigen::Vector3d::UnitZ();
    joint.q_min_rad = -3.1;
    joint.q_max_rad = 3.1;
    joints.push_back(joint);
    previous_m = length_m;
  }
  Transform tip;
  tip.p = Eigen::Vector3d(previous_m, 0.0, 0.0);
  return SerialChain(joints, tip);
}

/// An anthropomorphic 7-DOF arm with the geometry of Clever's (models/robot/clever_robot.xml):
/// axes z, y, z, y, z, y, z of P at q = 0 (arm straight up), shoulder (j2) 0.26 m above j1, elbow
/// (j4, index 3) 0.38 m above it, wrist (j6) 0.34 m above that, tool 0.275 m beyond j6 with x
/// the approach direction (link z) and y the link y. At 0 the elbow is straight: the arm's reach
/// is singular there.
inline SerialChain AnthropomorphicChain() {
  const double offsets_m[7] = {0.0, 0.26, 0.18, 0.20, 0.10, 0.24, 0.06};
  const double limits_rad[7] = {2.9, 2.0, 2.9, 2.4, 2.9, 2.0, 3.0};
  std::vector<RevoluteJoint> joints;
  for (int i = 0; i < 7; ++i) {
    RevoluteJoint joint;
    joint.X_parent_joint.p = Eigen::Vector3d(0.0, 0.0, offsets_m[i]);
    joint.axis_J = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    joint.q_min_rad = -limits_rad[i];
    joint.q_max_rad = limits_rad[i];
    joints.push_back(joint);
  }
  Transform tip;
  tip.p = Eigen::Vector3d(0.0, 0.0, 0.275);
  tip.R << 0, 0, -1,  //
      0, 1, 0,        //
      1, 0, 0;        // columns: x = link z, y = link y, z = x × y
  return SerialChain(joints, tip);
}

/// Its home posture (models/README.md): tool 0.73 m ahead of j1, horizontal, elbow bent 1.65 rad.
inline Eigen::VectorXd AnthropomorphicHome() {
  Eigen::VectorXd q(7);
  q << 0.0, 0.45, 0.0, 1.65, 0.0, -0.5292037, 0.0;
  return q;
}

inline Eigen::VectorXd RandomConfiguration(const SerialChain& chain, Rng& rng,
                                           double fraction = 1.0) {
  Eigen::VectorXd q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    const auto& j = chain.joints()[i];
    const double mid = 0.5 * (j.q_min_rad + j.q_max_rad), half = 0.5 * (j.q_max_rad - j.q_min_rad);
    q[i] = rng.Uniform(mid - fraction * half, mid + fraction * half);
  }
  return q;
}

}  // namespace clever::control::testing
