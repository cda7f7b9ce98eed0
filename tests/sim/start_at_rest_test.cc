// A run starts from rest (issue 20, the phantom push at start): after Reset() the F/T sensor data
// are those of the robot held still by its servos, not of an arm let go, so the reading the first
// control period compensates is the one the robot keeps reading while nobody touches it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "clever/sim/clever_sim.h"
#include "mujoco_fixture.h"

namespace clever::sim {
namespace {

using test::ModelPath;

struct Scene {
  const char* file;
  const char* payload_body;  // "" when the gripper holds nothing
  double gripper_opening_m;  // as the scenarios on the scene start (initial.gripper_opening_m)
};

class StartAtRest : public test::MujocoTest, public ::testing::WithParamInterface<Scene> {};

// As the runner sets a run up: Reset, the initial gripper opening, the load data of the payload
// model (here the true mass properties, as calibration.source ideal gives).
void SetUpLikeARun(CleverSim& sim, const Scene& scene) {
  const ArmVector q = sim.HomeArmQ();
  sim.Reset(Pose2{}, &q);
  sim.SetGripperOpening(scene.gripper_opening_m);
  if (*scene.payload_body != '\0')
    sim.SetCarriedLoad(LoadBeyond(sim.DistalMass(scene.payload_body), sim.DistalMass("")));
}

TEST_P(StartAtRest, TheReadingAtTimeZeroIsTheReadingOfTheRobotHeldStill) {
  const Scene& scene = GetParam();
  CleverSim sim(ModelPath(scene.file), 0.0);
  SetUpLikeARun(sim, scene);
  const Wrench at_start = sim.FtIdeal_S();
  // 1 s held: the payload's connects and the platform's contacts ring out within 0.3 s (measured:
  // from an unsettled start the reading moved by less than 0.01 N after 0.3 s).
  const int steps = static_cast<int>(1.0 / sim.model()->opt.timestep);
  double worst_force_N = 0.0, worst_torque_Nm = 0.0;
  for (int i = 0; i < steps; ++i) {
    sim.Step();
    const Wrench w = sim.FtIdeal_S();
    worst_force_N = std::max(worst_force_N, (w.force_N - at_start.force_N).norm());
    worst_torque_Nm = std::max(worst_torque_Nm, (w.torque_Nm - at_start.torque_Nm).norm());
  }
  std::printf(
      "%s: F/T at t = 0 (%.3f %.3f %.3f) N; over 1 s held it moved by at most %.4f N, %.5f N m\n",
      scene.file, at_start.force_N.x(), at_start.force_N.y(), at_start.force_N.z(), worst_force_N,
      worst_torque_Nm);
  // Measured after the fix: at most 0.033 N / 0.0020 N m on the scenes without a payload (the
  // platform settling a few um on its contacts), 0.0029 N / 0.00068 N m with 10 kg. Bounds about
  // 10x the largest: 0.35 N and 0.02 N m. Before the fix the reading at t = 0 was 11.3 N off (an
  // arm in free fall), 0.85 N with the fingers moving and 3.1 N with the payload's connects
  // unstretched.
  EXPECT_LT(worst_force_N, 0.35) << scene.file;
  EXPECT_LT(worst_torque_Nm, 0.02) << scene.file;
}

// The fingers start where the gripper servo holds them, so they do not move at start-up.
TEST_P(StartAtRest, TheFingersStartAtTheInitialOpening) {
  const Scene& scene = GetParam();
  CleverSim sim(ModelPath(scene.file), 0.0);
  SetUpLikeARun(sim, scene);
  EXPECT_DOUBLE_EQ(sim.GripperOpening_m(), scene.gripper_opening_m);
  double drift_m = 0.0;
  for (int i = 0; i < 1000; ++i) {
    sim.Step();
    drift_m = std::max(drift_m, std::abs(sim.GripperOpening_m() - scene.gripper_opening_m));
  }
  std::printf("%s: fingers moved at most %.2e m in 1 s\n", scene.file, drift_m);
  // Measured: at most 6.0e-12 m (payload_10kg); about 10x that: 1e-10 m. Before the fix the
  // fingers of the scenes without a payload moved 5 mm (keyframe 0.025 m, scenarios 0.03 m).
  EXPECT_LT(drift_m, 1e-10) << scene.file;
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, StartAtRest,
                         ::testing::Values(Scene{"clever.xml", "", 0.03},
                                           Scene{"scenes/factory_hall.xml", "", 0.03},
                                           Scene{"scenes/grasp_workpiece.xml", "", 0.05},
                                           Scene{"scenes/payload_10kg.xml", "payload_10kg", 0.04}));

TEST(StartAtRestAfterSteps, SettingTheOpeningAfterTheFirstStepOnlyCommandsTheServo) {
  CleverSim sim(ModelPath("scenes/factory_hall.xml"), 0.0);
  const ArmVector q = sim.HomeArmQ();
  sim.Reset(Pose2{}, &q);
  sim.Step();
  const double before = sim.GripperOpening_m();
  sim.SetGripperOpening(0.0);
  EXPECT_DOUBLE_EQ(sim.GripperOpening_m(), before);  // the fingers move only by the physics
}

}  // namespace
}  // namespace clever::sim
