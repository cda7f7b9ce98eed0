// Equations 4-8, as the paper writes them (the platform's motion over the last period) or
// predictive (also the coming period's, from the command just given): in the shunting run, where
// the platform drives and turns under the tool, the arm holds the tool closer to its goal in W when
// it anticipates the platform's motion, since it otherwise lags it by one period.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_util.h"

namespace {

using ::clever::test::kSourceDir;
using ::clever::test::ReadColumns;
using ::clever::test::RunClever;

class Compensation : public ::clever::test::TempDirTest {
 protected:
  Compensation() : TempDirTest("clever_compensation_") {}

  // RMS over the control ticks of the horizontal distance between the TCP and its goal, in W.
  double RmsToolGoalError_m(const std::string& mode) {
    const std::string scenario = std::string(kSourceDir) + "/scenarios/zigzag_shunting.yaml";
    const auto r = RunClever("run " + scenario + " --out " + Out(mode) +
                             " --quiet --no-video --no-plot --set duration_s=30"
                             " --set 'expect=[]' --set logging.rate_hz=0"
                             " --set control.compensation=" +
                             mode);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto c = ReadColumns(Out(mode + "/trajectory.csv"));
    const std::vector<double>& t = c.at("t");
    double sum_m2 = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double dx = c.at("tcp_x")[i] - c.at("tcp_goal_x")[i];
      const double dy = c.at("tcp_y")[i] - c.at("tcp_goal_y")[i];
      sum_m2 += dx * dx + dy * dy;
    }
    EXPECT_GT(t.size(), 100u);
    const int rows = static_cast<int>(t.size());
    return std::sqrt(sum_m2 / std::max(rows, 1));
  }
};

TEST_F(Compensation, PredictiveKeepsTheToolNearerItsGoalThanTheLastPeriodsMotionAlone) {
  const double predictive_m = RmsToolGoalError_m("predictive");
  const double last_period_m = RmsToolGoalError_m("last_period");
  std::printf("RMS |TCP - goal| over 30 s of shunting: predictive %.4f m, last period %.4f m\n",
              predictive_m, last_period_m);
  EXPECT_LT(predictive_m, last_period_m);
}

}  // namespace
