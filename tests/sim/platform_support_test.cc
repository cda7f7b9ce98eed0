// The platform stands as a differential drive does: the two drive wheels carry most of its weight
// and the four free casters the rest (sprung casters, models/README.md), so that the wheels keep
// their grip when the drives push at their rated torque.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "clever/sim/clever_sim.h"
#include "mujoco_fixture.h"

namespace clever::sim {
namespace {

using test::ModelPath;

struct Support {
  double wheels_N = 0.0;
  double casters_N = 0.0;
  int casters_touching = 0;
};

// The normal forces of this instant's floor contacts on the wheel and caster geoms.
Support FloorSupport(const mjModel* m, mjData* d) {
  Support s;
  bool touching[4] = {false, false, false, false};
  const char* casters[4] = {"caster_front_left", "caster_front_right", "caster_rear_left",
                            "caster_rear_right"};
  const int wheel_l = mj_name2id(m, mjOBJ_GEOM, "wheel_left_geom");
  const int wheel_r = mj_name2id(m, mjOBJ_GEOM, "wheel_right_geom");
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    for (const int g : {c.geom1, c.geom2}) {
      if (g == wheel_l || g == wheel_r) s.wheels_N += f[0];
      for (int k = 0; k < 4; ++k) {
        if (g == mj_name2id(m, mjOBJ_GEOM, casters[k])) {
          s.casters_N += f[0];
          touching[k] = touching[k] || f[0] > 0.0;
        }
      }
    }
  }
  s.casters_touching = static_cast<int>(std::count(touching, touching + 4, true));
  return s;
}

class PlatformSupport : public test::MujocoTest {};

TEST_F(PlatformSupport, TheDriveWheelsCarryMostOfTheWeightAndEveryCasterTouches) {
  for (const char* rel : {"clever.xml", "scenes/factory_hall.xml", "scenes/payload_10kg.xml"}) {
    CleverSim sim(ModelPath(rel), 0.0);
    const ArmVector q = sim.HomeArmQ();
    sim.Reset(Pose2{}, &q);
    for (int i = 0; i < 500; ++i) sim.Step();
    const Support s = FloorSupport(sim.model(), sim.mutable_data());
    const double share = s.wheels_N / (s.wheels_N + s.casters_N);
    std::printf(
        "%s: wheels carry %.1f N, casters %.1f N (%.1f %% on the wheels), %d casters touch\n", rel,
        s.wheels_N, s.casters_N, 100.0 * share, s.casters_touching);
    // A differential drive with sprung casters: at least two thirds on the drive wheels (measured
    // 77 % with the casters' softer contacts, 36 % with MuJoCo's default on all six), and no
    // caster in the air (the platform would rock).
    EXPECT_GT(share, 2.0 / 3.0) << rel;
    EXPECT_EQ(s.casters_touching, 4) << rel;
  }
}

// The drives step to their top rate from standing: the velocity servos saturate at their rated
// 30 N m per wheel (300 N at the rim, 3.6 m/s^2 for the 167 kg robot). With the wheels' share of
// the weight and rubber's friction of 1 the wheels grip; slip is the rim speed the platform does
// not make: 1 - v_platform / (r omega).
TEST_F(PlatformSupport, UnderFullDriveTorqueTheWheelsLoseLessThanTwoPercentOfTheirPath) {
  CleverSim sim(ModelPath("clever.xml"), 0.0);
  const ArmVector q = sim.HomeArmQ();
  sim.Reset(Pose2{}, &q);
  for (int i = 0; i < 200; ++i) sim.Step();
  const mjModel* m = sim.model();
  const double r_m = sim.geometry().wheel_radius_m;
  const int wheel_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "wheel_left_joint")];
  sim.SetWheelVelocities(12.0, 12.0);  // the actuators' ctrl limit, 1.2 m/s at the rim
  const Eigen::Vector3d x0_W = sim.X_WBase().p;
  const double wheel0_rad =
      sim.data()->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "wheel_left_joint")]];
  double slip_at_50ms = 0.0, v_at_50ms = 0.0, worst_slip = 0.0, t_worst = 0.0;
  for (int i = 1; i <= 300; ++i) {
    sim.Step();
    const double rim_mps = r_m * sim.data()->qvel[wheel_dof];
    const double v_mps = sim.X_WBase().R.col(0).dot(Eigen::Vector3d(sim.data()->qvel));
    const double slip = 1.0 - v_mps / rim_mps;
    if (i >= 20 && slip > worst_slip) {  // from 20 ms on: before, both speeds are a few mm/s
      worst_slip = slip;
      t_worst = 1e-3 * i;
    }
    if (i == 50) {
      slip_at_50ms = slip;
      v_at_50ms = v_mps;
    }
  }
  const double rim_path_m =
      r_m * (sim.data()->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "wheel_left_joint")]] -
             wheel0_rad);
  const double path_m = (sim.X_WBase().p - x0_W).norm();
  std::printf(
      "full drive torque from standing: %.3f m/s after 50 ms, slip %.2f %% then, at most "
      "%.2f %% (at %.3f s); over 0.3 s the platform went %.4f m of the rims' %.4f m (%.2f %% "
      "lost)\n",
      v_at_50ms, 100.0 * slip_at_50ms, 100.0 * worst_slip, t_worst, path_m, rim_path_m,
      100.0 * (1.0 - path_m / rim_path_m));
  EXPECT_GT(v_at_50ms, 0.1);  // it accelerates (about 3.6 m/s^2 would give 0.18 m/s)
  // Measured: 0.68 % of the rims' path lost (0.96 % with the casters as stiff as the wheels; the
  // peak slip ratio after 20 ms 4.1 %, 6.4 % then), the creep of MuJoCo's soft friction. The
  // bound is about three times that: a wheel that spins would lose far more.
  EXPECT_LT(1.0 - path_m / rim_path_m, 0.02);
}

}  // namespace
}  // namespace clever::sim
