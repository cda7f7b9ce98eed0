// Why the payload scenes and the gripper's switched hold use three `connect` equalities and not a
// `weld`: in MuJoCo 2.2.2 a weld's rotational constraint force reaches a force/torque sensor wrong
// (about doubled), while three non-collinear connects are read exactly. A regression test of
// MuJoCo's behaviour: if an upgrade fixes the weld, the first test fails and the note in
// ../shared/MUJOCO_NOTES.md and models/scenes/payload_10kg.xml can go.
//
// The model: a static "hand" body carrying the sensor site, a 2 kg block held beside it by either
// constraint, its centre of gravity 0.2 m from the site and 0.15 m from its body's origin (as a
// payload's off-centre insert: the weld must then hold a moment, not only a force). At rest the
// hand must support the block's weight m g and its moment r x (m g) about the site, whatever
// holds it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "mujoco_fixture.h"

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::string Scene(const std::string& hold) {
  return R"(<mujoco>
  <option timestep="0.001"/>
  <worldbody>
    <body name="hand" pos="0 0 1">
      <geom type="box" size="0.02 0.02 0.02" mass="0.001" contype="0" conaffinity="0"/>
      <site name="ft" pos="0 0 0"/>
    </body>
    <body name="block" pos="0.05 0 1">
      <freejoint/>
      <geom type="box" size="0.05 0.05 0.05" pos="0.15 0 0" mass="2" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <equality>)" +
         hold +
         R"(</equality>
  <sensor>
    <force name="f" site="ft"/>
    <torque name="t" site="ft"/>
  </sensor>
</mujoco>)";
}

/// The sensor's torque about y after the block settled in its constraint (2 s).
double SettledTorqueY_Nm(const std::string& hold) {
  namespace fs = std::filesystem;
  // One file per process and test: ctest runs the two tests (and other builds' copies) at once.
  const fs::path path = fs::temp_directory_path() /
                        ("clever_weld_ft_test_" + std::to_string(::getpid()) + "_" +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".xml");
  std::ofstream(path) << Scene(hold);
  std::array<char, 1000> err{};
  std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML(path.string().c_str(), nullptr, err.data(), static_cast<int>(err.size())));
  fs::remove(path);
  EXPECT_NE(m, nullptr) << err.data();
  if (!m) return 0.0;
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());
  return d->sensordata[m->sensor_adr[mj_name2id(m.get(), mjOBJ_SENSOR, "t")] + 1];
}

class WeldFtTest : public ::clever::test::MujocoTest {};

// r x (m g) with r = (0.2, 0, 0), m g = (0, 0, 2 x 9.81) upwards support: -0.2 x 19.62 = -3.924
// N m about y (the hand's own 1 g adds nothing: its centre is on the site).
constexpr double kExpectedTorqueY_Nm = -0.2 * 2.0 * 9.81;

TEST_F(WeldFtTest, AWeldsTorqueEntersTheSensorWithItsRotationalPartDoubledInMujoco222) {
  const double tau = SettledTorqueY_Nm(R"(<weld body1="hand" body2="block"/>)");
  std::printf("[weld] torque about y: %.4f N m (m g x r = %.4f N m)\n", tau, kExpectedTorqueY_Nm);
  // The weld holds the block's origin (0.05 m from the site: the force's moment, -0.981 N m) and
  // the weight's moment about that origin (0.15 m: -2.943 N m, the rotational part). The sensor
  // reads the first once and the second twice: -0.981 - 2 x 2.943 = -6.867 N m (measured -6.8670).
  const double doubled = -2.0 * 9.81 * (0.05 + 2.0 * 0.15);
  EXPECT_NEAR(tau, doubled, 0.01)
      << "the weld no longer reads as measured: if it reads m g x r now, MuJoCo fixed it; update "
         "MUJOCO_NOTES.md and the payload scenes";
}

TEST_F(WeldFtTest, ThreeConnectsAreReadExactly) {
  const double tau = SettledTorqueY_Nm(R"(
    <connect body1="hand" body2="block" anchor="0.05 0 0"/>
    <connect body1="hand" body2="block" anchor="0.05 0.05 0"/>
    <connect body1="hand" body2="block" anchor="0.1 0 0"/>)");
  std::printf("[weld] three connects, torque about y: %.4f N m (m g x r = %.4f N m)\n", tau,
              kExpectedTorqueY_Nm);
  // Measured -3.9232 N m: a residual of 0.0008 N m (the soft connects' sag); 0.01 N m is about
  // ten times it.
  EXPECT_NEAR(tau, kExpectedTorqueY_Nm, 0.01);
}

}  // namespace
