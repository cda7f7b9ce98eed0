#include "clever/perception/pose_error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace clever::perception {

double RotationAngle(const Eigen::Matrix3d& R) {
  // atan2 of |axis * sin| and cos keeps precision at small angles (acos does not).
  const Eigen::Vector3d s(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const double cos_angle = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::atan2(0.5 * s.norm(), cos_angle);
}

PoseError ComputePoseError(const Transform& X_AB_est, const Transform& X_AB_true) {
  PoseError e;
  e.translation_m = (X_AB_est.p - X_AB_true.p).norm();
  e.rotation_rad = RotationAngle(X_AB_est.R * X_AB_true.R.transpose());
  return e;
}

}  // namespace clever::perception
