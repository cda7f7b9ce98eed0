#pragma once
/// The user wrench (F, M) as the paper's controllers take it (PAPER_NOTES.md: "the user's force and
/// moment, after payload compensation, expressed in P, moment taken about the TCP").
///
/// Sign convention: the user wrench is the wrench the *hand applies to the gripper*. The sensor
/// reads the wrench the arm applies to the gripper (payload_model.h), so the external part of the
/// reading is flipped:
///     F_S = -f_ext_S,   M_S = -t_ext_S          (hand's wrench in S, about S's origin)
///     M_tcp_S = M_S - p_S_tcp x F_S              (moved to the TCP: a force F at point p has
///     moment
///                                                 (p - p_tcp) x F about the TCP = p x F - p_tcp x
///                                                 F)
///     F_user_P = R_PS F_S,   M_user_P = R_PS M_tcp_S
/// A hand pushing +20 N along P's y gives F_user_P = (0, +20, 0) N.
#include <Eigen/Core>

#include "clever/calibration/payload_model.h"
#include "clever/core/types.h"

namespace clever::calibration {

/// `R_WS`: sensor orientation in W (for the payload's gravity), `reading_S`: raw sensor reading,
/// `X_PS`: sensor pose in P (only its rotation is used: the moment point is given in S), `p_S_tcp`:
/// TCP position in S. Returns force [N] and moment about the TCP [N m], both expressed in P.
Wrench UserWrench_P_aboutTcp(const PayloadParams& params, const Eigen::Matrix3d& R_WS,
                             const Wrench& reading_S, const Transform& X_PS,
                             const Eigen::Vector3d& p_S_tcp);

}  // namespace clever::calibration
