#include "clever/calibration/gravity_compensation.h"

namespace clever::calibration {

Wrench UserWrench_P_aboutTcp(const PayloadParams& params, const Eigen::Matrix3d& R_WS,
                             const Wrench& reading_S, const Transform& X_PS,
                             const Eigen::Vector3d& p_S_tcp) {
  const Wrench ext_S = ExternalWrench_S(params, R_WS, reading_S);
  const Eigen::Vector3d F_hand_S_N = -ext_S.force_N;
  const Eigen::Vector3d M_hand_S_Nm = -ext_S.torque_Nm;  // about S's origin
  const Eigen::Vector3d M_hand_tcp_S_Nm = M_hand_S_Nm - p_S_tcp.cross(F_hand_S_N);
  Wrench user_P;
  user_P.force_N = X_PS.R * F_hand_S_N;
  user_P.torque_Nm = X_PS.R * M_hand_tcp_S_Nm;
  return user_P;
}

}  // namespace clever::calibration
