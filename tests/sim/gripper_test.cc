// The gripper through the physics adapter (CleverSim): jaws at a Schunk PG 70's rated speed and
// force, no sideways blip on the F/T sensor from the finger drive, and the switched hold that
// closing on an object turns on (without a jump) and opening turns off (the object falls).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "clever/sim/clever_sim.h"
#include "mujoco_fixture.h"

namespace clever::sim {
namespace {

using ::clever::test::ModelPath;

class GripperTest : public ::clever::test::MujocoTest {};

/// The 8 cm lift of grasp_recalibrate_guide.yaml (j2, j4 with j6 keeping the gripper level).
ArmVector LiftOffset() {
  ArmVector d;
  d << 0, -0.1066, 0, -0.1059, 0, 0.2125, 0;
  return d;
}

/// Steps for `seconds`, moving the arm goal from `from` to `to` with a cosine blend.
void MoveArm(CleverSim* sim, const ArmVector& from, const ArmVector& to, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim->model()->opt.timestep));
  for (int i = 1; i <= n; ++i) {
    const double w = 0.5 * (1.0 - std::cos(kPi * i / n));
    sim->SetArmGoal(from + w * (to - from));
    sim->Step();
  }
}

void StepFor(CleverSim* sim, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim->model()->opt.timestep));
  for (int i = 0; i < n; ++i) sim->Step();
}

/// Closes the jaws on grasp_workpiece.xml's workpiece (the hold switches on) and lifts it 8 cm.
void GraspAndLiftWorkpiece(CleverSim* sim) {
  const ArmVector home = sim->HomeArmQ();
  sim->SetGripperOpening(0.0);
  StepFor(sim, 0.8);
  ASSERT_EQ(sim->HeldBody(), sim->BodyId("workpiece"));
  MoveArm(sim, home, home + LiftOffset(), 2.0);
  StepFor(sim, 0.5);
}

TEST_F(GripperTest, JawsMoveAtThePg70sRatedSpeed) {
  CleverSim sim(ModelPath("clever.xml"), 0.0);
  sim.SetGripperOpening(0.05);  // before the first step: the fingers are put there
  sim.Step();
  const double dt = sim.model()->opt.timestep;
  sim.SetGripperOpening(0.0);
  double prev = sim.GripperOpening_m(), v_max = 0.0, t_closed = -1.0;
  for (int i = 1; i <= 2000; ++i) {
    sim.Step();
    const double x = sim.GripperOpening_m();
    v_max = std::max(v_max, std::abs(x - prev) / dt);
    prev = x;
    if (t_closed < 0 && x < 1e-3) t_closed = i * dt;
  }
  std::printf(
      "[gripper] 50 mm close per jaw: peak jaw speed %.1f mm/s, closed (< 1 mm) at %.3f s\n",
      1e3 * v_max, t_closed);
  // The goal moves at 41.5 mm/s; the damped servo follows it without overshooting that speed by
  // more than 2 % (measured: below 1 %).
  EXPECT_LT(v_max, 1.02 * CleverSim::kJawSpeed_mps);
  EXPECT_GT(v_max, 0.95 * CleverSim::kJawSpeed_mps);
  // The goal's profile: 0.26 s up to speed (5.4 mm), 38.2 mm at 41.5 mm/s (0.92 s), then the slow-
  // down ramp, at whose end the last 1 mm takes 0.11 s: below 1 mm at 1.33 s, plus the servo's lag
  // (measured 1.359 s).
  EXPECT_NEAR(t_closed, 1.36, 0.02);
}

TEST_F(GripperTest, ClosingWithNothingInHandPutsNoSidewaysForceOnTheFtSensor) {
  CleverSim sim(ModelPath("clever.xml"), 0.0);
  sim.SetGripperOpening(0.05);
  StepFor(&sim, 0.2);
  const Wrench rest = sim.FtIdeal_S();
  sim.SetGripperOpening(0.0);
  double worst_y = 0.0, worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    sim.Step();
    const Eigen::Vector3d df = sim.FtIdeal_S().force_N - rest.force_N;
    worst_y = std::max(worst_y, std::abs(df.y()));
    worst = std::max(worst, df.norm());
  }
  std::printf("[gripper] F/T during an empty close: |dF_y| <= %.4f N, |dF| <= %.4f N\n", worst_y,
              worst);
  // The scenarios' F/T noise is 0.5 N per axis (the old drive's blip: 4.3 N sideways). Measured
  // 0.0001 N; 0.005 N is a hundredth of the noise.
  EXPECT_LT(worst_y, 0.005);
  EXPECT_LT(worst, 0.005);
}

TEST_F(GripperTest, ClosingOnTheWorkpieceGripsWithTheRatedForceAndSwitchesTheHoldOnWithoutAJump) {
  CleverSim sim(ModelPath("scenes/grasp_workpiece.xml"), 0.0);
  const int workpiece = sim.BodyId("workpiece");
  StepFor(&sim, 0.1);
  EXPECT_EQ(sim.HeldBody(), -1);
  sim.SetGripperOpening(0.0);
  const double dt = sim.model()->opt.timestep;
  double peak_touch = 0.0;
  Eigen::Vector3d p_G_at_hold = Eigen::Vector3d::Zero();
  double jump = 0.0;
  int held_at = -1;
  for (int i = 0; i < 1500; ++i) {
    sim.Step();
    const auto f = sim.FingerForces_N();
    peak_touch = std::max({peak_touch, f[0], f[1]});
    const Eigen::Vector3d p_G = sim.X_WTcp().inverse() * sim.BodyPosition_W(workpiece);
    if (held_at < 0 && sim.HeldBody() == workpiece) {
      held_at = i;
      p_G_at_hold = p_G;
    } else if (held_at >= 0) {
      jump = std::max(jump, (p_G - p_G_at_hold).norm());
    }
  }
  const auto f = sim.FingerForces_N();
  std::printf(
      "[gripper] grip on the workpiece: hold at %.3f s, touch %.1f / %.1f N (peak %.1f N), "
      "object moved %.3f mm in the gripper after the hold\n",
      held_at * dt, f[0], f[1], peak_touch, 1e3 * jump);
  ASSERT_GE(held_at, 0) << "closing on the workpiece switches the hold on";
  // 200 N gripping force (the sum of both jaws), within 2 %. The fingers share it up to the
  // sideways force the stand's friction takes from the workpiece while the arm settles on its
  // servos (the common mode of the jaws is free up to the soft finger coupling): measured 97.8 /
  // 102.2 N with the LWA's link masses (98.6 / 101.4 N with the lighter links before them).
  EXPECT_NEAR(f[0] + f[1], 200.0, 4.0);
  EXPECT_NEAR(f[0], 100.0, 5.0);
  EXPECT_NEAR(f[1], 100.0, 5.0);
  // No impact: the jaws touch at the jaw speed and the force rises with the goal's lead.
  EXPECT_LT(peak_touch, 110.0);
  // Anchored where the object was: it does not move in the gripper when the hold takes it.
  EXPECT_LT(jump, 1e-4);
}

TEST_F(GripperTest, OpeningWhileCarryingReleasesTheObjectAndItFalls) {
  CleverSim sim(ModelPath("scenes/grasp_workpiece.xml"), 0.0);
  const int workpiece = sim.BodyId("workpiece");
  const double z0 = sim.BodyPosition_W(workpiece).z();
  ASSERT_NO_FATAL_FAILURE(GraspAndLiftWorkpiece(&sim));
  const double z_lifted = sim.BodyPosition_W(workpiece).z();
  const double tcp_lifted = sim.X_WTcp().p.z();
  sim.SetGripperOpening(0.05);
  EXPECT_EQ(sim.HeldBody(), -1) << "an open command switches the hold off at once";
  double z_min = z_lifted;
  for (int i = 0; i < 1500; ++i) {
    sim.Step();
    z_min = std::min(z_min, sim.BodyPosition_W(workpiece).z());
  }
  std::printf(
      "[gripper] lifted %.1f mm, dropped to %.1f mm below the lift (TCP stayed at %.1f mm)\n",
      1e3 * (z_lifted - z0), 1e3 * (z_lifted - z_min), 1e3 * (sim.X_WTcp().p.z() - tcp_lifted));
  EXPECT_GT(z_lifted - z0, 0.07) << "the gripper alone lifted the workpiece off its stand";
  // Released 8 cm above the stand, it falls back onto it (the stand stops it at its start height).
  EXPECT_GT(z_lifted - z_min, 0.07);
  EXPECT_NEAR(sim.BodyPosition_W(workpiece).z(), z0, 2e-3);
}

TEST_F(GripperTest, ASlippingGripLetsTheCarriedObjectSlideOutWithTheJawsStillClosed) {
  CleverSim sim(ModelPath("scenes/grasp_workpiece.xml"), 0.0);
  const int workpiece = sim.BodyId("workpiece");
  ASSERT_NO_FATAL_FAILURE(GraspAndLiftWorkpiece(&sim));
  const double z_lifted = sim.BodyPosition_W(workpiece).z();
  const double grip_m = sim.GripperOpening_m();
  const double grip_force_N = sim.FingerForces_N()[0];
  sim.SetGripSlipping(true);
  EXPECT_EQ(sim.HeldBody(), -1) << "the hold gives way at once";
  StepFor(&sim, 1.0);
  std::printf(
      "[gripper] slipping grip: %.1f N per finger before, the workpiece %.1f mm lower after 1 s, "
      "the jaws %.1f mm further closed\n",
      grip_force_N, 1e3 * (z_lifted - sim.BodyPosition_W(workpiece).z()),
      1e3 * (grip_m - sim.GripperOpening_m()));
  EXPECT_EQ(sim.HeldBody(), -1) << "no hold engages while the grip slips";
  EXPECT_GT(z_lifted - sim.BodyPosition_W(workpiece).z(), 0.05) << "it slid out and fell";
  EXPECT_GT(grip_m - sim.GripperOpening_m(), 0.004) << "the closed jaws followed it";
  // The grip back: the jaw servo has its full force range again.
  const int act = mj_name2id(sim.model(), mjOBJ_ACTUATOR, "gripper_act");
  const double slipping_N = sim.model()->actuator_forcerange[2 * act + 1];
  sim.SetGripSlipping(false);
  EXPECT_FALSE(sim.grip_slipping());
  EXPECT_DOUBLE_EQ(sim.model()->actuator_forcerange[2 * act + 1],
                   slipping_N / CleverSim::kSlipGripFraction);
}

TEST_F(GripperTest, TheHoldKeepsTenKilogramsStillInTheGripperAtTwoMillisecondSteps) {
  // Why a switched hold and not the pads' friction: the same 10 kg block held by friction alone
  // (100 N per finger, friction 1) crept 50.6 mm in 60 s at rest at 1 ms and slid out of the
  // fingers at 2 ms (models/README.md, "Known limits"). The hold keeps it: measured 0.0000 mm over
  // 60 s at 2 ms; this test holds it 20 s.
  CleverSim sim(ModelPath("scenes/payload_10kg.xml"), 0.002);
  sim.SetCarriedLoad(LoadBeyond(sim.DistalMass("payload_10kg"), sim.DistalMass("")));
  const int block = sim.BodyId("payload_10kg");
  ASSERT_EQ(sim.HeldBody(), block) << "the payload scenes start with the hold on";
  StepFor(&sim, 0.5);
  const Eigen::Vector3d p0_T = sim.X_WTcp().inverse() * sim.BodyPosition_W(block);
  double slip = 0.0;
  for (int i = 0; i < 10000; ++i) {
    sim.Step();
    slip = std::max(slip, (sim.X_WTcp().inverse() * sim.BodyPosition_W(block) - p0_T).norm());
  }
  std::printf("[gripper] 10 kg in the hold, 20 s at 2 ms: moved %.4f mm in the TCP frame\n",
              1e3 * slip);
  EXPECT_LT(slip, 1e-5);
}

}  // namespace
}  // namespace clever::sim
