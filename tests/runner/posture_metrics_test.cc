// The pure parts of the arm-posture metrics: tool height deviation, joint-limit margin, elbow
// singularity crossings.
#include "clever/runner/posture_metrics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace clever::runner {
namespace {

TEST(MaxDeviationFromFirst, IsTheLargestDistanceFromTheFirstSampleEitherWay) {
  MaxDeviationFromFirst d;
  EXPECT_FALSE(d.started());
  EXPECT_EQ(d.value(), 0.0);
  d.Add(0.95);  // the reference
  EXPECT_TRUE(d.started());
  EXPECT_EQ(d.value(), 0.0);
  d.Add(0.96);
  d.Add(0.93);  // 0.02 below beats 0.01 above
  d.Add(0.95);
  EXPECT_NEAR(d.value(), 0.02, 1e-12);
}

TEST(SignChangeCounter, CountsEachPassThroughZero) {
  SignChangeCounter c;
  for (double q : {1.65, 1.0, 0.2, -0.1, -1.67}) c.Add(q);  // the elbow flip of issue 13
  EXPECT_EQ(c.count(), 1);
  for (double q : {-0.01, 0.01, -0.01}) c.Add(q);  // chatter about the straight arm: two more
  EXPECT_EQ(c.count(), 3);
}

TEST(SignChangeCounter, AnExactZeroKeepsTheSignBeforeIt) {
  SignChangeCounter touch;
  for (double q : {0.0, 0.5, 0.0, 0.0, 0.5}) touch.Add(q);  // a leading 0 has no sign yet
  EXPECT_EQ(touch.count(), 0);
  SignChangeCounter through;
  for (double q : {0.5, 0.0, -0.5}) through.Add(q);
  EXPECT_EQ(through.count(), 1);
}

TEST(MinLimitMargin, IsTheNearestJointsDistanceFromItsNearestLimit) {
  const Eigen::Vector3d q_min(-2.0, -2.4, -2.9), q_max(2.0, 2.4, 2.9);
  // Joint 0 is 0.01 rad from its upper limit (the pinned shoulder of issue 13).
  EXPECT_NEAR(MinLimitMargin_rad(Eigen::Vector3d(1.99, 0.0, -1.0), q_min, q_max), 0.01, 1e-12);
  EXPECT_NEAR(MinLimitMargin_rad(Eigen::Vector3d(0.0, -2.5, 0.0), q_min, q_max), -0.1, 1e-12)
      << "beyond a limit the margin is negative";
  EXPECT_THROW(MinLimitMargin_rad(Eigen::Vector2d(0, 0), q_min, q_max), std::invalid_argument);
}

}  // namespace
}  // namespace clever::runner
