#include "clever/view/perturb_wrench.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

namespace clever::view {
namespace {

const std::string kModel = std::string(CLEVER_SOURCE_DIR) + "/models/clever.xml";

struct Loaded {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Loaded() {
    char err[1000] = "";
    m = mj_loadXML(kModel.c_str(), nullptr, err, sizeof(err));
    if (m != nullptr) {
      d = mj_makeData(m);
      mj_forward(m, d);
    }
  }
  ~Loaded() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }
  Loaded(const Loaded&) = delete;
  Loaded& operator=(const Loaded&) = delete;
};

// A drag of the gripper's reference point 0.1 m along W's y: MuJoCo's spring pulls the gripper
// along +y, the data is left as it was, and the force is proportional to the offset.
TEST(PerturbWrench, ReadsMuJoCosSpringOnTheSelectedBodyAndLeavesTheDataAsItWas) {
  Loaded l;
  ASSERT_NE(l.m, nullptr);
  const int gripper = mj_name2id(l.m, mjOBJ_BODY, "gripper");
  ASSERT_GT(gripper, 0);
  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(l.m, &scene, 1000);
  mjvPerturb p;
  mjv_defaultPerturb(&p);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam;
  mjv_defaultFreeCamera(l.m, &cam);
  mjv_updateScene(l.m, l.d, &opt, &p, &cam, mjCAT_ALL, &scene);  // initPerturb needs its camera
  p.select = gripper;
  mjv_initPerturb(l.m, l.d, &scene, &p);
  const double y0 = p.refpos[1];
  p.active = mjPERT_TRANSLATE;
  p.refpos[1] = y0 + 0.1;
  const BodyWrench w = PerturbWrench(l.m, l.d, p);
  p.refpos[1] = y0 + 0.2;
  const BodyWrench w2 = PerturbWrench(l.m, l.d, p);
  mjv_freeScene(&scene);
  EXPECT_EQ(w.body, gripper);
  EXPECT_GT(w.force_W_N.y(), 0.0);
  EXPECT_NEAR(w.force_W_N.x(), 0.0, 1e-9 * w.force_W_N.norm());
  EXPECT_NEAR(w2.force_W_N.y(), 2.0 * w.force_W_N.y(), 1e-9 * w2.force_W_N.norm());
  for (int i = 0; i < 6 * l.m->nbody; ++i) EXPECT_EQ(l.d->xfrc_applied[i], 0.0);
  std::printf("MuJoCo's drag stiffness on the gripper: %.6g N/m (subtree mass %.6g kg)\n",
              w.force_W_N.y() / 0.1, l.m->body_subtreemass[gripper]);
}

TEST(PerturbWrench, NothingSelectedOrNothingActiveIsNoWrench) {
  Loaded l;
  ASSERT_NE(l.m, nullptr);
  mjvPerturb p;
  mjv_defaultPerturb(&p);
  EXPECT_EQ(PerturbWrench(l.m, l.d, p).body, -1);
  p.select = mj_name2id(l.m, mjOBJ_BODY, "gripper");
  EXPECT_EQ(PerturbWrench(l.m, l.d, p).body, -1);  // selected, not dragged
}

TEST(PerturbWrench, TheFingersAreInTheGrippersSubtreeThePlatformIsNot) {
  Loaded l;
  ASSERT_NE(l.m, nullptr);
  const int gripper = mj_name2id(l.m, mjOBJ_BODY, "gripper");
  EXPECT_TRUE(InSubtree(l.m, gripper, gripper));
  EXPECT_TRUE(InSubtree(l.m, mj_name2id(l.m, mjOBJ_BODY, "finger_left"), gripper));
  EXPECT_FALSE(InSubtree(l.m, mj_name2id(l.m, mjOBJ_BODY, "base"), gripper));
  EXPECT_FALSE(InSubtree(l.m, mj_name2id(l.m, mjOBJ_BODY, "arm_link7"), gripper));
}

TEST(PerturbWrench, AboutPointMovesTheMomentAndLimitedScalesEachPart) {
  Loaded l;
  ASSERT_NE(l.m, nullptr);
  BodyWrench w;
  w.body = mj_name2id(l.m, mjOBJ_BODY, "gripper");
  w.force_W_N = Eigen::Vector3d(0, 10, 0);
  const Eigen::Vector3d c(l.d->xipos[3 * w.body], l.d->xipos[3 * w.body + 1],
                          l.d->xipos[3 * w.body + 2]);
  // About a point 0.1 m below the centre of mass: M = (c - p) x F = (0, 0, 0.1) x (0, 10, 0).
  const Wrench at = AboutPoint(l.d, w, c - Eigen::Vector3d(0, 0, 0.1));
  EXPECT_NEAR(at.torque_Nm.x(), -1.0, 1e-12);
  EXPECT_NEAR(at.torque_Nm.norm(), 1.0, 1e-12);
  Wrench big;
  big.force_N = Eigen::Vector3d(300, 400, 0);
  big.torque_Nm = Eigen::Vector3d(0, 0, 2);
  const Wrench lim = Limited(big, 50, 8);
  EXPECT_NEAR(lim.force_N.x(), 30.0, 1e-12);
  EXPECT_NEAR(lim.force_N.y(), 40.0, 1e-12);
  EXPECT_EQ(lim.torque_Nm.z(), 2.0);
}

}  // namespace
}  // namespace clever::view
