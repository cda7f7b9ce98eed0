#pragma once
/// The gripper + payload model of PAPER_NOTES.md section 3, in the F/T sensor's own sign
/// convention.
///
/// Sign convention (MuJoCo's, see MUJOCO_NOTES.md): the reading `(f_S, t_S)` is the wrench that the
/// arm (the sensor's parent) exerts on the gripper subtree (its child), expressed in S, torque
/// about S's origin. `g_W = (0, 0, -kGravity_mps2)` is the physical gravity acceleration (W is z
/// up; see GravityAcceleration_W()). With m the gripper + payload mass and c_S its centre of
/// gravity in S:
///
///     f_S = f_bias - R_WS^T (m g_W)               + f_ext_S
///     t_S = t_bias - c_S x (R_WS^T m g_W)         + t_ext_S
///
/// This is PAPER_NOTES's `f_S = f_bias + R_WS^T (m g_W) + f_ext` with the gravity term's sign fixed
/// to MuJoCo's convention: the arm holds the gripper up, so a 0.9 kg gripper with S's z pointing up
/// reads f_S = -(0.9 kg)(0, 0, -9.81 m/s^2) = (0, 0, +8.83) N.
/// `(f_ext_S, t_ext_S)` is the external wrench *as the sensor reads it*, which is minus the wrench
/// a hand applies to the gripper: a hand pushing +20 N along S's y reads f_ext_S = (0, -20, 0) N.
/// The user wrench (the hand's wrench, with the sign flipped back) is in gravity_compensation.h.
#include <Eigen/Core>

#include "clever/core/types.h"

namespace clever::calibration {

/// What calibration estimates: sensor bias, combined gripper + payload mass, its centre of gravity
/// in S.
struct PayloadParams {
  Eigen::Vector3d f_bias_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d t_bias_Nm = Eigen::Vector3d::Zero();
  double mass_kg = 0.0;
  Eigen::Vector3d com_S_m = Eigen::Vector3d::Zero();
};

/// The sensor's offsets alone, kept from a full calibration for the mass-only re-calibration.
struct SensorBias {
  Eigen::Vector3d f_bias_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d t_bias_Nm = Eigen::Vector3d::Zero();
};

SensorBias BiasOf(const PayloadParams& params);

/// g_W = (0, 0, -kGravity_mps2): gravity acceleration in W, pointing down.
Eigen::Vector3d GravityAcceleration_W();

/// Unit gravity direction in S, `R_WS^T g_W / |g_W|`. (0, 0, -1) when S is aligned with W.
Eigen::Vector3d GravityDirection_S(const Eigen::Matrix3d& R_WS);

/// The payload's share of the reading, without bias: `(-m g_S, -c_S x m g_S)`, g_S = R_WS^T g_W.
Wrench PayloadWrench_S(const PayloadParams& params, const Eigen::Matrix3d& R_WS);

/// The reading with no external contact: bias + payload wrench.
Wrench PredictReading(const PayloadParams& params, const Eigen::Matrix3d& R_WS);

/// reading - bias - payload wrench: the external wrench in the sensor's convention (minus the
/// hand's wrench), in S, torque about S's origin.
Wrench ExternalWrench_S(const PayloadParams& params, const Eigen::Matrix3d& R_WS,
                        const Wrench& reading_S);

}  // namespace clever::calibration
