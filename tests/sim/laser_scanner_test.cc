// The simulated laser scanner, MuJoCo in the loop: ranges to a wall at a known distance, robot
// geoms not seen, noise and dropouts as parametrised (seeded, deterministic), frames of the points,
// and a 3D sweep of the factory hall's table taken while the head tilts, which sees the three cups.
// Any MuJoCo warning fails a test (MujocoTest).
#include "clever/sim/laser_scanner.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/sensors/head_sweep_plan.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/head_sweep.h"
#include "clever/sim/mujoco_handles.h"
#include "mujoco_fixture.h"

namespace clever::sim {
namespace {

using sensors::HeadSweepPlan;
using sensors::LaserRangeModel;
using sensors::RangeStatus;

/// Loads MJCF text through MuJoCo's virtual file system.
ModelPtr LoadXmlString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(xml.size());
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "scene.xml", size), 0);
  const int index = mj_findFileVFS(vfs.get(), "scene.xml");
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, 1000> error{};
  ModelPtr m(mj_loadXML("scene.xml", vfs.get(), error.data(), static_cast<int>(error.size())));
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << error.data();
  return m;
}

/// A wall whose inner face is the plane x = 2 (y in [-3, 3], z in [0, 2]); a platform `base` at
/// (0.5, 0.2) turned by 30 deg with the scanner site `laser` 0.3 m up on its front, inside a
/// group-2 housing, and a group-`obstacle_group` box 0.5 m ahead of the site across the beams.
std::string WallScene(int obstacle_group) {
  return R"(<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="wall" type="box" pos="2.1 0 1" size="0.1 3 1"/>
    <body name="base" pos="0.5 0.2 0" euler="0 0 30" >
      <geom name="chassis" type="box" size="0.3 0.2 0.1" pos="0 0 0.1" group="2"/>
      <geom name="housing" type="box" size="0.05 0.07 0.09" pos="0.35 0 0.3" group="2"/>
      <site name="laser" pos="0.35 0 0.3"/>
      <geom name="obstacle" type="box" size="0.02 0.1 0.5" pos="0.85 0 0.5" group=")" +
         std::to_string(obstacle_group) + R"("/>
    </body>
  </worldbody>
</mujoco>)";
}

constexpr double kDeg = kPi / 180.0;
constexpr double kYaw = 30.0 * kDeg;

LaserRangeModel::Params NoiseFree() {
  LaserRangeModel::Params p;
  p.range_sigma_m = 0.0;
  p.range_resolution_m = 0.0;
  p.dropout_probability = 0.0;
  return p;
}

class LaserScannerTest : public test::MujocoTest {};

TEST_F(LaserScannerTest, AWallAtAKnownDistanceGivesTheRangeOfEachBeamInBothFrames) {
  ModelPtr m = LoadXmlString(WallScene(2));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  LaserScanner scanner(m.get(), "laser", NoiseFree(), 1);
  ScanLine line;
  scanner.Scan(d.get(), &line);
  ASSERT_EQ(line.range_m.size(), 361u);

  // Site in W: base (0.5, 0.2) + R(30 deg) (0.35, 0).
  const Eigen::Vector3d p_WL(0.5 + 0.35 * std::cos(kYaw), 0.2 + 0.35 * std::sin(kYaw), 0.3);
  EXPECT_NEAR((line.X_WL.p - p_WL).norm(), 0.0, 1e-12);
  int valid = 0;
  std::size_t point = 0;
  for (int i = 0; i < 361; ++i) {
    const double a_W = kYaw + line.angle_rad[static_cast<std::size_t>(i)];
    // Beam i meets the plane x = 2 at range (2 - x_L) / cos(a_W), if it points at it, the hit is
    // on the wall (|y| <= 3) and within the 8 m range.
    const double r = std::cos(a_W) > 1e-9 ? (2.0 - p_WL.x()) / std::cos(a_W) : -1.0;
    const bool on_wall = r > 0 && std::abs(p_WL.y() + r * std::sin(a_W)) <= 3.0 && r <= 8.0;
    SCOPED_TRACE("beam " + std::to_string(i));
    if (!on_wall) {
      EXPECT_EQ(line.status[static_cast<std::size_t>(i)], RangeStatus::kNoReturn);
      continue;
    }
    ASSERT_EQ(line.status[static_cast<std::size_t>(i)], RangeStatus::kValid);
    // mj_ray's analytic box intersection: exact to rounding (measured residuals of range and P
    // point 1.3e-15 m): 1e-14.
    EXPECT_NEAR(line.range_m[static_cast<std::size_t>(i)], r, 1e-14);
    ASSERT_LT(point, line.points_W.size());
    EXPECT_EQ(line.point_beam[point], i);
    EXPECT_NEAR(line.points_W[point].x(), 2.0, 1e-14);
    // In P: the site's offset plus the range along the beam's angle in the platform's x-y plane.
    const double a_L = line.angle_rad[static_cast<std::size_t>(i)];
    const Eigen::Vector3d p_P(0.35 + r * std::cos(a_L), r * std::sin(a_L), 0.3);
    EXPECT_NEAR((line.points_P[point] - p_P).norm(), 0.0, 1e-14);
    ++point;
    ++valid;
  }
  EXPECT_EQ(point, line.points_W.size());
  // Beams from -90 deg to the wall's right end and up to its left end: most of the half circle.
  EXPECT_GT(valid, 200);
}

TEST_F(LaserScannerTest, AVerticalFanMeetsTheWallAboveAndTheFloorBelow) {
  ModelPtr m = LoadXmlString(WallScene(2));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  LaserRangeModel::Params p = NoiseFree();
  p.plane = sensors::ScanPlane::kXZ;  // as for a sweep by the pan joint; + angle = up
  LaserScanner scanner(m.get(), "laser", p, 1);
  ScanLine line;
  scanner.Scan(d.get(), &line);
  const int wall = mj_name2id(m.get(), mjOBJ_GEOM, "wall");
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  const double x_L = 0.5 + 0.35 * std::cos(kYaw);
  int on_wall = 0, on_floor = 0;
  for (std::size_t i = 0; i < line.range_m.size(); ++i) {
    const double a = line.angle_rad[i];
    SCOPED_TRACE("beam " + std::to_string(i));
    if (std::cos(a) < 1e-6) continue;  // straight up or down
    // The beam heads along the platform's x (30 deg in W): it meets x = 2 at this range.
    // Exact to rounding (measured residuals below 1e-15 m): 1e-14.
    const double r_wall = (2.0 - x_L) / (std::cos(a) * std::cos(kYaw));
    const double z_wall = 0.3 + r_wall * std::sin(a);
    const double r_floor = a < 0.0 ? 0.3 / std::sin(-a) : -1.0;
    if (r_floor > 0.0 && r_floor < r_wall) {
      EXPECT_EQ(line.geom_id[i], floor);
      EXPECT_NEAR(line.range_m[i], r_floor, 1e-14);
      ++on_floor;
    } else if (z_wall <= 2.0) {
      EXPECT_EQ(line.geom_id[i], wall);
      EXPECT_NEAR(line.range_m[i], r_wall, 1e-14);
      ++on_wall;
    }
  }
  EXPECT_GT(on_wall, 50);
  EXPECT_GT(on_floor, 50);
}

TEST_F(LaserScannerTest, TheRobotsOwnGeomsAreNotSeenButTheSameGeomInAnotherGroupIs) {
  for (const int group : {2, 0}) {
    SCOPED_TRACE("obstacle in group " + std::to_string(group));
    ModelPtr m = LoadXmlString(WallScene(group));
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    LaserScanner scanner(m.get(), "laser", NoiseFree(), 1);
    ScanLine line;
    scanner.Scan(d.get(), &line);
    const int obstacle = mj_name2id(m.get(), mjOBJ_GEOM, "obstacle");
    const int wall = mj_name2id(m.get(), mjOBJ_GEOM, "wall");
    int on_obstacle = 0;
    for (std::size_t i = 0; i < line.geom_id.size(); ++i) {
      const int g = line.geom_id[i];
      if (g >= 0) {
        EXPECT_TRUE(g == wall || g == obstacle) << "beam " << i << " hit geom " << g;
      }
      if (g == obstacle) ++on_obstacle;
    }
    // The 0.2 m wide obstacle 0.48 m ahead of the site covers atan(0.1 / 0.48) = +-11.8 deg:
    // 47 beams at 0.5 deg.
    if (group == 2) {
      EXPECT_EQ(on_obstacle, 0);
      EXPECT_EQ(line.geom_id[180], wall);
    } else {
      EXPECT_EQ(on_obstacle, 47);
      EXPECT_NEAR(line.range_m[180], 0.48, 1e-14);
    }
  }
}

TEST_F(LaserScannerTest, RangeNoiseAndDropoutsMatchTheDataSheetParameters) {
  ModelPtr m = LoadXmlString(WallScene(2));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  LaserRangeModel::Params p;  // LMS 200 mm mode: sigma 5 mm, 1 mm grid; 1 % dropouts
  LaserScanner scanner(m.get(), "laser", p, 11);
  ScanLine line;
  long in_range = 0, dropouts = 0, valid = 0;
  double sum = 0.0, sum_sq = 0.0;
  for (int k = 0; k < 300; ++k) {
    scanner.Scan(d.get(), &line);
    for (std::size_t i = 0; i < line.status.size(); ++i) {
      if (line.true_range_m[i] < p.min_range_m || line.true_range_m[i] > p.max_range_m) continue;
      ++in_range;
      if (line.status[i] == RangeStatus::kDropout) {
        ++dropouts;
        continue;
      }
      const double e = line.range_m[i] - line.true_range_m[i];
      sum += e;
      sum_sq += e * e;
      ++valid;
    }
  }
  ASSERT_GT(valid, 50000);
  const double mean = sum / static_cast<double>(valid);
  const double sd = std::sqrt(sum_sq / static_cast<double>(valid) - mean * mean);
  const double rate = static_cast<double>(dropouts) / static_cast<double>(in_range);
  // Standard errors: mean 5 mm / sqrt(valid) < 22 um, sd < 16 um, dropout rate
  // sqrt(0.01 * 0.99 / n) < 0.045 %: allow 5 of each.
  EXPECT_NEAR(mean, 0.0, 1.1e-4);
  EXPECT_NEAR(sd, std::sqrt(0.005 * 0.005 + 0.001 * 0.001 / 12.0), 8e-5);
  EXPECT_NEAR(rate, 0.01, 0.0023);
}

TEST_F(LaserScannerTest, TheSameSeedGivesTheSameScanAndAnotherSeedAnother) {
  ModelPtr m = LoadXmlString(WallScene(2));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  LaserScanner a(m.get(), "laser", LaserRangeModel::Params(), 5);
  LaserScanner b(m.get(), "laser", LaserRangeModel::Params(), 5);
  LaserScanner c(m.get(), "laser", LaserRangeModel::Params(), 6);
  ScanLine la, lb, lc;
  for (int k = 0; k < 3; ++k) {
    a.Scan(d.get(), &la);
    b.Scan(d.get(), &lb);
    c.Scan(d.get(), &lc);
    ASSERT_EQ(la.points_W.size(), lb.points_W.size());
    for (std::size_t i = 0; i < la.points_W.size(); ++i)
      EXPECT_EQ(la.points_W[i], lb.points_W[i]) << "line " << k << " point " << i;
    EXPECT_EQ(la.status, lb.status);
    int differ = 0;
    for (std::size_t i = 0; i < la.range_m.size(); ++i)
      if (la.status[i] == RangeStatus::kValid && la.range_m[i] != lc.range_m[i]) ++differ;
    EXPECT_GT(differ, 100);
  }
}

TEST_F(LaserScannerTest, AMissingSiteOrBodyIsAnInputErrorNamingIt) {
  ModelPtr m = LoadXmlString(WallScene(2));
  try {
    LaserScanner s(m.get(), "scanner9", LaserRangeModel::Params(), 1);
    FAIL() << "missing site accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'scanner9'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LaserScanner(m.get(), "laser", LaserRangeModel::Params(), 1, "chassis_body"),
               InputError);
}

// --- the robot in the factory hall ---

using HallSweep = HeadSweep;

/// The 3D scan as Clever took it (sim/head_sweep.h): the head's tilt servo follows the sweep
/// plan, one line per planned tick at the state of that tick.
HallSweep SweepTheTable(CleverSim* sim, const HeadSweepPlan& plan, std::uint64_t seed) {
  return TakeHeadSweep(sim, plan, LaserRangeModel::Params(), seed);
}

/// Distance of p to the surface of the solid upright cylinder of radius R from z0 to z1 about the
/// vertical axis through c (MuJoCo's cylinder is solid: rays from above hit its top cap).
double DistanceToCylinder(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double R, double z0,
                          double z1) {
  const double dr = std::hypot(p.x() - c.x(), p.y() - c.y()) - R;
  const double dz = std::max(z0 - p.z(), p.z() - z1);  // < 0 between the caps
  if (dr <= 0.0 && dz <= 0.0) return std::min(-dr, -dz);
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
}

/// Distance of p to the surface of a world-aligned box with centre c and half sizes h.
double DistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  if (q.maxCoeff() <= 0.0) return -q.maxCoeff();
  return q.cwiseMax(0.0).norm();
}

TEST_F(LaserScannerTest, ATiltSweepOfTheTableSeesTheThreeCupsAndNoRobotGeom) {
  CleverSim sim(test::ModelPath("scenes/factory_hall.xml"), 0.0);
  sim.Reset(Pose2{}, nullptr);
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  const HeadSweepPlan plan = HeadSweepPlan::Create(HeadSweepPlan::Params(), m->opt.timestep);
  const HallSweep sweep = SweepTheTable(&sim, plan, 1);

  const int table_top = RequireId(m, mjOBJ_GEOM, "table_top", "");
  std::array<int, 3> cup_wall{}, cup_handle{};
  for (int c = 0; c < 3; ++c) {
    const std::string cup = "cup_" + std::to_string(c + 1);
    cup_wall[static_cast<std::size_t>(c)] = RequireId(m, mjOBJ_GEOM, cup + "_wall", "");
    cup_handle[static_cast<std::size_t>(c)] = RequireId(m, mjOBJ_GEOM, cup + "_handle", "");
  }
  std::array<int, 3> hits{};
  std::array<double, 3> worst_cup_m{};
  int table_points = 0;
  double worst_table_m = 0.0;
  for (const ScanLine& line : sweep.lines) {
    for (std::size_t i = 0; i < line.geom_id.size(); ++i) {
      const int g = line.geom_id[i];
      if (g >= 0) {
        ASSERT_NE(m->geom_group[g], LaserScanner::kRobotGeomGroup) << "robot geom " << g;
      }
    }
    for (std::size_t j = 0; j < line.points_W.size(); ++j) {
      const int g = line.geom_id[static_cast<std::size_t>(line.point_beam[j])];
      const Eigen::Vector3d& p = line.points_W[j];
      const Eigen::Vector3d centre(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                   d->geom_xpos[3 * g + 2]);
      if (g == table_top) {
        ++table_points;
        const Eigen::Vector3d half(m->geom_size[3 * g], m->geom_size[3 * g + 1],
                                   m->geom_size[3 * g + 2]);
        worst_table_m = std::max(worst_table_m, DistanceToBox(p, centre, half));
      }
      for (std::size_t c = 0; c < 3; ++c) {
        if (g == cup_handle[c]) ++hits[c];
        if (g != cup_wall[c]) continue;
        ++hits[c];
        const double R = m->geom_size[3 * g], half_height = m->geom_size[3 * g + 1];
        worst_cup_m[c] = std::max(
            worst_cup_m[c],
            DistanceToCylinder(p, centre, R, centre.z() - half_height, centre.z() + half_height));
      }
    }
  }
  std::cout << "cup hits " << hits[0] << " " << hits[1] << " " << hits[2]
            << ", worst distance to the cup " << worst_cup_m[0] << " " << worst_cup_m[1] << " "
            << worst_cup_m[2] << " m; table points " << table_points
            << ", worst distance to the table top " << worst_table_m << " m\n";
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE("cup_" + std::to_string(c + 1));
    // An 80 mm cup at about 1.95 m spans 2.3 deg (4-5 beams at 0.5 deg) and, with its top, about
    // 3 deg of tilt (12 lines at 0.25 deg): about 55 points (measured 56-63 with seed 1).
    EXPECT_GT(hits[c], 40);
    // Range noise 5 mm moves a point along its ray by at most about 5 sigma: 25 mm.
    EXPECT_LT(worst_cup_m[c], 0.025);
  }
  EXPECT_GT(table_points, 1000);
  EXPECT_LT(worst_table_m, 0.025);
}

TEST_F(LaserScannerTest, EachLineOfTheSweepIsPlacedWithTheHeadPoseOfItsOwnInstant) {
  CleverSim sim(test::ModelPath("scenes/factory_hall.xml"), 0.0);
  sim.Reset(Pose2{}, nullptr);
  const HeadSweepPlan plan =
      HeadSweepPlan::Create(HeadSweepPlan::Params(), sim.model()->opt.timestep);
  const HallSweep sweep = SweepTheTable(&sim, plan, 2);
  ASSERT_EQ(sweep.lines.size(), plan.lines().size());
  for (std::size_t k = 0; k < sweep.lines.size(); ++k) {
    const ScanLine& l = sweep.lines[k];
    // The site's x axis points down by the tilt angle (+ tilt = look down; platform level within
    // 0.02 deg, models/README.md): pitch from X_WL equals the joint angle at that instant
    // (measured within 1.8e-5 rad: the platform's tilt): 2e-4.
    const Eigen::Vector3d x_W = l.X_WL.R.col(0);
    EXPECT_NEAR(std::asin(-x_W.z()), sweep.tilt_rad[k], 2e-4) << "line " << k;
    if (k > 0) {
      EXPECT_GT(l.t_s, sweep.lines[k - 1].t_s);
      EXPECT_GT(sweep.tilt_rad[k], sweep.tilt_rad[k - 1]) << "the head moves between lines";
    }
    // Mid-sweep the head moves at the planned rate (9.4 deg/s) while the line is taken
    // (measured within 0.44 %): 5 %.
    if (k > 10 && k + 10 < sweep.lines.size()) {
      EXPECT_NEAR(sweep.tilt_radps[k], plan.rate_radps(), 0.05 * plan.rate_radps()) << "line " << k;
    }
  }
}

TEST_F(LaserScannerTest, ThePlatformLaserSeesTheTableLegsInItsScanPlane) {
  CleverSim sim(test::ModelPath("scenes/factory_hall.xml"), 0.0);
  sim.Reset(Pose2{}, nullptr);
  const mjModel* m = sim.model();
  LaserScanner laser(m, "laser", LaserRangeModel::Params(), 3);
  ScanLine line;
  laser.Scan(sim.data(), &line);
  const int leg3 = RequireId(m, mjOBJ_GEOM, "table_leg_3", "");
  const int leg4 = RequireId(m, mjOBJ_GEOM, "table_leg_4", "");
  int leg_points = 0;
  for (std::size_t j = 0; j < line.points_W.size(); ++j) {
    // Horizontal beams 0.30 m above the floor: z in P is the site height whatever the noise.
    EXPECT_NEAR(line.points_P[j].z(), 0.30, 1e-3);
    const int g = line.geom_id[static_cast<std::size_t>(line.point_beam[j])];
    if (g != leg3 && g != leg4) continue;
    ++leg_points;
    // Front legs: 50 mm square, front face at x = 1.8 - 0.35 - 0.025 = 1.425 m; 5 mm noise.
    EXPECT_NEAR(line.points_W[j].x(), 1.425 + 0.0125, 0.0125 + 0.02);
  }
  EXPECT_GE(leg_points, 2);
}

}  // namespace
}  // namespace clever::sim
