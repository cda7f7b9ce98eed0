#include "clever/control/manipulability_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "clever/core/error.h"
#include "test_chains.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using testing::PlanarChain;
using ::testing::ThrowsMessage;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Planar 2-link arm, l1 = 0.5 m, l2 = 0.4 m. At reach r: cos q2 = c(r) = (r² - l1² - l2²) / (2 l1
// l2), and the manipulability of the x-y task is w(r) = l1 l2 |sin q2| = l1 l2 sqrt(1 - c²):
// largest (l1 l2 = 0.2) at q2 = ±90°, i.e. at r* = sqrt(l1² + l2²) = sqrt(0.41) ≈ 0.6403 m; zero
// outside [l1 - l2, l1 + l2].
constexpr double kL1 = 0.5, kL2 = 0.4;

double AnalyticManipulability(double r_m) {
  const double c = (r_m * r_m - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);
  return std::abs(c) >= 1.0 ? 0.0 : kL1 * kL2 * std::sqrt(1.0 - c * c);
}

ManipulabilityMap::Params PlanarMapParams() {
  ManipulabilityMap::Params params;
  params.x_min_m = -1.0;
  params.x_max_m = 1.0;
  params.y_min_m = -1.0;
  params.y_max_m = 1.0;
  params.step_m = 0.05;
  params.z_m = 0.0;
  params.ik.task_weights << 1, 1, 0, 0, 0, 0;
  return params;
}

// Margin 0 and no bound on x: the proposal is the reachable cell of highest manipulability.
ManipulabilityMap::ProposalParams HighestManipulability() {
  ManipulabilityMap::ProposalParams params;
  params.x_min_m = -kInf;
  params.margin_radius_m = 0.0;
  return params;
}

class PlanarTwoLinkMap : public ::testing::Test {
 protected:
  PlanarTwoLinkMap()
      : chain_(PlanarChain({kL1, kL2})),
        map_(ManipulabilityMap(chain_, PlanarMapParams()).Compute(Eigen::Vector2d(0.0, 1.0))) {}
  SerialChain chain_;
  ManipulabilityMap::Map map_;
};

TEST_F(PlanarTwoLinkMap, CoversTheGridIncludingBothEnds) {
  EXPECT_EQ(map_.nx, 41);
  EXPECT_EQ(map_.ny, 41);
  EXPECT_EQ(map_.step_m, 0.05);
  EXPECT_NEAR(map_.at(40, 40).x_m, 1.0, 1e-12);
  EXPECT_NEAR(map_.at(0, 0).y_m, -1.0, 1e-12);
}

TEST_F(PlanarTwoLinkMap, ReachabilityFollowsTheAnnulus) {
  for (const auto& cell : map_.cells) {
    const double r = std::hypot(cell.x_m, cell.y_m);
    if (r > kL1 - kL2 + 0.02 && r < kL1 + kL2 - 0.02) {
      EXPECT_TRUE(cell.reachable) << "(" << cell.x_m << ", " << cell.y_m << ")";
    }
    if (r > kL1 + kL2 + 1e-6 || r < kL1 - kL2 - 1e-6) {
      EXPECT_FALSE(cell.reachable) << "(" << cell.x_m << ", " << cell.y_m << ")";
      EXPECT_EQ(cell.manipulability, 0.0);
      EXPECT_EQ(cell.q.size(), 0);
    }
  }
}

TEST_F(PlanarTwoLinkMap, ManipulabilityMatchesL1L2SinQ2AtEveryReachableCell) {
  for (const auto& cell : map_.cells) {
    if (!cell.reachable) continue;
    const double r = std::hypot(cell.x_m, cell.y_m);
    // The IK stops within 1e-5 m; away from the boundary (|c| < 0.99) dw/dr < 10, so 1e-3 is ample.
    const double c = (r * r - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);
    if (std::abs(c) < 0.99) {
      EXPECT_NEAR(cell.manipulability, AnalyticManipulability(r), 1e-3)
          << "(" << cell.x_m << ", " << cell.y_m << ")";
    }
  }
}

TEST_F(PlanarTwoLinkMap, WithoutMarginTheProposalIsTheCellOfHighestManipulability) {
  const double r_star = std::sqrt(kL1 * kL1 + kL2 * kL2);
  double best_on_grid = 0.0;
  for (const auto& cell : map_.cells) {
    best_on_grid = std::max(best_on_grid, AnalyticManipulability(std::hypot(cell.x_m, cell.y_m)));
  }
  const auto best = ManipulabilityMap::ProposePreferredPoint(map_, HighestManipulability());
  ASSERT_TRUE(best.has_value());
  EXPECT_NEAR(std::hypot(best->cell.x_m, best->cell.y_m), r_star, 0.05);  // within one grid step
  EXPECT_NEAR(best->cell.manipulability, best_on_grid, 1e-4);
  EXPECT_NEAR(best->cell.manipulability, kL1 * kL2, 1e-2);
  EXPECT_EQ(best->margin_manipulability, best->cell.manipulability);
}

TEST_F(PlanarTwoLinkMap, ThePreferredPointKeepsAheadOfTheMinimumX) {
  ManipulabilityMap::ProposalParams params = HighestManipulability();
  params.x_min_m = 0.5;
  const auto best = ManipulabilityMap::ProposePreferredPoint(map_, params);
  ASSERT_TRUE(best.has_value());
  EXPECT_GE(best->cell.x_m, 0.5);
  EXPECT_NEAR(std::hypot(best->cell.x_m, best->cell.y_m), std::sqrt(0.41), 0.05);
  params.x_min_m = 2.0;
  EXPECT_FALSE(ManipulabilityMap::ProposePreferredPoint(map_, params).has_value());
}

// With a margin, the proposal is the cell whose worst neighbour within the margin is best. For the
// 2-link arm w depends on r only and is largest at r*, so the best ring of width 2 R is centred
// near r*: the proposal stays within a step of r*, and its whole neighbourhood lies inside the
// annulus (it is reachable).
TEST_F(PlanarTwoLinkMap, WithAMarginTheProposalHasEveryNeighbourWithinItReachable) {
  ManipulabilityMap::ProposalParams params;
  params.x_min_m = 0.3;
  params.margin_radius_m = 0.15;
  const auto best = ManipulabilityMap::ProposePreferredPoint(map_, params);
  ASSERT_TRUE(best.has_value());
  EXPECT_GE(best->cell.x_m, params.x_min_m);
  EXPECT_NEAR(std::hypot(best->cell.x_m, best->cell.y_m), std::sqrt(0.41), 0.05);
  double worst = kInf;
  for (const auto& cell : map_.cells) {
    if (std::hypot(cell.x_m - best->cell.x_m, cell.y_m - best->cell.y_m) > 0.15 + 1e-9) continue;
    EXPECT_TRUE(cell.reachable) << "(" << cell.x_m << ", " << cell.y_m << ")";
    worst = std::min(worst, cell.manipulability);
  }
  EXPECT_EQ(best->margin_manipulability, worst);
  EXPECT_LT(best->margin_manipulability, best->cell.manipulability);
}

// Planar 3-link arm (0.5, 0.4, 0.2 m, joints limited to ±2.8 rad) reaching (x, y) with the tool
// pointing along +x (yaw 0). Its wrist is w = p - (l3, 0), a 2-link problem: q2 = ±acos(c(|w|)),
// q1 = atan2(w) - atan2(l2 sin q2, l1 + l2 cos q2), q3 = -(q1 + q2) (mod 2π). A cell is known
// reachable when one of the two elbow branches has every joint 0.05 rad inside its limits and
// |c| <= 0.98 (away from the annulus boundary); known unreachable when |c| > 1.
constexpr double kLimit = 2.8;
const std::vector<double> kThreeLinks = {0.5, 0.4, 0.2};

SerialChain LimitedPlanarChain() {
  SerialChain chain = PlanarChain(kThreeLinks);
  std::vector<RevoluteJoint> joints = chain.joints();
  for (auto& joint : joints) {
    joint.q_min_rad = -kLimit;
    joint.q_max_rad = kLimit;
  }
  return SerialChain(joints, chain.X_last_tip());
}

double WrapToPi(double a) { return std::remainder(a, 2.0 * kPi); }

double WristCosine(double x_m, double y_m) {
  const double l1 = kThreeLinks[0], l2 = kThreeLinks[1];
  const double wx = x_m - kThreeLinks[2];
  return (wx * wx + y_m * y_m - l1 * l1 - l2 * l2) / (2 * l1 * l2);
}

bool KnownReachable(double x_m, double y_m) {
  const double l1 = kThreeLinks[0], l2 = kThreeLinks[1];
  const double c = WristCosine(x_m, y_m);
  if (std::abs(c) > 0.98) return false;
  const double wx = x_m - kThreeLinks[2];
  for (double sign : {1.0, -1.0}) {
    const double q2 = sign * std::acos(c);
    const double q1 = WrapToPi(std::atan2(y_m, wx) - std::atan2(l2 * std::sin(q2), l1 + l2 * c));
    const double q3 = WrapToPi(-q1 - q2);
    const double inside = kLimit - 0.05;
    if (std::abs(q1) <= inside && std::abs(q2) <= inside && std::abs(q3) <= inside) return true;
  }
  return false;
}

ManipulabilityMap::Params ThreeLinkParams() {
  ManipulabilityMap::Params params = PlanarMapParams();
  params.x_min_m = -0.4;
  params.x_max_m = 1.2;
  params.ik.task_weights << 1, 1, 0, 0, 0, 1;
  params.random_restarts = 4;
  return params;
}

const Eigen::Vector3d kThreeLinkHome(0.3, 1.2, -1.5);

class PlanarThreeLinkMap : public ::testing::Test {
 protected:
  PlanarThreeLinkMap()
      : chain_(LimitedPlanarChain()),
        map_(ManipulabilityMap(chain_, ThreeLinkParams()).Compute(kThreeLinkHome)) {}
  SerialChain chain_;
  ManipulabilityMap::Map map_;
};

TEST_F(PlanarThreeLinkMap, EveryCellKnownReachableIsReachedAndNoneKnownUnreachable) {
  int known = 0;
  for (const auto& cell : map_.cells) {
    if (KnownReachable(cell.x_m, cell.y_m)) {
      ++known;
      EXPECT_TRUE(cell.reachable) << "hole at (" << cell.x_m << ", " << cell.y_m << ")";
    }
    if (std::abs(WristCosine(cell.x_m, cell.y_m)) > 1.0 + 1e-6) {
      EXPECT_FALSE(cell.reachable) << "(" << cell.x_m << ", " << cell.y_m << ")";
    }
  }
  EXPECT_GT(known, 300);  // the region is not trivially small
}

TEST_F(PlanarThreeLinkMap, EverySolutionReachesItsCellWithinTheJointLimits) {
  const DlsIk::Params ik = ThreeLinkParams().ik;
  for (const auto& cell : map_.cells) {
    if (!cell.reachable) continue;
    ASSERT_EQ(cell.q.size(), 3);
    EXPECT_TRUE(chain_.WithinLimits(cell.q)) << cell.q.transpose();
    const Transform X = chain_.ForwardKinematics(cell.q);
    EXPECT_LE(std::hypot(X.p.x() - cell.x_m, X.p.y() - cell.y_m), ik.position_tolerance_m);
    EXPECT_LE(std::abs(std::atan2(X.R(1, 0), X.R(0, 0))), ik.orientation_tolerance_rad);
    EXPECT_EQ(cell.manipulability,
              chain_.Manipulability(cell.q, {true, true, false, false, false, true}));
  }
}

TEST_F(PlanarThreeLinkMap, TheSameInputGivesTheSameMapBitForBit) {
  const auto again = ManipulabilityMap(chain_, ThreeLinkParams()).Compute(kThreeLinkHome);
  ASSERT_EQ(again.cells.size(), map_.cells.size());
  for (std::size_t i = 0; i < map_.cells.size(); ++i) {
    EXPECT_EQ(again.cells[i].reachable, map_.cells[i].reachable) << i;
    EXPECT_EQ(again.cells[i].manipulability, map_.cells[i].manipulability) << i;
    EXPECT_EQ(again.cells[i].q, map_.cells[i].q) << i;
  }
}

TEST_F(PlanarThreeLinkMap, TheProposalHasAFullMarginAheadOfTheMinimumXOffTheGridEdge) {
  const ManipulabilityMap::ProposalParams params;  // x >= 0.5 m, margin 0.15 m
  const auto best = ManipulabilityMap::ProposePreferredPoint(map_, params);
  ASSERT_TRUE(best.has_value());
  EXPECT_GE(best->cell.x_m, params.x_min_m);
  EXPECT_GT(best->ix, 0);
  EXPECT_LT(best->ix, map_.nx - 1);
  EXPECT_GT(best->iy, 0);
  EXPECT_LT(best->iy, map_.ny - 1);
  // The score is the worst manipulability within the margin, all of it reachable; no qualifying
  // cell scores higher.
  auto score = [&](const ManipulabilityMap::Cell& centre) {
    double worst = kInf;
    for (const auto& cell : map_.cells) {
      if (std::hypot(cell.x_m - centre.x_m, cell.y_m - centre.y_m) > params.margin_radius_m + 1e-9)
        continue;
      if (!cell.reachable) return -1.0;
      worst = std::min(worst, cell.manipulability);
    }
    return worst;
  };
  EXPECT_EQ(best->margin_manipulability, score(best->cell));
  for (int iy = 1; iy < map_.ny - 1; ++iy) {
    for (int ix = 1; ix < map_.nx - 1; ++ix) {
      const auto& cell = map_.at(ix, iy);
      if (!cell.reachable || cell.x_m < params.x_min_m) continue;
      EXPECT_LE(score(cell), best->margin_manipulability * (1 + 1e-9))
          << "(" << cell.x_m << ", " << cell.y_m << ")";
    }
  }
}

// A hand-made 7 x 5 map with step 0.1 m, x in [0, 0.6], y in [-0.2, 0.2], every cell reachable
// with manipulability `w(ix, iy)`.
template <typename F>
ManipulabilityMap::Map SyntheticMap(F w) {
  ManipulabilityMap::Map map;
  map.nx = 7;
  map.ny = 5;
  map.step_m = 0.1;
  for (int iy = 0; iy < map.ny; ++iy) {
    for (int ix = 0; ix < map.nx; ++ix) {
      ManipulabilityMap::Cell cell;
      cell.x_m = 0.1 * ix;
      cell.y_m = -0.2 + 0.1 * iy;
      cell.reachable = true;
      cell.manipulability = w(ix, iy);
      cell.q = Eigen::VectorXd::Zero(1);
      map.cells.push_back(cell);
    }
  }
  return map;
}

ManipulabilityMap::ProposalParams Margin(double radius_m, double x_min_m = 0.0) {
  ManipulabilityMap::ProposalParams params;
  params.x_min_m = x_min_m;
  params.margin_radius_m = radius_m;
  return params;
}

TEST(ManipulabilityMapProposal, ACellOnTheGridEdgeHasNoMarginAndIsNotProposed) {
  // w grows toward +x: the best cell is on the edge ix = 6; with a margin of one step the best
  // cell with all 4 neighbours on the grid is ix = 5, iy = 1..3 (w equal in y: the one at y = 0).
  const auto map = SyntheticMap([](int ix, int) { return 1.0 + ix; });
  const auto best = ManipulabilityMap::ProposePreferredPoint(map, Margin(0.1));
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->ix, 5);
  EXPECT_EQ(best->iy, 2);
  EXPECT_EQ(best->margin_manipulability, 5.0);  // its worst neighbour, ix = 4
}

TEST(ManipulabilityMapProposal, ACellNextToAnUnreachableOneIsNotProposed) {
  // A peak at (3, 2) whose neighbour (4, 2) is unreachable: the peak has no margin.
  auto map = SyntheticMap([](int ix, int iy) { return (ix == 3 && iy == 2) ? 10.0 : 1.0; });
  map.cells[static_cast<std::size_t>(4 + 7 * 2)].reachable = false;
  const auto best = ManipulabilityMap::ProposePreferredPoint(map, Margin(0.1));
  ASSERT_TRUE(best.has_value());
  EXPECT_FALSE(best->ix == 3 && best->iy == 2);
  EXPECT_EQ(best->margin_manipulability, 1.0);
}

TEST(ManipulabilityMapProposal, TheWorstNeighbourDecidesNotTheCellItself) {
  // A sharp peak at (2, 2) with low neighbours against a broad plateau around (4, 2).
  const auto map = SyntheticMap([](int ix, int iy) {
    if (ix == 2 && iy == 2) return 10.0;
    if (ix == 1 || ix == 3) return 0.5;
    return 2.0;
  });
  const auto best = ManipulabilityMap::ProposePreferredPoint(map, Margin(0.1));
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->ix, 5);  // the plateau ix >= 4 whose neighbours are all 2 (ix = 4 touches ix = 3)
  EXPECT_EQ(best->iy, 2);  // equal scores in y: the one on the axis
  EXPECT_EQ(best->margin_manipulability, 2.0);
}

TEST(ManipulabilityMapProposal, CellsBehindTheMinimumXAreNotProposed) {
  const auto map = SyntheticMap([](int ix, int) { return 10.0 - ix; });
  const auto best = ManipulabilityMap::ProposePreferredPoint(map, Margin(0.1, 0.35));
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->ix, 4);
  EXPECT_FALSE(ManipulabilityMap::ProposePreferredPoint(map, Margin(0.1, 0.55)).has_value());
}

TEST(ManipulabilityMapProposal, MirrorImagesTieAndTheCellNearerTheAxisWins) {
  // Symmetric in y with equal peaks at y = ±0.1; the on-axis-only proposal takes y = 0.
  const auto map = SyntheticMap([](int, int iy) { return (iy == 1 || iy == 3) ? 3.0 : 1.0; });
  const auto best = ManipulabilityMap::ProposePreferredPoint(map, Margin(0.0));
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->iy, 1);  // the first of the two mirror images in index order
  EXPECT_EQ(best->ix, 0);
  ManipulabilityMap::ProposalParams on_axis = Margin(0.0);
  on_axis.on_axis_only = true;
  const auto axis = ManipulabilityMap::ProposePreferredPoint(map, on_axis);
  ASSERT_TRUE(axis.has_value());
  EXPECT_EQ(axis->iy, 2);
}

TEST(ManipulabilityMap, ValidateNamesTheOffendingField) {
  ManipulabilityMap::Params params = PlanarMapParams();
  params.step_m = 0.0;
  EXPECT_THAT([&] { params.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("step_m must be finite and > 0")));
  params = PlanarMapParams();
  params.random_restarts = -1;
  EXPECT_THAT([&] { params.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("random_restarts must be >= 0, got -1")));
  params = PlanarMapParams();
  params.x_min_m = 2.0;
  EXPECT_THAT(
      [&] {
        ManipulabilityMap m(PlanarChain({kL1, kL2}), params);
      },
      ThrowsMessage<InputError>(HasSubstr("x_min_m must be <= x_max_m")));
  ManipulabilityMap::ProposalParams proposal;
  proposal.margin_radius_m = -0.1;
  EXPECT_THAT([&] { proposal.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("margin_radius_m must be finite and >= 0")));
}

}  // namespace
}  // namespace clever::control
