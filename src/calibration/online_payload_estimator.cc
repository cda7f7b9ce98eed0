#include "clever/calibration/online_payload_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "clever/calibration/payload_regressor.h"
#include "clever/core/error.h"

namespace clever::calibration {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "OnlinePayloadEstimator: %s must be > 0, got %g", name, value);
    throw InputError(buf);
  }
}

}  // namespace

const char* ToString(OnlineUpdateStatus status) {
  switch (status) {
    case OnlineUpdateStatus::kUpdated:
      return "updated";
    case OnlineUpdateStatus::kSkippedContactPossible:
      return "skipped: contact possible";
    case OnlineUpdateStatus::kMotionTooFast:
      return "motion too fast for the estimate";
    case OnlineUpdateStatus::kContactDetected:
      return "contact detected";
  }
  return "unknown";
}

void OnlinePayloadEstimator::Params::Validate() const {
  if (!(forgetting_factor > 0.0 && forgetting_factor <= 1.0)) {
    char buf[128];
    std::snprintf(buf, sizeof(buf),
                  "OnlinePayloadEstimator: forgetting_factor must be in (0, 1], got %g",
                  forgetting_factor);
    throw InputError(buf);
  }
  RequirePositive("force_noise_sd_N", force_noise_sd_N);
  RequirePositive("torque_noise_sd_Nm", torque_noise_sd_Nm);
  RequirePositive("initial_mass_sd_kg", initial_mass_sd_kg);
  RequirePositive("initial_mass_com_sd_kgm", initial_mass_com_sd_kgm);
  RequirePositive("contact_force_threshold_N", contact_force_threshold_N);
  RequirePositive("contact_torque_threshold_Nm", contact_torque_threshold_Nm);
  RequirePositive("max_angular_speed_radps", max_angular_speed_radps);
  RequirePositive("max_angular_accel_radps2", max_angular_accel_radps2);
  if (!(contact_gate_sigmas >= 0.0)) {
    throw InputError("OnlinePayloadEstimator: contact_gate_sigmas must be >= 0");
  }
}

OnlinePayloadEstimator::OnlinePayloadEstimator(const Params& params, const PayloadParams& start)
    : params_(params) {
  params_.Validate();
  const double s_m = params_.initial_mass_sd_kg, s_c = params_.initial_mass_com_sd_kgm;
  P0_ = Eigen::Vector4d(s_m * s_m, s_c * s_c, s_c * s_c, s_c * s_c).asDiagonal();
  Reset(start);
}

void OnlinePayloadEstimator::ResetCovariance() { state_.P = P0_; }

void OnlinePayloadEstimator::Reset(const PayloadParams& start) {
  bias_ = BiasOf(start);
  state_.theta_kg_kgm << start.mass_kg, start.mass_kg * start.com_S_m;
  ResetCovariance();
}

PayloadParams OnlinePayloadEstimator::Estimate() const {
  PayloadParams p;
  p.f_bias_N = bias_.f_bias_N;
  p.t_bias_Nm = bias_.t_bias_Nm;
  p.mass_kg = state_.theta_kg_kgm(0);
  p.com_S_m = std::abs(p.mass_kg) > 1e-9
                  ? Eigen::Vector3d(state_.theta_kg_kgm.tail<3>() / p.mass_kg)
                  : Eigen::Vector3d::Zero();
  return p;
}

OnlineUpdateResult OnlinePayloadEstimator::Update(const OnlinePayloadSample& sample,
                                                  bool contact_possible) {
  OnlineUpdateResult result;
  const Eigen::Vector3d g_S = sample.R_WS.transpose() * GravityAcceleration_W();
  Eigen::Matrix<double, 6, 4> H = Eigen::Matrix<double, 6, 4>::Zero();
  H.block<3, 1>(0, 0) = -g_S;
  H.block<3, 3>(3, 1) = Skew(g_S);
  Eigen::Matrix<double, 6, 1> y;
  y << sample.reading_S.force_N - bias_.f_bias_N, sample.reading_S.torque_Nm - bias_.t_bias_Nm;
  const Eigen::Matrix<double, 6, 1> r = y - H * state_.theta_kg_kgm;
  result.force_residual_S_N = r.head<3>();
  result.torque_residual_S_Nm = r.tail<3>();

  auto refuse = [&](OnlineUpdateStatus status) {
    result.status = status;
    result.contact_detected = status == OnlineUpdateStatus::kContactDetected;
    result.motion_too_fast = status == OnlineUpdateStatus::kMotionTooFast;
    ++state_.refused;
    return result;
  };
  if (contact_possible) return refuse(OnlineUpdateStatus::kSkippedContactPossible);
  if (!(sample.w_WS_radps.norm() <= params_.max_angular_speed_radps) ||
      !(sample.wdot_WS_radps2.norm() <= params_.max_angular_accel_radps2)) {
    return refuse(OnlineUpdateStatus::kMotionTooFast);
  }
  const Eigen::Matrix<double, 6, 6> HPHt = H * state_.P * H.transpose();
  const double force_gate_N =
      params_.contact_force_threshold_N +
      params_.contact_gate_sigmas * std::sqrt(HPHt.topLeftCorner<3, 3>().trace());
  const double torque_gate_Nm =
      params_.contact_torque_threshold_Nm +
      params_.contact_gate_sigmas * std::sqrt(HPHt.bottomRightCorner<3, 3>().trace());
  if (!(r.head<3>().norm() <= force_gate_N) || !(r.tail<3>().norm() <= torque_gate_Nm)) {
    return refuse(OnlineUpdateStatus::kContactDetected);
  }

  // Whitened rows: measurement covariance I.
  Eigen::Matrix<double, 6, 1> w;
  w << Eigen::Vector3d::Constant(1.0 / params_.force_noise_sd_N),
      Eigen::Vector3d::Constant(1.0 / params_.torque_noise_sd_Nm);
  const Eigen::Matrix<double, 6, 4> Hw = w.asDiagonal() * H;
  const Eigen::Matrix<double, 6, 1> rw = w.asDiagonal() * r;
  const double lambda = params_.forgetting_factor;
  const Eigen::Matrix<double, 6, 6> S =
      lambda * Eigen::Matrix<double, 6, 6>::Identity() + Hw * state_.P * Hw.transpose();
  const Eigen::Matrix<double, 4, 6> K =
      (S.ldlt().solve(Hw * state_.P)).transpose();  // P Hw^T S^-1 (S, P symmetric)
  state_.theta_kg_kgm += K * rw;
  Eigen::Matrix4d P = (state_.P - K * Hw * state_.P) / lambda;
  P = 0.5 * (P + P.transpose());
  double scale = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (P(i, i) > P0_(i, i)) scale = std::min(scale, P0_(i, i) / P(i, i));
  }
  state_.P = scale * P;
  ++state_.updates;
  result.status = OnlineUpdateStatus::kUpdated;
  result.updated = true;
  return result;
}

}  // namespace clever::calibration
