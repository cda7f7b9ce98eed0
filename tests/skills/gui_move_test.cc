// A crude move of the GUI: goals on the straight line in joint space, one per control period,
// reached after the requested duration unless a joint's speed limit needs more periods.
#include "clever/skills/gui_move.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clever/core/error.h"

namespace clever::skills {
namespace {

using V7 = GuiMove::Vector7;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(GuiMove, ASlowMoveTakesItsDurationOnAStraightLineInJointSpace) {
  const V7 q0 = V7::Zero();
  V7 q1 = V7::Zero();
  q1[1] = 0.5;
  q1[3] = -0.25;
  // 3 s at 4 Hz: 12 periods; the fastest joint moves 0.5 rad in 3 s = 0.167 rad/s, below 1 rad/s.
  const GuiMove m(q0, q1, 3.0, 1.0, 0.25);
  EXPECT_EQ(m.periods(), 12);
  EXPECT_DOUBLE_EQ(m.duration_s(), 3.0);
  EXPECT_EQ(m.GoalAt(0), q0);
  EXPECT_EQ(m.GoalAt(12), q1);
  EXPECT_EQ(m.GoalAt(40), q1);
  const V7 half = m.GoalAt(6);
  EXPECT_NEAR(half[1], 0.25, 1e-15);
  EXPECT_NEAR(half[3], -0.125, 1e-15);
}

TEST(GuiMove, AFastMoveIsStretchedToTheJointSpeedLimit) {
  const V7 q0 = V7::Zero();
  V7 q1 = V7::Zero();
  q1[0] = 1.2;  // 1.2 rad in 0.5 s would be 2.4 rad/s; at 0.4 rad/s it needs 3 s = 12 periods
  const GuiMove m(q0, q1, 0.5, 0.4, 0.25);
  EXPECT_EQ(m.periods(), 12);
  for (int k = 1; k <= m.periods(); ++k) {
    const double step = (m.GoalAt(k) - m.GoalAt(k - 1)).cwiseAbs().maxCoeff();
    EXPECT_LE(step, 0.4 * 0.25 + 1e-12) << k;
  }
}

TEST(GuiMove, NonPositiveSettingsAreErrorsQuotingThem) {
  EXPECT_THAT([] { GuiMove(V7::Zero(), V7::Ones(), 0.0, 1.0, 0.25); },
              ThrowsMessage<InputError>(HasSubstr("duration 0 s")));
  EXPECT_THAT([] { GuiMove(V7::Zero(), V7::Ones(), 1.0, -1.0, 0.25); },
              ThrowsMessage<InputError>(HasSubstr("speed limit -1 rad/s")));
}

}  // namespace
}  // namespace clever::skills
