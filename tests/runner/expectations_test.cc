#include "clever/runner/expectations.h"

#include <gtest/gtest.h>

namespace clever::runner {
namespace {

scenario::Expectation Expect(const std::string& metric, scenario::CompareOp op, double value,
                             double tolerance = 0.0) {
  scenario::Expectation e;
  e.metric = metric;
  e.op = op;
  e.value = value;
  e.tolerance = tolerance;
  return e;
}

TEST(EvaluateExpectations, EachComparisonHoldsExactlyOnItsSideOfTheBound) {
  using scenario::CompareOp;
  const std::map<std::string, double> m = {{"x", 1.0}};
  const auto r = EvaluateExpectations(
      {Expect("x", CompareOp::kLess, 1.0), Expect("x", CompareOp::kLessEqual, 1.0),
       Expect("x", CompareOp::kGreater, 1.0), Expect("x", CompareOp::kGreaterEqual, 1.0),
       Expect("x", CompareOp::kLess, 1.5), Expect("x", CompareOp::kGreater, 0.5)},
      m);
  ASSERT_EQ(r.size(), 6u);
  EXPECT_FALSE(r[0].passed);  // 1 < 1
  EXPECT_TRUE(r[1].passed);   // 1 <= 1
  EXPECT_FALSE(r[2].passed);  // 1 > 1
  EXPECT_TRUE(r[3].passed);   // 1 >= 1
  EXPECT_TRUE(r[4].passed);
  EXPECT_TRUE(r[5].passed);
  for (const auto& e : r) {
    EXPECT_TRUE(e.found);
    EXPECT_EQ(e.value, 1.0);
  }
}

TEST(EvaluateExpectations, NearPassesWithinTheToleranceInclusive) {
  using scenario::CompareOp;
  const std::map<std::string, double> m = {{"x", 2.0}};
  const auto r = EvaluateExpectations(
      {Expect("x", CompareOp::kNear, 2.5, 0.5), Expect("x", CompareOp::kNear, 2.5, 0.49)}, m);
  EXPECT_TRUE(r[0].passed);
  EXPECT_FALSE(r[1].passed);
}

TEST(EvaluateExpectations, AMissingMetricFailsAndIsMarkedNotFound) {
  const auto r =
      EvaluateExpectations({Expect("nope", scenario::CompareOp::kGreaterEqual, 0.0)}, {{"x", 1.0}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].found);
  EXPECT_FALSE(r[0].passed);
}

TEST(EvaluateExpectations, ANanMetricFailsEveryComparison) {
  using scenario::CompareOp;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto r = EvaluateExpectations(
      {Expect("x", CompareOp::kLess, 1.0), Expect("x", CompareOp::kGreaterEqual, 0.0),
       Expect("x", CompareOp::kNear, 0.0, 1e9)},
      {{"x", nan}});
  for (const auto& e : r) EXPECT_FALSE(e.passed) << e.expectation.metric;
}

}  // namespace
}  // namespace clever::runner
