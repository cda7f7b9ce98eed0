#pragma once
/// The arm's kinematics as a MuJoCo-free SerialChain in the platform frame P, read from the model
/// once: the controllers' IK and manipulability run on it, as a real robot's controller runs on its
/// kinematic model.
#include "clever/control/serial_chain.h"
#include "clever/sim/clever_sim.h"

namespace clever::sim {

/// The arm's elbow: arm_j4 (index 3, "elbow pitch" in models/robot/clever_robot.xml). At 0 the
/// upper arm (j2 to j4) and the forearm (j4 to j6) are in line: the straight arm, where the
/// shoulder-wrist distance is largest and the arm's reach is singular.
constexpr int kArmElbowJoint = 3;

/// Builds the chain base P → arm_j1 … arm_j7 → TCP from the model at the reference configuration
/// (arm joints 0, platform at the origin). Joint limits come from jnt_range.
control::SerialChain BuildArmChain(const CleverSim& sim);

}  // namespace clever::sim
