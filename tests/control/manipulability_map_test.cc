#include "clever/control/manipulability_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/error.h"
#include "test_chains.h"

namespace clever::control {
namespace {

using ::testing::HasSubstr;
using testing::PlanarChain;
using ::testing::ThrowsMessage;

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

TEST_F(PlanarTwoLinkMap, ThePreferredPointLiesAtTheReachOfTheRightAngledElbow) {
  const double r_star = std::sqrt(kL1 * kL1 + kL2 * kL2);
  double best_on_grid = 0.0;
  for (const auto& cell : map_.cells) {
    best_on_grid = std::max(best_on_grid, AnalyticManipulability(std::hypot(cell.x_m, cell.y_m)));
  }
  const auto best = ManipulabilityMap::ProposePreferredPoint(map_);
  ASSERT_TRUE(best.has_value());
  EXPECT_NEAR(std::hypot(best->x_m, best->y_m), r_star, 0.05);  // within one grid step
  EXPECT_NEAR(best->manipulability, best_on_grid, 1e-4);
  EXPECT_NEAR(best->manipulability, kL1 * kL2, 1e-2);
}

TEST_F(PlanarTwoLinkMap, ThePreferredPointCanBeKeptAheadOfTheWheelAxis) {
  const auto best = ManipulabilityMap::ProposePreferredPoint(map_, 0.5);
  ASSERT_TRUE(best.has_value());
  EXPECT_GE(best->x_m, 0.5);
  EXPECT_NEAR(std::hypot(best->x_m, best->y_m), std::sqrt(0.41), 0.05);
  EXPECT_FALSE(ManipulabilityMap::ProposePreferredPoint(map_, 2.0).has_value());
}

TEST(ManipulabilityMap, ValidateNamesTheOffendingField) {
  ManipulabilityMap::Params params = PlanarMapParams();
  params.step_m = 0.0;
  EXPECT_THAT([&] { params.Validate(); },
              ThrowsMessage<InputError>(HasSubstr("step_m must be finite and > 0")));
  params = PlanarMapParams();
  params.x_min_m = 2.0;
  EXPECT_THAT(
      [&] {
        ManipulabilityMap m(PlanarChain({kL1, kL2}), params);
      },
      ThrowsMessage<InputError>(HasSubstr("x_min_m must be <= x_max_m")));
}

}  // namespace
}  // namespace clever::control
