#include "clever/safety/safety_envelope.h"

#include <gtest/gtest.h>

#include <cmath>

namespace clever::safety {
namespace {

TEST(SafetyEnvelope, WithinEveryLimitNothingIsViolatedAndThePeaksAreKept) {
  SafetyEnvelope e;
  SafetyEnvelope::Sample s;
  s.tcp_speed_mps = 0.3;
  s.platform_rate_radps = -0.4;
  s.operator_force_N = 60.0;
  EXPECT_FALSE(e.Check(s));
  s.tcp_speed_mps = 0.1;
  EXPECT_FALSE(e.Check(s));
  EXPECT_DOUBLE_EQ(e.peaks().tcp_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(e.peaks().platform_rate_radps, 0.4);
  EXPECT_FALSE(e.violated());
}

TEST(SafetyEnvelope, AViolationNamesTheQuantityTheValueTheLimitAndTheTime) {
  SafetyEnvelope::Params p;
  p.max_operator_force_N = 140.0;
  SafetyEnvelope e(p);
  SafetyEnvelope::Sample s;
  s.t_s = 2.5;
  s.operator_force_N = 150.0;
  EXPECT_TRUE(e.Check(s));
  EXPECT_DOUBLE_EQ(e.violation().t_s, 2.5);
  EXPECT_NE(e.violation().what.find("operator force 150 N above its limit 140 N at t = 2.5 s"),
            std::string::npos)
      << e.violation().what;
  s.t_s = 2.6;
  EXPECT_FALSE(e.Check(s));  // reported once
  EXPECT_DOUBLE_EQ(e.violation().t_s, 2.5);
}

TEST(SafetyEnvelope, ATorqueDemandAboveRatedIsAViolationOnlyWhenItLastsNamingTheJoint) {
  SafetyEnvelope e;  // 0.5 s
  SafetyEnvelope::Sample s;
  s.joint = 6;
  s.joint_torque_ratio = 3.0;
  for (int k = 0; k <= 400; ++k) {  // a transient of 0.4 s, then below rated
    s.t_s = k * 0.001;
    ASSERT_FALSE(e.Check(s)) << k;
  }
  s.joint_torque_ratio = 0.9;
  EXPECT_FALSE(e.Check(s));
  s.joint_torque_ratio = 1.2;
  bool violated = false;
  int k = 500;
  for (; k <= 1100 && !violated; ++k) {
    s.t_s = k * 0.001;
    violated = e.Check(s);
  }
  ASSERT_TRUE(violated);
  EXPECT_NEAR(e.violation().t_s, 1.001, 1e-9);
  EXPECT_NE(e.violation().what.find("joint 6"), std::string::npos) << e.violation().what;
  EXPECT_NEAR(e.peaks().torque_saturation_s, 0.501, 1e-9);
}

TEST(SafetyEnvelope, ANonFiniteValueIsAViolation) {
  SafetyEnvelope e;
  SafetyEnvelope::Sample s;
  s.tcp_speed_mps = std::nan("");
  EXPECT_TRUE(e.Check(s));
}

TEST(SafetyEnvelope, SwitchedOffItOnlyRecords) {
  SafetyEnvelope::Params p;
  p.enabled = false;
  SafetyEnvelope e(p);
  SafetyEnvelope::Sample s;
  s.tcp_speed_mps = 100.0;
  EXPECT_FALSE(e.Check(s));
  EXPECT_DOUBLE_EQ(e.peaks().tcp_speed_mps, 100.0);
}

}  // namespace
}  // namespace clever::safety
