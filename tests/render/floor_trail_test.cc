#include "clever/render/floor_trail.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace clever::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

double DistanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line) {
  double best = (p - line.front()).norm();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector3d ab = line[i] - line[i - 1];
    const double s = std::clamp((p - line[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (line[i - 1] + s * ab)).norm());
  }
  return best;
}

TEST(FloorTrail, AStraightDriveKeepsOnlyItsEnds) {
  FloorTrail trail;
  for (int i = 0; i <= 500; ++i) trail.Append(Eigen::Vector3d(0.01 * i, 0.5, 0.0));
  ASSERT_EQ(trail.points_W().size(), 2u);
  EXPECT_NEAR(trail.points_W().front().x(), 0.0, 1e-12);
  EXPECT_NEAR(trail.points_W().back().x(), 5.0, 1e-12);
}

TEST(FloorTrail, PointsCloserThanTheMinimumSpacingAreSkipped) {
  FloorTrail trail;
  trail.Append(Eigen::Vector3d(0, 0, 0));
  trail.Append(Eigen::Vector3d(0.005, 0, 0));
  EXPECT_EQ(trail.points_W().size(), 1u);
}

TEST(FloorTrail, ACircleIsKeptWithinToleranceWithFarFewerPointsThanAppended) {
  FloorTrail trail;
  std::vector<Eigen::Vector3d> raw;
  const double r = 0.5;
  for (int i = 0; i <= 2000; ++i) {  // two turns, about 3 mm apart
    const double a = 4.0 * kPi * i / 2000.0;
    raw.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    trail.Append(raw.back());
  }
  const auto& kept = trail.points_W();
  EXPECT_LT(kept.size(), raw.size() / 10);
  EXPECT_GT(kept.size(), 20u) << "a curve needs corners";
  double worst = 0.0;
  for (std::size_t i = 0; i < raw.size(); i += 7) {
    if ((raw[i] - raw.back()).norm() < trail.params().min_spacing_m) continue;
    worst = std::max(worst, DistanceToPolyline(raw[i], kept));
  }
  EXPECT_LE(worst, trail.params().tolerance_m + 1e-12);
  EXPECT_NEAR((kept.back() - raw.back()).norm(), 0.0, trail.params().min_spacing_m);
}

TEST(FloorTrail, ALongWigglyTrailIsThinnedButKeepsItsEnds) {
  FloorTrail::Params p;
  p.max_points = 100;
  FloorTrail trail(p);
  for (int i = 0; i < 5000; ++i) {
    trail.Append(Eigen::Vector3d(0.02 * i, (i % 2 == 0) ? 0.0 : 0.05, 0.0));
  }
  EXPECT_LE(trail.points_W().size(), p.max_points);
  EXPECT_GT(trail.points_W().size(), p.max_points / 2);
  EXPECT_NEAR(trail.points_W().front().x(), 0.0, 1e-12);
  EXPECT_NEAR(trail.points_W().back().x(), 0.02 * 4999, 1e-9);
}

}  // namespace
}  // namespace clever::render
