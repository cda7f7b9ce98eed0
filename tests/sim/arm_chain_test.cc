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

}  // namespace
}  // namespace clever::sim
