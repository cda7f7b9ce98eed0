#include "clever/calibration/payload_regressor.h"

#include <Eigen/SVD>
#include <limits>

#include "clever/calibration/payload_model.h"

namespace clever::calibration {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return S;
}

Eigen::Matrix<double, 3, 4> ForceRegressor(const Eigen::Matrix3d& R_WS) {
  Eigen::Matrix<double, 3, 4> A;
  A.leftCols<3>().setIdentity();
  A.col(3) = -GravityDirection_S(R_WS);
  return A;
}

Eigen::Matrix<double, 3, 6> TorqueRegressor(const Eigen::Matrix3d& R_WS) {
  Eigen::Matrix<double, 3, 6> A;
  A.leftCols<3>().setIdentity();
  A.rightCols<3>() = Skew(GravityDirection_S(R_WS));
  return A;
}

double ConditionNumber(const Eigen::MatrixXd& A) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd& s = svd.singularValues();
  const double s_min = s(s.size() - 1);
  if (!(s_min > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / s_min;
}

}  // namespace clever::calibration
