#include "clever/control/rotations.h"

#include <Eigen/Geometry>

namespace clever::control {

Eigen::Matrix3d RotationXYZ(double w_x_rad, double w_y_rad, double w_z_rad) {
  return (Eigen::AngleAxisd(w_x_rad, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(w_y_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(w_z_rad, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& w_rad) {
  const double angle = w_rad.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w_rad / angle).toRotationMatrix();
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace clever::control
