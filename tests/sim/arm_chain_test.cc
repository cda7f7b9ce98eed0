#include "clever/sim/arm_chain.h"

#include <gtest/gtest.h>

#include "clever/core/rng.h"

namespace clever::sim {
namespace {

const std::string kModel = std::string(CLEVER_SOURCE_DIR) + "/models/clever.xml";

TEST(ArmChain, ForwardKinematicsMatchesMujocoForRandomPosturesAndPlatformPoses) {
  CleverSim sim(kModel, 0.001);
  const control::SerialChain chain = BuildArmChain(sim);
  ASSERT_EQ(chain.num_joints(), kArmDof);
  Rng rng(11, "arm_chain_test");
  for (int trial = 0; trial < 50; ++trial) {
    ArmVector q;
    for (int i = 0; i < kArmDof; ++i) {
      q[i] = rng.Uniform(sim.geometry().q_min_rad[i], sim.geometry().q_max_rad[i]);
    }
    const Pose2 base{rng.Uniform(-3, 3), rng.Uniform(-3, 3), rng.Uniform(-3, 3)};
    sim.Reset(base, &q);
    // The chain gives the TCP in P; MuJoCo gives it in W.
    const Transform X_PT_sim = sim.X_WBase().inverse() * sim.X_WTcp();
    const Transform X_PT = chain.ForwardKinematics(Eigen::VectorXd(q));
    EXPECT_LT((X_PT.p - X_PT_sim.p).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((X_PT.R - X_PT_sim.R).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(ArmChain, JointLimitsAreTheModelsRanges) {
  CleverSim sim(kModel, 0.001);
  const control::SerialChain chain = BuildArmChain(sim);
  Eigen::VectorXd beyond = Eigen::VectorXd(sim.geometry().q_max_rad).array() + 1.0;
  const Eigen::VectorXd clamped = chain.ClampToLimits(beyond);
  for (int i = 0; i < kArmDof; ++i) EXPECT_DOUBLE_EQ(clamped[i], sim.geometry().q_max_rad[i]);
}

TEST(ArmChain, TheElbowIsTheJointWhoseZeroStretchesTheArmStraight) {
  // Shoulder (arm_j2) to wrist (arm_j6) is 0.38 + 0.34 = 0.72 m with the elbow at 0 and shorter
  // with it bent either way: the straight arm, where the reach is singular.
  CleverSim sim(kModel, 0.001);
  const mjModel* m = sim.model();
  const int shoulder = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "arm_j2")];
  const int wrist = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "arm_j6")];
  auto shoulder_to_wrist_m = [&](double q_elbow_rad) {
    ArmVector q = sim.HomeArmQ();
    q[kArmElbowJoint] = q_elbow_rad;
    sim.Reset(Pose2{}, &q);
    const Eigen::Vector3d a(sim.data()->xpos + 3 * shoulder), b(sim.data()->xpos + 3 * wrist);
    return (b - a).norm();
  };
  EXPECT_NEAR(shoulder_to_wrist_m(0.0), 0.72, 1e-9);
  for (double q : {-0.3, 0.3, 1.65}) EXPECT_LT(shoulder_to_wrist_m(q), 0.72 - 1e-3) << q;
}

}  // namespace
}  // namespace clever::sim
