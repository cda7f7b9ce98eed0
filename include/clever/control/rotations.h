#pragma once
/// Small rotation helpers shared by the control laws.
#include <Eigen/Core>

namespace clever::control {

/// R_XYZ(w_x, w_y, w_z) of equation 2: `Rx(w_x) * Ry(w_y) * Rz(w_z)`. Applied on the left of `P
/// A_R` it rotates the TCP about the fixed axes of P (first about z, then y, then x). For the small
/// angles of one control period the order matters only to second order.
Eigen::Matrix3d RotationXYZ(double w_x_rad, double w_y_rad, double w_z_rad);

/// The rotation about the unit vector `w / |w|` by the angle |w| (exponential map); identity for w
/// = 0.
Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& w_rad);

/// The rotation vector of R (logarithm map), angle in [0, pi].
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R);

}  // namespace clever::control
