#include "clever/calibration/payload_model.h"

namespace clever::calibration {

SensorBias BiasOf(const PayloadParams& params) { return {params.f_bias_N, params.t_bias_Nm}; }

Eigen::Vector3d GravityAcceleration_W() { return {0.0, 0.0, -kGravity_mps2}; }

Eigen::Vector3d GravityDirection_S(const Eigen::Matrix3d& R_WS) {
  return R_WS.transpose() * GravityAcceleration_W() / kGravity_mps2;
}

Wrench PayloadWrench_S(const PayloadParams& params, const Eigen::Matrix3d& R_WS) {
  const Eigen::Vector3d weight_S_N = params.mass_kg * (R_WS.transpose() * GravityAcceleration_W());
  Wrench w;
  w.force_N = -weight_S_N;
  w.torque_Nm = -params.com_S_m.cross(weight_S_N);
  return w;
}

Wrench PredictReading(const PayloadParams& params, const Eigen::Matrix3d& R_WS) {
  Wrench w = PayloadWrench_S(params, R_WS);
  w.force_N += params.f_bias_N;
  w.torque_Nm += params.t_bias_Nm;
  return w;
}

Wrench ExternalWrench_S(const PayloadParams& params, const Eigen::Matrix3d& R_WS,
                        const Wrench& reading_S) {
  const Wrench predicted = PredictReading(params, R_WS);
  Wrench w;
  w.force_N = reading_S.force_N - predicted.force_N;
  w.torque_Nm = reading_S.torque_Nm - predicted.torque_Nm;
  return w;
}

}  // namespace clever::calibration
