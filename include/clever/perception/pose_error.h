#pragma once
/// The difference between two rigid transforms: translation distance and rotation angle, used to
/// report a localisation against the ground truth.
#include "clever/core/types.h"

namespace clever::perception {

struct PoseError {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};

/// Error of an estimate `X_AB_est` against the truth `X_AB_true`: |p_est - p_true| and the angle
/// of R_est R_true^T.
PoseError ComputePoseError(const Transform& X_AB_est, const Transform& X_AB_true);

/// Angle of a rotation matrix (0..pi), robust near 0 and pi.
double RotationAngle(const Eigen::Matrix3d& R);

}  // namespace clever::perception
