// The pan/tilt unit holds its goal as the arm's modules do: its servos feed forward the gravity of
// the tilt stage, so the cameras and the 3D scanner do not sag below where they are pointed.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "clever/sim/clever_sim.h"
#include "mujoco_fixture.h"

namespace clever::sim {
namespace {

class HeadHold : public test::MujocoTest {};

TEST_F(HeadHold, TheTiltStaysAtItsGoalForTwoSeconds) {
  CleverSim sim(test::ModelPath("clever.xml"), 0.0);
  const ArmVector q = sim.HomeArmQ();
  sim.Reset(Pose2{}, &q);
  const mjModel* m = sim.model();
  const int tilt = mj_name2id(m, mjOBJ_JOINT, "tilt");
  const int tilt_act = mj_name2id(m, mjOBJ_ACTUATOR, "tilt_act");
  const double goal_rad = sim.data()->ctrl[tilt_act];
  double worst_rad = 0.0, worst_ff_Nm = 0.0;
  for (int i = 0; i < 2000; ++i) {
    sim.Step();
    worst_rad = std::max(worst_rad, std::abs(sim.data()->qpos[m->jnt_qposadr[tilt]] - goal_rad));
    worst_ff_Nm = std::max(worst_ff_Nm, std::abs(sim.data()->qfrc_applied[m->jnt_dofadr[tilt]]));
  }
  std::printf("tilt: at most %.2e rad from its goal over 2 s, feed-forward at most %.4f N m\n",
              worst_rad, worst_ff_Nm);
  // Without the feed-forward it sagged 4 mrad in 2 s (kp 30 N m/rad against the stage's weight).
  EXPECT_LT(worst_rad, 1e-4);
  EXPECT_GT(worst_ff_Nm, 0.0);
}

}  // namespace
}  // namespace clever::sim
