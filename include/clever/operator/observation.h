#pragma once
/// What the virtual operator sees of the robot each physics tick (ground truth from the
/// simulation).
#include "clever/core/types.h"

namespace clever::op {

struct Observation {
  Transform X_W_tcp;                                  ///< TCP pose in W.
  Eigen::Vector3d v_tcp_W = Eigen::Vector3d::Zero();  ///< TCP linear velocity in W, m/s.
  Eigen::Vector3d w_tcp_W = Eigen::Vector3d::Zero();  ///< TCP angular velocity in W, rad/s.
  Pose2 platform_W;                                   ///< Platform pose `W p` (ground truth).
};

}  // namespace clever::op
