#pragma once
/// Static payload calibration (PAPER_NOTES.md section 3): from N >= 3 resting orientations, two
/// linear least-squares problems, force rows -> (f_bias, m) and torque rows -> (t_bias, m c_S),
/// then c_S = (m c_S) / m. Model, frames and sign convention: payload_model.h. Rows:
/// payload_regressor.h.
///
/// Both functions throw clever::InputError, with what to add, when the orientations cannot
/// determine every unknown: the condition number of a design matrix (unit-free scaling of
/// payload_regressor.h) above `max_condition_number` (default 30). Least-squares errors grow about
/// in proportion to it. Measured (calibration_poses_test): 1.0 / 1.22 (force / torque) for gravity
/// along +-x, +-y, +-z of S; 1.0 / 1.41 for the default ring of 6 tilts of 90 deg; 3.7 / 5.1 for
/// tilts of 30 deg; 32 for tilts of 5 deg, so the default limit refuses pose sets whose gravity
/// directions spread less than about 5.5 deg from their mean.
#include <Eigen/Core>
#include <vector>

#include "clever/calibration/payload_model.h"
#include "clever/core/types.h"

namespace clever::calibration {

/// One resting orientation: the sensor's orientation and the reading averaged while the arm stood
/// still.
struct CalibrationSample {
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Wrench reading_S;
};

struct PayloadCalibrationParams {
  /// Refuse a pose set whose force or torque design matrix is worse conditioned than this.
  double max_condition_number = 30.0;
  /// Refuse an estimated mass below this: a negative mass is the mark of readings in the opposite
  /// sign convention.
  double min_mass_kg = 0.01;
  void Validate() const;  ///< Throws InputError on values out of bounds.
};

struct PayloadCalibrationResult {
  PayloadParams estimate;
  /// sqrt(mean over samples of |residual|^2), residual = reading - PredictReading(estimate).
  double rms_force_residual_N = 0.0;
  double rms_torque_residual_Nm = 0.0;
  /// Of the design matrices of payload_regressor.h (for the mass-only fit: the mass column, always
  /// 1, and the 3N x 3 [d_S]x block of the torque rows).
  double force_condition_number = 0.0;
  double torque_condition_number = 0.0;
  std::vector<Wrench> residuals_S;  ///< reading - PredictReading(estimate), one per sample.
};

/// Full calibration: f_bias, t_bias, mass and centre of gravity. Needs at least 3 orientations with
/// gravity directions in S that are not all (nearly) equal and not (nearly) confined to a line of
/// directions.
[[nodiscard]] PayloadCalibrationResult CalibratePayload(
    const std::vector<CalibrationSample>& samples, const PayloadCalibrationParams& params = {});

/// On-line re-calibration after grasping: keeps `fixed_bias` from the last full calibration and
/// solves only m and m c_S. Needs at least 2 orientations with non-parallel gravity directions in S
/// (one gives m, but leaves c_S along gravity unknown).
[[nodiscard]] PayloadCalibrationResult CalibrateMassOnly(
    const std::vector<CalibrationSample>& samples, const SensorBias& fixed_bias,
    const PayloadCalibrationParams& params = {});

}  // namespace clever::calibration
