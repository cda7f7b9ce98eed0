#pragma once
/// MuJoCo's mouse perturbation (select a body, drag a reference point or orientation) read as a
/// wrench, without MuJoCo applying it: the viewer routes a drag on the gripper into the operator's
/// wrench at the TCP (the path a scripted hand takes) and a drag on anything else into an external
/// disturbance on that body.
#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "clever/core/types.h"

namespace clever::view {

/// The spring wrench of a perturbation on one body, as mjv_applyPerturbForce computes it: the
/// force in W at the body's centre of mass and the torque in W.
struct BodyWrench {
  int body = -1;  ///< -1: nothing selected or no drag active
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();
};

/// Runs mjv_applyPerturbForce on `d` and reads back the selected body's row of xfrc_applied, which
/// is then restored: `d` is as it was. MuJoCo's spring and damper (vis.map.stiffness,
/// stiffnessrot, scaled by MuJoCo with the body's mass and inertia) decide the wrench.
BodyWrench PerturbWrench(const mjModel* m, mjData* d, const mjvPerturb& perturb);

/// Whether `body` is `ancestor` or hangs below it in the kinematic tree (the fingers below the
/// gripper).
bool InSubtree(const mjModel* m, int body, int ancestor);

/// The same wrench as a force in W and a moment in W about the point `p_W` (e.g. the TCP):
/// M_p = torque + (c - p) x F, with c the body's centre of mass in `d`.
Wrench AboutPoint(const mjData* d, const BodyWrench& w, const Eigen::Vector3d& p_W);

/// `w` with its force magnitude at most max_force_N and its moment magnitude at most
/// max_torque_Nm (each scaled down along its own direction).
Wrench Limited(const Wrench& w, double max_force_N, double max_torque_Nm);

}  // namespace clever::view
