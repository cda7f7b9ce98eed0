// The physics stability watch on a small inline model: a 0.4 m box (64 kg at MuJoCo's default
// density of 1000 kg/m^3) on a plane. Each failure class (NaN/Inf, a MuJoCo warning, kinetic
// energy, penetration) is produced and its message checked.
#include "clever/sim/stability_monitor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "mujoco_fixture.h"

namespace clever::sim {
namespace {

using ::testing::HasSubstr;

ModelPtr LoadModelFromString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  const int id = mj_findFileVFS(vfs.get(), "model.xml");
  std::memcpy(vfs->filedata[id], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr model(mj_loadXML("model.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  return model;
}

// The box's centre at `z_m`: resting on the plane at 0.2, penetrating it by 0.2 - z below.
std::string BoxXml(double z_m, bool gravity = true) {
  return std::string("<mujoco><option gravity=\"0 0 ") + (gravity ? "-9.81" : "0") +
         "\"/><worldbody><geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>"
         "<body name=\"box\" pos=\"0 0 " +
         std::to_string(z_m) +
         "\"><freejoint/><geom name=\"cube\" type=\"box\" size=\"0.2 0.2 0.2\"/></body>"
         "</worldbody></mujoco>";
}

class StabilityMonitorTest : public test::MujocoTest {
 protected:
  void Load(const std::string& xml) {
    model_ = LoadModelFromString(xml);
    data_.reset(mj_makeData(model_.get()));
  }
  ModelPtr model_;
  DataPtr data_;
};

TEST_F(StabilityMonitorTest, ABoxRestingOnTheFloorStaysOk) {
  Load(BoxXml(0.2));
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  for (int i = 0; i < 500; ++i) {
    mj_step(model_.get(), data_.get());
    ASSERT_TRUE(monitor.Check(data_.get(), data_->time).ok) << monitor.status().cause;
  }
  EXPECT_TRUE(monitor.status().cause.empty());
}

TEST_F(StabilityMonitorTest, ANaNInQposFailsWithTheIndexAndTheTime) {
  Load(BoxXml(0.2));
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  for (int i = 0; i < 3; ++i) mj_step(model_.get(), data_.get());
  data_->qpos[2] = std::numeric_limits<double>::quiet_NaN();
  const StabilityStatus& s = monitor.Check(data_.get(), data_->time);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.cause, "NaN/Inf in qpos[2]");
  EXPECT_DOUBLE_EQ(s.time_s, 3 * model_->opt.timestep);
}

TEST_F(StabilityMonitorTest, AnInfiniteQvelFailsAndTheFailureStays) {
  Load(BoxXml(0.2));
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  data_->qvel[4] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(monitor.Check(data_.get(), data_->time).cause, "NaN/Inf in qvel[4]");
  // Once failed it stays failed with the first cause, even with a good state.
  data_->qvel[4] = 0.0;
  EXPECT_FALSE(monitor.Check(data_.get(), data_->time).ok);
  EXPECT_EQ(monitor.status().cause, "NaN/Inf in qvel[4]");
}

TEST_F(StabilityMonitorTest, AMujocoWarningFailsTheRun) {
  Load(BoxXml(0.2));
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  // A NaN velocity makes mj_step warn (mjWARN_BADQVEL, info: the index) and reset the state, so
  // only the warning tells that something went wrong.
  data_->time = 0.1;
  data_->qvel[1] = std::numeric_limits<double>::quiet_NaN();
  mj_step(model_.get(), data_.get());
  // Stepped from 0.1 s: MuJoCo reset the data, its clock too, before stepping on.
  EXPECT_NEAR(data_->time, 0.002, 1e-12);
  const StabilityStatus& s = monitor.Check(data_.get(), 0.102);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.cause, "MuJoCo warning: bad number in qvel (info 1)");
  EXPECT_EQ(s.time_s, 0.102);  // the run's time of the blow-up, not MuJoCo's reset clock
  // The fixture fails a test on any MuJoCo warning: this one was provoked.
  ASSERT_EQ(test::MujocoWarnings().size(), 1u);
  EXPECT_THAT(test::MujocoWarnings()[0], HasSubstr("Nan, Inf or huge value in QVEL"));
  test::MujocoWarnings().clear();
}

TEST_F(StabilityMonitorTest, TooManyVisualGeomsIsNoPhysicsFailure) {
  Load(BoxXml(0.2));
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  // What mjv_addGeoms records when a scene is full: a rendering matter.
  data_->warning[mjWARN_VGEOMFULL].number += 1;
  EXPECT_TRUE(monitor.Check(data_.get(), data_->time).ok);
}

TEST_F(StabilityMonitorTest, KineticEnergyAboveTheLimitFailsAtTheNextEnergyCheck) {
  // Weightless, 10 m/s: E = m v^2 / 2 = 64 kg x 100 / 2 = 3200 J, above the 2000 J default.
  Load(BoxXml(1.0, /*gravity=*/false));
  ASSERT_NEAR(model_->body_mass[1], 64.0, 1e-9);
  data_->qvel[0] = 10.0;
  StabilityMonitor monitor(model_.get(), StabilityParams{});  // energy every 10 steps
  for (int i = 1; i < 10; ++i) {
    mj_step(model_.get(), data_.get());
    ASSERT_TRUE(monitor.Check(data_.get(), data_->time).ok) << "step " << i;
  }
  mj_step(model_.get(), data_.get());
  const StabilityStatus& s = monitor.Check(data_.get(), data_->time);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.cause, "energy blow-up: kinetic energy 3200 J exceeds 2000 J");
}

TEST_F(StabilityMonitorTest, KineticEnergyBelowTheLimitIsOk) {
  // 5 m/s: 800 J, checked at every step.
  Load(BoxXml(1.0, /*gravity=*/false));
  data_->qvel[0] = 5.0;
  StabilityParams p;
  p.energy_check_every_steps = 1;
  StabilityMonitor monitor(model_.get(), p);
  for (int i = 0; i < 20; ++i) {
    mj_step(model_.get(), data_.get());
    ASSERT_TRUE(monitor.Check(data_.get(), data_->time).ok) << monitor.status().cause;
  }
  // The same with a 500 J limit fails at the first step.
  p.max_kinetic_energy_J = 500.0;
  StabilityMonitor strict(model_.get(), p);
  mj_step(model_.get(), data_.get());
  EXPECT_EQ(strict.Check(data_.get(), data_->time).cause,
            "energy blow-up: kinetic energy 800 J exceeds 500 J");
}

TEST_F(StabilityMonitorTest, AContactDeeperThanTheLimitFailsNamingBothGeoms) {
  // The box's centre at 0.1 m: its bottom 0.1 m below the floor, beyond the 0.05 m default.
  Load(BoxXml(0.1));
  mj_forward(model_.get(), data_.get());
  ASSERT_GT(data_->ncon, 0);
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  const StabilityStatus& s = monitor.Check(data_.get(), data_->time);
  EXPECT_FALSE(s.ok);
  EXPECT_THAT(s.cause, HasSubstr("exploding contact: penetration 0.1 m between geoms "));
  EXPECT_THAT(s.cause, HasSubstr("floor"));
  EXPECT_THAT(s.cause, HasSubstr("cube"));
  EXPECT_THAT(s.cause, HasSubstr("exceeds 0.05 m"));
}

TEST_F(StabilityMonitorTest, AShallowContactIsOk) {
  // 1 cm deep: within the 0.05 m limit.
  Load(BoxXml(0.19));
  mj_forward(model_.get(), data_.get());
  ASSERT_GT(data_->ncon, 0);
  StabilityMonitor monitor(model_.get(), StabilityParams{});
  EXPECT_TRUE(monitor.Check(data_.get(), data_->time).ok) << monitor.status().cause;
}

}  // namespace
}  // namespace clever::sim
