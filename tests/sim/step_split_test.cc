// CleverSim::Step on MuJoCo's split step (mj_step2, then mj_step1 of the new state, issue 19): the
// same physics as mj_step, every position-, velocity- and contact-stage quantity of the new
// instant after a step, the acceleration-stage readings (F/T) those of the step (one tick old),
// and a model with another integrator than Euler refused.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "clever/core/error.h"
#include "clever/sim/clever_sim.h"
#include "mujoco_fixture.h"

namespace {

using clever::sim::ArmVector;
using clever::sim::CleverSim;
using ::clever::test::ModelPath;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataCopy = std::unique_ptr<mjData, DataDeleter>;

DataCopy Copy(const CleverSim& sim) {
  return DataCopy(mj_copyData(nullptr, sim.model(), sim.data()));
}

// The platform driving and turning, the arm moving: contacts, velocities and bias forces change.
void DriveAndMove(CleverSim& sim, int steps) {
  ArmVector goal = sim.HomeArmQ();
  goal[0] += 0.2;
  goal[3] -= 0.1;
  sim.SetArmGoal(goal);
  sim.SetWheelRateCommand(4.0, 2.0);
  for (int i = 0; i < steps; ++i) sim.Step();
}

class StepSplitTest : public ::clever::test::MujocoTest {};

TEST_F(StepSplitTest, AStepIsTheSameAsMjStepWithTheForcesTheAdapterApplied) {
  CleverSim sim(ModelPath("clever.xml"), 0.0);
  DriveAndMove(sim, 200);
  DataCopy before = Copy(sim);
  sim.Step();
  // The inputs the adapter wrote for this step stay in the data: give them to a plain mj_step from
  // the state before it.
  const mjModel* m = sim.model();
  mju_copy(before->ctrl, sim.data()->ctrl, m->nu);
  mju_copy(before->qfrc_applied, sim.data()->qfrc_applied, m->nv);
  mju_copy(before->xfrc_applied, sim.data()->xfrc_applied, 6 * m->nbody);
  mj_step(m, before.get());
  // The same operations on the same numbers: equal to the bit.
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(sim.data()->qpos[i], before->qpos[i]) << "qpos " << i;
  for (int i = 0; i < m->nv; ++i) EXPECT_EQ(sim.data()->qvel[i], before->qvel[i]) << "qvel " << i;
  // mj_step leaves every sensor of the step's start; after the split only the acceleration-stage
  // ones (F/T, finger pads) still are, and they match.
  const clever::Wrench ft = sim.FtIdeal_S();
  const int force = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
  const int torque = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_torque")];
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ft.force_N[k], before->sensordata[force + k]) << "the F/T reading is the step's";
    EXPECT_EQ(ft.torque_Nm[k], before->sensordata[torque + k]);
  }
}

TEST_F(StepSplitTest, AfterAStepPosesVelocitiesEncodersContactsAndCamerasAreOfTheNewInstant) {
  CleverSim sim(ModelPath("clever.xml"), 0.0);
  DriveAndMove(sim, 300);
  // mj_forward of a copy computes everything of the current qpos and qvel afresh. Equal up to
  // rounding: mj_kinematics normalises the free joints' quaternions, and normalising a normalised
  // one again moves its last bits (measured: below 1e-15 here; bound 1e-12).
  DataCopy fresh = Copy(sim);
  mj_forward(sim.model(), fresh.get());
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  constexpr double kRounding = 1e-12;
  auto max_diff = [](const mjtNum* a, const mjtNum* b, int n) {
    double worst = 0.0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  };
  EXPECT_LT(max_diff(d->xpos, fresh->xpos, 3 * m->nbody), kRounding) << "body poses";
  EXPECT_LT(max_diff(d->site_xpos, fresh->site_xpos, 3 * m->nsite), kRounding) << "site poses";
  EXPECT_LT(max_diff(d->cvel, fresh->cvel, 6 * m->nbody), kRounding) << "velocities";
  EXPECT_LT(max_diff(d->cam_xpos, fresh->cam_xpos, 3 * m->ncam), kRounding) << "cameras";
  EXPECT_LT(max_diff(d->qfrc_bias, fresh->qfrc_bias, m->nv), 1e3 * kRounding) << "bias forces";
  const int enc = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "wheel_left_pos")];
  EXPECT_EQ(sim.WheelEncoders_rad()[0], fresh->sensordata[enc]) << "encoders of this instant";
  ASSERT_EQ(d->ncon, fresh->ncon);
  ASSERT_GT(d->ncon, 0) << "the wheels and casters touch the floor";
  for (int c = 0; c < d->ncon; ++c) {
    EXPECT_NEAR(d->contact[c].dist, fresh->contact[c].dist, kRounding) << "contact " << c;
  }
  EXPECT_GT(sim.TcpLinearVelocity_W().norm(), 0.0);
}

TEST_F(StepSplitTest, TheForceTorqueReadingIsOneTickOldAndTheRestIsNot) {
  CleverSim sim(ModelPath("clever.xml"), 0.0);
  DriveAndMove(sim, 300);
  DataCopy fresh = Copy(sim);
  mj_forward(sim.model(), fresh.get());
  const mjModel* m = sim.model();
  const int force = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
  // The arm accelerates and the platform turns: the reading of the new instant differs.
  const double change =
      (sim.FtIdeal_S().force_N - Eigen::Vector3d(fresh->sensordata + force)).norm();
  EXPECT_GT(change, 0.0) << "the F/T reading after Step() is the step's, not the new instant's";
}

TEST_F(StepSplitTest, AModelWithAnotherIntegratorThanEulerIsRefusedWithTheReason) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("clever_step_split_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "robot");
  fs::copy_file(ModelPath("robot/clever_robot.xml"), dir / "robot" / "clever_robot.xml",
                fs::copy_options::overwrite_existing);
  std::ifstream in(ModelPath("clever.xml"));
  std::stringstream xml;
  xml << in.rdbuf();
  std::string text = xml.str();
  const std::string option = "<option timestep=\"0.001\"/>";
  ASSERT_NE(text.find(option), std::string::npos);
  text.replace(text.find(option), option.size(), "<option timestep=\"0.001\" integrator=\"RK4\"/>");
  const fs::path path = dir / "clever_rk4.xml";
  std::ofstream(path) << text;
  try {
    CleverSim sim(path.string(), 0.0);
    ADD_FAILURE() << "an RK4 model was accepted";
  } catch (const clever::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("expected the Euler integrator"), std::string::npos) << what;
    EXPECT_NE(what.find("got RK4"), std::string::npos) << what;
  }
}

}  // namespace
