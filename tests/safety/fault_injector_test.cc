#include "clever/safety/fault_injector.h"

#include <gtest/gtest.h>

#include "clever/core/error.h"

namespace clever::safety {
namespace {

FaultInjector Injector(std::vector<Fault> faults) {
  FaultInjector::Params p;
  p.faults = std::move(faults);
  return FaultInjector(p, Rng(1, "fault_noise"));
}

Fault Make(FaultKind kind, double start_s, double duration_s) {
  Fault f;
  f.kind = kind;
  f.start_s = start_s;
  f.duration_s = duration_s;
  return f;
}

TEST(FaultInjector, ADriftGrowsAtItsRateOverItsWindowAndTheBiasItBuiltStays) {
  Fault f = Make(FaultKind::kFtDrift, 1.0, 2.0);
  f.force_N = Eigen::Vector3d(0.0, 0.0, 3.0);
  f.torque_Nm = Eigen::Vector3d(0.5, 0.0, 0.0);
  FaultInjector inj = Injector({f});
  const Wrench ideal;
  EXPECT_DOUBLE_EQ(inj.BeforeFtSensor(0.5, ideal).force_N.z(), 0.0);
  EXPECT_DOUBLE_EQ(inj.BeforeFtSensor(2.0, ideal).force_N.z(), 3.0);
  EXPECT_DOUBLE_EQ(inj.BeforeFtSensor(2.0, ideal).torque_Nm.x(), 0.5);
  EXPECT_DOUBLE_EQ(inj.BeforeFtSensor(10.0, ideal).force_N.z(), 6.0);
}

TEST(FaultInjector, AnOverloadAddsItsWrenchOnlyWhileItActs) {
  Fault f = Make(FaultKind::kFtOverload, 1.0, 0.5);
  f.force_N = Eigen::Vector3d(900.0, 0.0, 0.0);
  FaultInjector inj = Injector({f});
  Wrench ideal;
  ideal.force_N = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(inj.BeforeFtSensor(0.99, ideal).force_N, ideal.force_N);
  EXPECT_DOUBLE_EQ(inj.BeforeFtSensor(1.2, ideal).force_N.x(), 901.0);
  EXPECT_EQ(inj.BeforeFtSensor(1.5, ideal).force_N, ideal.force_N);
}

TEST(FaultInjector, ANoiseBurstHasTheStandardDeviationAskedAndIsSeeded) {
  Fault f = Make(FaultKind::kFtNoiseBurst, 0.0, 100.0);
  f.noise_force_N = 8.0;
  FaultInjector a = Injector({f});
  FaultInjector b = Injector({f});
  double sum_sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Wrench wa = a.BeforeFtSensor(1.0, Wrench{});
    const Wrench wb = b.BeforeFtSensor(1.0, Wrench{});
    ASSERT_EQ(wa.force_N, wb.force_N);  // the same seed gives the same numbers
    sum_sq += wa.force_N.squaredNorm();
    EXPECT_TRUE(wa.torque_Nm.isZero(0.0));
  }
  EXPECT_NEAR(std::sqrt(sum_sq / (3.0 * n)), 8.0, 0.1);
}

TEST(FaultInjector, ASlippingWheelCountsItsFractionMoreThanItsTravelWhileTheFaultActs) {
  Fault f = Make(FaultKind::kOdometrySlip, 1.0, 1.0);
  f.slip_fraction = 0.5;
  f.wheel = 1;
  FaultInjector inj = Injector({f});
  EXPECT_EQ(inj.ApplyEncoders(0.0, {0.0, 0.0}), (std::array<double, 2>{0.0, 0.0}));
  EXPECT_EQ(inj.ApplyEncoders(0.5, {1.0, 1.0}), (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(inj.ApplyEncoders(1.5, {2.0, 2.0}), (std::array<double, 2>{2.0, 2.5}));
  // After the fault the increments are true again; the error it made stays.
  EXPECT_EQ(inj.ApplyEncoders(2.5, {3.0, 3.0}), (std::array<double, 2>{3.0, 3.5}));
}

TEST(FaultInjector, BridgeGoalsAreDroppedOrDelayedOnlyInTheirWindows) {
  Fault late = Make(FaultKind::kBridgeLate, 1.0, 1.0);
  late.delay_s = 0.1;
  const Fault missed = Make(FaultKind::kBridgeMissed, 3.0, 0.5);
  FaultInjector inj = Injector({late, missed});
  EXPECT_FALSE(inj.BridgeDelivery(0.5).dropped);
  EXPECT_DOUBLE_EQ(inj.BridgeDelivery(0.5).delay_s, 0.0);
  EXPECT_DOUBLE_EQ(inj.BridgeDelivery(1.25).delay_s, 0.1);
  EXPECT_TRUE(inj.BridgeDelivery(3.25).dropped);
  EXPECT_FALSE(inj.BridgeDelivery(3.5).dropped);
}

TEST(FaultInjector, StaleReadingsAStuckJointAndASlippingGripAreReportedInTheirWindows) {
  Fault stuck = Make(FaultKind::kJointStuck, 1.0, 1.0);
  stuck.joint = 4;
  FaultInjector inj = Injector(
      {Make(FaultKind::kFtStale, 0.5, 0.1), stuck, Make(FaultKind::kGripperSlip, 2.0, 1.0)});
  EXPECT_FALSE(inj.FtStale(0.49));
  EXPECT_TRUE(inj.FtStale(0.55));
  EXPECT_EQ(inj.StuckJoint(0.9), -1);
  EXPECT_EQ(inj.StuckJoint(1.5), 3);
  EXPECT_FALSE(inj.GripperSlipping(1.99));
  EXPECT_TRUE(inj.GripperSlipping(2.5));
  EXPECT_EQ(inj.ActiveNames(2.5), "gripper_slip");
  EXPECT_EQ(inj.ActiveNames(0.0), "");
}

TEST(FaultInjector, AFaultOutsideItsBoundsIsRefusedNamingIt) {
  Fault f = Make(FaultKind::kJointStuck, 1.0, 1.0);
  f.joint = 8;
  try {
    Injector({Make(FaultKind::kFtStale, 0.0, 1.0), f});
    FAIL() << "accepted joint 8";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "faults[1]");
    EXPECT_NE(std::string(e.what()).find("joint"), std::string::npos);
  }
  EXPECT_THROW(Injector({Make(FaultKind::kFtDrift, -1.0, 1.0)}), InputError);
  EXPECT_THROW(Injector({Make(FaultKind::kFtDrift, 0.0, 0.0)}), InputError);
}

}  // namespace
}  // namespace clever::safety
