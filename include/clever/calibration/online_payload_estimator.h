#pragma once
/// On-line payload estimator (PAPER_NOTES.md section 3): recursive least squares with a forgetting
/// factor that refines m and m c_S from a stream of readings while the arm moves slowly and nobody
/// touches the gripper. The sensor bias stays fixed (from the last full calibration). Model and
/// sign convention: payload_model.h.
///
/// Per sample, with g_S = R_WS^T g_W and r = (f_S - f_bias, t_S - t_bias) - H theta:
///     theta = (m, m c_S),   H = [ -g_S    0     ]
///                               [  0   [g_S]x   ]
/// (t_S - t_bias = -(m c_S) x g_S = g_S x (m c_S)). Rows are weighted by 1/noise sd; then
///     K = P H^T (lambda I + H P H^T)^-1,  theta += K r,  P = (P - K H P) / lambda,
/// and P is scaled down whenever a diagonal entry would exceed its initial value (no wind-up while
/// the motion does not excite every unknown).
///
/// An update is refused (status, not exception: this runs in the step loop) when contact is
/// possible, when the wrist turns too fast for the static model (centrifugal and inertial terms are
/// ignored), or when the residual exceeds the contact threshold widened by the estimate's own
/// uncertainty:
///     |r_f| > contact_force_threshold_N + contact_gate_sigmas sqrt(trace of the force block of H P
///     H^T)
/// (and likewise for the torque), which lets a wrong start converge while P is large.
#include <Eigen/Core>

#include "clever/calibration/payload_model.h"
#include "clever/core/types.h"

namespace clever::calibration {

/// One streamed reading. Only the norms of the angular rates are used, so their frame does not
/// matter.
struct OnlinePayloadSample {
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Wrench reading_S;
  Eigen::Vector3d w_WS_radps = Eigen::Vector3d::Zero();  ///< angular velocity of S relative to W
  Eigen::Vector3d wdot_WS_radps2 =
      Eigen::Vector3d::Zero();  ///< angular acceleration of S relative to W
};

enum class OnlineUpdateStatus {
  kUpdated,
  kSkippedContactPossible,
  kMotionTooFast,
  kContactDetected
};

/// "updated", "skipped: contact possible", "motion too fast for the estimate", "contact detected".
const char* ToString(OnlineUpdateStatus status);

struct OnlineUpdateResult {
  OnlineUpdateStatus status = OnlineUpdateStatus::kUpdated;
  bool updated = false;
  bool contact_detected = false;
  bool motion_too_fast = false;
  /// reading - PredictReading(estimate before this sample), in S.
  Eigen::Vector3d force_residual_S_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_residual_S_Nm = Eigen::Vector3d::Zero();
};

class OnlinePayloadEstimator {
 public:
  struct Params {
    /// Per accepted update: memory of about 1 / (1 - lambda) = 500 samples.
    double forgetting_factor = 0.998;
    /// Row weights: the sd of one raw reading.
    double force_noise_sd_N = 0.5;
    double torque_noise_sd_Nm = 0.02;
    /// Initial (and ceiling) covariance: sd of the start guess.
    double initial_mass_sd_kg = 2.0;
    double initial_mass_com_sd_kgm = 0.2;
    /// Residual beyond which the sample counts as contact (6 and 15 noise sd).
    double contact_force_threshold_N = 3.0;
    double contact_torque_threshold_Nm = 0.3;
    double contact_gate_sigmas = 4.0;
    /// Slow-motion limits. With |c_S| <= 0.15 m, 0.5 rad/s gives a centrifugal acceleration w^2 |c|
    /// of 0.04 m/s^2 (0.4% of g) and 0.5 rad/s^2 an tangential one of 0.075 m/s^2 (0.8% of g).
    double max_angular_speed_radps = 0.5;
    double max_angular_accel_radps2 = 0.5;
    void Validate() const;  ///< Throws InputError on values out of bounds.
  };

  struct State {
    Eigen::Vector4d theta_kg_kgm = Eigen::Vector4d::Zero();  ///< (m [kg], m c_S [kg m])
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();         ///< covariance of theta
    long updates = 0;
    long refused = 0;
  };

  /// Starts from `start` (its bias is kept fixed) with the initial covariance. Throws InputError on
  /// bad Params.
  OnlinePayloadEstimator(const Params& params, const PayloadParams& start);

  /// Adds one sample unless refused (see the file comment). Never throws.
  [[nodiscard]] OnlineUpdateResult Update(const OnlinePayloadSample& sample, bool contact_possible);

  /// Back to the initial covariance, keeping the estimate: call it after a grasp or release changes
  /// the payload.
  void ResetCovariance();
  /// New start guess and the initial covariance.
  void Reset(const PayloadParams& start);

  [[nodiscard]] PayloadParams Estimate() const;
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  SensorBias bias_;
  Eigen::Matrix4d P0_;
  State state_;
};

}  // namespace clever::calibration
