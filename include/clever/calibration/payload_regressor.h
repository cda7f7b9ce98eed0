#pragma once
/// The rows of the two linear least-squares problems of the payload calibration, in unit-free
/// scaling.
///
/// With d_S = GravityDirection_S(R_WS) (a unit vector) and g = kGravity_mps2, payload_model.h's
/// model is
///     f_S = f_bias - m g d_S                 = [ I3 | -d_S   ] (f_bias_N, m g)
///     t_S = t_bias - c_S x (m g d_S)
///         = t_bias + d_S x (m g c_S)         = [ I3 | [d_S]x ] (t_bias_Nm, m g c_S)
/// The unknowns are scaled by g so that every column has entries of order 1: the condition numbers
/// of these matrices then depend only on the spread of the gravity directions, not on units.
#include <Eigen/Core>

namespace clever::calibration {

/// [v]x, so that Skew(a) * b == a.cross(b).
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

/// 3x4 rows of the force problem, unknowns (f_bias_N, m g [N]).
Eigen::Matrix<double, 3, 4> ForceRegressor(const Eigen::Matrix3d& R_WS);

/// 3x6 rows of the torque problem, unknowns (t_bias_Nm, m g c_S [N m]).
Eigen::Matrix<double, 3, 6> TorqueRegressor(const Eigen::Matrix3d& R_WS);

/// sigma_max / sigma_min of a tall matrix; infinity when sigma_min is 0.
double ConditionNumber(const Eigen::MatrixXd& A);

}  // namespace clever::calibration
