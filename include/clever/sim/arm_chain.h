#pragma once
/// The arm's kinematics as a MuJoCo-free SerialChain in the platform frame P, read from the model
/// once: the controllers' IK and manipulability run on it, as a real robot's controller runs on its
/// kinematic model.
#include "clever/control/serial_chain.h"
#include "clever/sim/clever_sim.h"

namespace clever::sim {

/// Builds the chain base P → arm_j1 … arm_j7 → TCP from the model at the reference configuration
/// (arm joints 0, platform at the origin). Joint limits come from jnt_range.
control::SerialChain BuildArmChain(const CleverSim& sim);

}  // namespace clever::sim
