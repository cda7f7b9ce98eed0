#pragma once
// Helpers shared by the calibration tests: synthetic readings in the sensor's convention
// (payload_model.h).
#include <Eigen/Geometry>
#include <vector>

#include "clever/calibration/payload_calibration.h"
#include "clever/calibration/payload_model.h"
#include "clever/core/rng.h"
#include "clever/core/types.h"

namespace clever::calibration::testing {

// A gripper pointing down: S's z along -z_W (a half turn about x), so gravity in S is +z_S.
inline Eigen::Matrix3d GripperDownHome() {
  return Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

inline Eigen::Matrix3d Rot(double angle_rad, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

// Bias of several N and a few tenths of N m, as a real sensor drifts.
inline SensorBias TypicalBias() { return {{3.2, -4.1, 5.5}, {0.31, -0.22, 0.15}}; }

inline PayloadParams Payload(double mass_kg, const Eigen::Vector3d& com_S_m,
                             const SensorBias& bias = TypicalBias()) {
  PayloadParams p;
  p.f_bias_N = bias.f_bias_N;
  p.t_bias_Nm = bias.t_bias_Nm;
  p.mass_kg = mass_kg;
  p.com_S_m = com_S_m;
  return p;
}

// One raw reading with independent Gaussian noise per component.
inline Wrench NoisyReading(const PayloadParams& truth, const Eigen::Matrix3d& R_WS,
                           double force_sd_N, double torque_sd_Nm, Rng& rng) {
  Wrench w = PredictReading(truth, R_WS);
  for (int k = 0; k < 3; ++k) {
    w.force_N(k) += rng.Normal(0.0, force_sd_N);
    w.torque_Nm(k) += rng.Normal(0.0, torque_sd_Nm);
  }
  return w;
}

// Calibration samples: at each orientation the mean of `averaged` raw readings.
inline std::vector<CalibrationSample> AveragedSamples(
    const PayloadParams& truth, const std::vector<Eigen::Matrix3d>& orientations, int averaged,
    double force_sd_N, double torque_sd_Nm, Rng& rng) {
  std::vector<CalibrationSample> out;
  for (const auto& R_WS : orientations) {
    CalibrationSample s;
    s.R_WS = R_WS;
    for (int i = 0; i < averaged; ++i) {
      const Wrench w = NoisyReading(truth, R_WS, force_sd_N, torque_sd_Nm, rng);
      s.reading_S.force_N += w.force_N / averaged;
      s.reading_S.torque_Nm += w.torque_Nm / averaged;
    }
    out.push_back(s);
  }
  return out;
}

inline std::vector<CalibrationSample> ExactSamples(
    const PayloadParams& truth, const std::vector<Eigen::Matrix3d>& orientations) {
  std::vector<CalibrationSample> out;
  for (const auto& R_WS : orientations) out.push_back({R_WS, PredictReading(truth, R_WS)});
  return out;
}

}  // namespace clever::calibration::testing
