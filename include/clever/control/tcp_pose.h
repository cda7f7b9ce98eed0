#pragma once
/// The TCP pose in the platform frame P, the quantity the force-guidance laws step (section 4.1).
#include <Eigen/Core>

namespace clever::control {

/// `P r` (TCP position in P) and `P A_R` (TCP orientation in P: columns are the TCP axes in P).
struct TcpPose {
  Eigen::Vector3d r_P = Eigen::Vector3d::Zero();
  Eigen::Matrix3d A_P = Eigen::Matrix3d::Identity();
};

}  // namespace clever::control
