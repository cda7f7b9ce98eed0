// The manipulability map of the real arm (models/clever.xml) as `clever manipulability` computes
// it: the tool held at the home height and orientation, the planar rows (x, y, ω_z) counted.
#include <gtest/gtest.h>

#include <cmath>

#include "clever/control/manipulability_map.h"
#include "clever/sim/arm_chain.h"
#include "clever/sim/clever_sim.h"

namespace clever::sim {
namespace {

using control::ManipulabilityMap;

const std::string kModel = std::string(CLEVER_SOURCE_DIR) + "/models/clever.xml";

class ArmManipulabilityMap : public ::testing::Test {
 protected:
  ArmManipulabilityMap()
      : sim_(kModel, 0.001), chain_(BuildArmChain(sim_)), q_home_(sim_.HomeArmQ()) {}

  // A 0.1 m grid through the home TCP, from 0.6 m behind it to 0.3 m ahead, ±0.7 m sideways.
  ManipulabilityMap::Params Params() const {
    const Transform X_P_tool = chain_.ForwardKinematics(q_home_);
    ManipulabilityMap::Params p;
    p.x_min_m = X_P_tool.p.x() - 0.6;
    p.x_max_m = X_P_tool.p.x() + 0.3;
    p.y_min_m = -0.7;
    p.y_max_m = 0.7;
    p.step_m = 0.1;
    p.z_m = X_P_tool.p.z();
    p.A_tool_P = X_P_tool.R;
    p.ik.q_pref_rad = q_home_;
    p.manipulability_rows = std::array<bool, 6>{true, true, false, false, false, true};
    return p;
  }

  CleverSim sim_;
  control::SerialChain chain_;
  Eigen::VectorXd q_home_;
};

TEST_F(ArmManipulabilityMap, TheCellAtTheHomeToolPositionIsReachedInTheHomePosture) {
  const auto map = ManipulabilityMap(chain_, Params()).Compute(q_home_);
  const auto& home_cell = map.at(6, 7);  // x_min + 0.6 m, y = 0
  ASSERT_TRUE(home_cell.reachable);
  // Home reaches its own pose with nothing left for the posture task: the IK returns it as is.
  EXPECT_LT((home_cell.q - q_home_).norm(), 1e-9);
}

TEST_F(ArmManipulabilityMap, TenTimesMoreRandomRestartsReachNoFurtherCell) {
  const auto map = ManipulabilityMap(chain_, Params()).Compute(q_home_);
  ManipulabilityMap::Params thorough = Params();
  thorough.random_restarts *= 10;
  thorough.restart_seed = 7;
  const auto reference = ManipulabilityMap(chain_, thorough).Compute(q_home_);
  int reachable = 0;
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    EXPECT_EQ(map.cells[i].reachable, reference.cells[i].reachable)
        << "(" << map.cells[i].x_m << ", " << map.cells[i].y_m << ")";
    reachable += map.cells[i].reachable ? 1 : 0;
  }
  EXPECT_GT(reachable, static_cast<int>(map.cells.size()) / 4);
}

TEST_F(ArmManipulabilityMap, TheProposalIsAheadOfTheMinimumXWithEveryCellWithinTheMarginReached) {
  const auto map = ManipulabilityMap(chain_, Params()).Compute(q_home_);
  const ManipulabilityMap::ProposalParams params;
  const auto best = ManipulabilityMap::ProposePreferredPoint(map, params);
  ASSERT_TRUE(best.has_value());
  EXPECT_GE(best->cell.x_m, params.x_min_m);
  EXPECT_GT(best->ix, 0);
  EXPECT_LT(best->ix, map.nx - 1);
  EXPECT_GT(best->iy, 0);
  EXPECT_LT(best->iy, map.ny - 1);
  for (const auto& cell : map.cells) {
    if (std::hypot(cell.x_m - best->cell.x_m, cell.y_m - best->cell.y_m) <=
        params.margin_radius_m + 1e-9) {
      EXPECT_TRUE(cell.reachable) << "(" << cell.x_m << ", " << cell.y_m << ")";
      EXPECT_GE(cell.manipulability, best->margin_manipulability);
    }
  }
}

}  // namespace
}  // namespace clever::sim
