#pragma once
/// The default set of resting orientations for the static payload calibration
/// (payload_calibration.h).
///
/// The gravity directions in S that a wrist can show lie in a cap around the home orientation's
/// one: tilting the sensor by an angle a from home turns gravity in S by a. The set is one ring of
/// tilts, evenly spread in azimuth, plus (when that conditions better) the home orientation itself
/// and, for a full 180 deg turn, the upside-down orientation. The ring angle (up to the maximum
/// tilt) is chosen to minimise the worse of the two condition numbers of payload_regressor.h.
#include <Eigen/Core>
#include <vector>

#include "clever/core/types.h"

namespace clever::calibration {

constexpr int kMinCalibrationPoses = 3;
constexpr int kMaxCalibrationPoses = 8;
constexpr int kDefaultCalibrationPoses = 6;
/// 90 deg from a gripper pointing down: the gripper horizontal, reachable without turning it over.
constexpr double kDefaultMaxTilt_rad = kPi / 2.0;

/// Condition numbers of the force and torque design matrices of a pose set (payload_regressor.h
/// scaling).
struct PoseSetCondition {
  double force = 0.0;
  double torque = 0.0;
  [[nodiscard]] double Worst() const { return force > torque ? force : torque; }
};

PoseSetCondition ConditionOfPoseSet(const std::vector<Eigen::Matrix3d>& R_WS_set);

/// `count` orientations R_WS = R_WS_home R_tilt, each tilted by at most `max_tilt_rad` from home
/// (the rotation angle of R_WS_home^T R_WS). Throws InputError for count outside [3, 8],
/// max_tilt_rad outside (0, pi], a non-rotation home, or a tilt too small to give a condition
/// number within the calibration's default limit.
std::vector<Eigen::Matrix3d> DefaultCalibrationOrientations(
    const Eigen::Matrix3d& R_WS_home, double max_tilt_rad = kDefaultMaxTilt_rad,
    int count = kDefaultCalibrationPoses);

}  // namespace clever::calibration
