#include "clever/operator/virtual_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clever/core/error.h"
#include "operator_test_util.h"

namespace clever::op {
namespace {
using testing::AtRest;
using testing::MakeWrench;
using testing::Rz;

Segment Constant(double start_s, double duration_s, const Wrench& w, Frame frame = Frame::kWorld) {
  Segment s;
  s.start_s = start_s;
  s.duration_s = duration_s;
  s.frame = frame;
  s.shape = ConstantShape{w};
  return s;
}

VirtualOperator::Params WithSegments(std::vector<Segment> segments, double dt_s) {
  VirtualOperator::Params p;
  p.dt_s = dt_s;
  p.timeline.segments = std::move(segments);
  return p;
}

// Runs ticks 0..n-1 at rest and returns the force x (or the component picked) at each tick.
std::vector<Wrench> RunAtRest(VirtualOperator& op, int n) {
  std::vector<Wrench> out;
  for (int k = 0; k < n; ++k) out.push_back(op.Step(k, AtRest()));
  return out;
}

TEST(VirtualOperator, AppliesAConstantOnItsHalfOpenTickRange) {
  // start 0.1 s, 0.2 s long, dt 0.01 s: ticks [10, 30).
  VirtualOperator op(WithSegments({Constant(0.1, 0.2, MakeWrench(1, 2, 3, 4, 5, 6))}, 0.01), 1);
  EXPECT_EQ(op.start_tick(0), 10);
  EXPECT_EQ(op.end_tick(0), 30);
  EXPECT_EQ(op.end_tick(), 30);
  const std::vector<Wrench> w = RunAtRest(op, 31);
  EXPECT_EQ(w[9].force_N, Eigen::Vector3d::Zero());
  EXPECT_EQ(w[10].force_N, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(w[29].torque_Nm, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(w[30].force_N, Eigen::Vector3d::Zero());
  EXPECT_FALSE(op.active());
}

TEST(VirtualOperator, RoundsStartAndEndToTheNearestTick) {
  // dt 0.01: start 0.0149 -> tick 1, end 0.0149 + 0.0202 = 0.0351 -> tick 4 (exclusive).
  VirtualOperator op(WithSegments({Constant(0.0149, 0.0202, MakeWrench(1, 0, 0))}, 0.01), 1);
  EXPECT_EQ(op.start_tick(0), 1);
  EXPECT_EQ(op.end_tick(0), 4);
}

TEST(VirtualOperator, BackToBackSegmentsNeverDoubleUpOnTheSharedTick) {
  VirtualOperator op(
      WithSegments(
          {Constant(0.0, 0.3, MakeWrench(1, 0, 0)), Constant(0.3, 0.3, MakeWrench(1, 0, 0))}, 0.01),
      1);
  for (const Wrench& w : RunAtRest(op, 60)) EXPECT_EQ(w.force_N.x(), 1.0);
}

TEST(VirtualOperator, RampsLinearlyFromItsStartValueTowardItsEndValue) {
  // Ticks [0, 100): w(j) = from + (to - from) j / 100; at j = 25: fx = 2 + (10 - 2) 0.25 = 4, mz =
  // -0.25.
  Segment s;
  s.duration_s = 1.0;
  s.shape = RampShape{MakeWrench(2, 0, 0), MakeWrench(10, 0, 0, 0, 0, -1)};
  VirtualOperator op(WithSegments({s}, 0.01), 1);
  const std::vector<Wrench> w = RunAtRest(op, 100);
  EXPECT_DOUBLE_EQ(w[0].force_N.x(), 2.0);
  EXPECT_NEAR(w[25].force_N.x(), 4.0, 1e-12);
  EXPECT_NEAR(w[25].torque_Nm.z(), -0.25, 1e-12);
  EXPECT_NEAR(w[99].force_N.x(), 2.0 + 8.0 * 0.99, 1e-12);
}

TEST(VirtualOperator, SineFollowsOffsetPlusAmplitudeTimesSineOfLocalTime) {
  // Starts at 0.5 s (tick 500, dt 1 ms); at tick 600 the local time is 0.1 s:
  // fy = 1 + 2 sin(2 pi 2 0.1 + pi/6) = 1 + 2 sin(0.4 pi + pi/6); mz uses amplitude -0.5
  // (antiphase).
  Segment s;
  s.start_s = 0.5;
  s.duration_s = 2.0;
  SineShape sine;
  sine.offset = MakeWrench(0, 1, 0);
  sine.amplitude = MakeWrench(0, 2, 0, 0, 0, -0.5);
  sine.frequency_hz = 2.0;
  sine.phase_rad = kPi / 6;
  s.shape = sine;
  VirtualOperator op(WithSegments({s}, 0.001), 1);
  const std::vector<Wrench> w = RunAtRest(op, 601);
  const double sn = std::sin(0.4 * kPi + kPi / 6);
  EXPECT_NEAR(w[600].force_N.y(), 1.0 + 2.0 * sn, 1e-12);
  EXPECT_NEAR(w[600].torque_Nm.z(), -0.5 * sn, 1e-12);
  EXPECT_NEAR(w[500].force_N.y(), 1.0 + 2.0 * std::sin(kPi / 6),
              1e-12);  // local t = 0: offset + 2 * 0.5
}

TEST(VirtualOperator, ZigzagHoldsEachSymbolBetweenSmoothRisesAndFallsAndPauses) {
  // dt 0.01: rise 10 ticks, hold 30, fall 10, pause 10: period 60 ticks; symbols +10 N and -10 N
  // along y, two repetitions: pattern 240 ticks; the segment lasts 3 s = 300 ticks.
  Segment s;
  s.duration_s = 3.0;
  ZigzagShape z;
  z.symbols = {MakeWrench(0, 10, 0), MakeWrench(0, -10, 0)};
  z.rise_s = 0.1;
  z.symbol_duration_s = 0.3;
  z.pause_s = 0.1;
  z.repetitions = 2;
  s.shape = z;
  VirtualOperator op(WithSegments({s}, 0.01), 1);
  const std::vector<Wrench> w = RunAtRest(op, 300);
  const auto fy = [&](int k) { return w[static_cast<std::size_t>(k)].force_N.y(); };
  EXPECT_NEAR(fy(0), 0.0, 1e-12);    // rise starts at 0
  EXPECT_NEAR(fy(5), 5.0, 1e-12);    // half-way: 10 * 0.5 (1 - cos(pi/2))
  EXPECT_NEAR(fy(10), 10.0, 1e-12);  // hold: ticks 10..39
  EXPECT_NEAR(fy(39), 10.0, 1e-12);
  EXPECT_NEAR(fy(40), 10.0, 1e-12);  // fall starts at full value
  EXPECT_NEAR(fy(45), 5.0, 1e-12);   // 10 * 0.5 (1 + cos(pi/2))
  EXPECT_NEAR(fy(50), 0.0, 1e-12);   // pause: ticks 50..59
  EXPECT_NEAR(fy(65), -5.0, 1e-12);  // second symbol
  EXPECT_NEAR(fy(70), -10.0, 1e-12);
  EXPECT_NEAR(fy(130), 10.0, 1e-12);  // second repetition: 120 + 10
  EXPECT_NEAR(fy(190), -10.0, 1e-12);
  EXPECT_NEAR(fy(240), 0.0, 1e-12);  // after the pattern: zero, segment still active
  EXPECT_TRUE(op.active());
}

TEST(VirtualOperator, OverlappingSegmentsAdd) {
  // [0, 20) and [10, 30) at dt 0.01: ticks 10..19 carry both.
  VirtualOperator op(WithSegments({Constant(0.0, 0.2, MakeWrench(1, 0, 0, 0, 0, 0.5)),
                                   Constant(0.1, 0.2, MakeWrench(2, -1, 0, 0, 0, 0.25))},
                                  0.01),
                     1);
  const std::vector<Wrench> w = RunAtRest(op, 15);
  EXPECT_EQ(w[14].force_N, Eigen::Vector3d(3, -1, 0));
  EXPECT_EQ(w[14].torque_Nm, Eigen::Vector3d(0, 0, 0.75));
  EXPECT_EQ(op.active_segments(), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(w[9].force_N, Eigen::Vector3d(1, 0, 0));
}

TEST(VirtualOperator, ToolFrameWrenchFollowsTheTcpOrientation) {
  VirtualOperator op(
      WithSegments({Constant(0.0, 1.0, MakeWrench(1, 0, 0, 0, 0.5, 0), Frame::kTool)}, 0.01), 1);
  Observation obs;
  obs.X_W_tcp.R = Rz(kPi / 2);   // tool x is W y, tool y is W -x
  obs.platform_W.phi_rad = 1.0;  // must not matter
  const Wrench w = op.Step(0, obs);
  EXPECT_TRUE(w.force_N.isApprox(Eigen::Vector3d(0, 1, 0), 1e-12)) << w.force_N.transpose();
  EXPECT_TRUE(w.torque_Nm.isApprox(Eigen::Vector3d(-0.5, 0, 0), 1e-12)) << w.torque_Nm.transpose();
  // Tool pointing down (rotated pi about W x): a push along tool z is a push along W -z.
  VirtualOperator down(WithSegments({Constant(0.0, 1.0, MakeWrench(0, 0, 2), Frame::kTool)}, 0.01),
                       1);
  obs.X_W_tcp.R = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(down.Step(0, obs).force_N.isApprox(Eigen::Vector3d(0, 0, -2), 1e-12));
}

TEST(VirtualOperator, PlatformFrameWrenchFollowsThePlatformYawOnly) {
  VirtualOperator op(
      WithSegments({Constant(0.0, 1.0, MakeWrench(1, 0, 0, 0, 0, 0.3), Frame::kPlatform)}, 0.01),
      1);
  Observation obs;
  obs.platform_W = Pose2{2.0, 3.0, kPi / 2};  // P x is W y; the position does not rotate anything
  obs.X_W_tcp.R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix();  // must not matter
  const Wrench w = op.Step(0, obs);
  EXPECT_TRUE(w.force_N.isApprox(Eigen::Vector3d(0, 1, 0), 1e-12)) << w.force_N.transpose();
  EXPECT_NEAR(w.torque_Nm.z(), 0.3, 1e-12);
  // Expressed back in P it is the scripted wrench.
  EXPECT_TRUE(op.last_wrench_P().force_N.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
}

TEST(VirtualOperator, ReportsTheLastWrenchInThePlatformFrame) {
  // A world +x push seen from a platform yawed by +90 degrees points along P -y; the z moment is
  // unchanged.
  VirtualOperator op(WithSegments({Constant(0.0, 1.0, MakeWrench(1, 0, 0, 0, 0, 2))}, 0.01), 1);
  Observation obs;
  obs.platform_W.phi_rad = kPi / 2;
  op.Step(0, obs);
  EXPECT_TRUE(op.last_wrench_W().force_N.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_NEAR(op.last_wrench_P().force_N.x(), 0.0, 1e-12);
  EXPECT_NEAR(op.last_wrench_P().force_N.y(), -1.0, 1e-12);
  EXPECT_NEAR(op.last_wrench_P().torque_Nm.z(), 2.0, 1e-12);
}

TEST(VirtualOperator, ThrowsWhenATickIsSkipped) {
  VirtualOperator op(WithSegments({Constant(0.0, 1.0, MakeWrench(1, 0, 0))}, 0.01), 1);
  op.Step(5, AtRest());  // the first tick may be any
  op.Step(6, AtRest());
  EXPECT_THROW(op.Step(8, AtRest()), RunError);
}

TEST(VirtualOperator, AnEmptyTimelineIsAnIdleOperator) {
  VirtualOperator op(VirtualOperator::Params{}, 1);
  EXPECT_EQ(op.Step(0, AtRest()).force_N, Eigen::Vector3d::Zero());
  EXPECT_FALSE(op.lead_done());
  EXPECT_EQ(op.end_tick(), 0);
}

}  // namespace
}  // namespace clever::op
