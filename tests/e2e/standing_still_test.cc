// Issue 20, the phantom push at start: the robot of guidance_lead_10kg.yaml (10 kg payload, force
// guidance, platform following) with nobody touching it stands still. Before the fix the first
// control period read the F/T sensor of an arm in free fall, estimated a 109 N user force and
// lifted the tool goal by 37 mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"

namespace {

using ::clever::test::kSourceDir;
using ::clever::test::ReadColumns;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;

class StandingStill : public ::clever::test::TempDirTest {
 protected:
  StandingStill() : TempDirTest("clever_standing_still_") {}
};

// Largest distance of the point (x, y, z) from where it is in the first row.
double MaxDisplacement_m(const std::map<std::string, std::vector<double>>& c,
                         const std::string& prefix) {
  const auto& x = c.at(prefix + "x");
  const auto& y = c.at(prefix + "y");
  const auto& z = c.at(prefix + "z");
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, std::hypot(x[i] - x[0], y[i] - y[0], z[i] - z[0]));
  return worst;
}

TEST_F(StandingStill, AGuidedRobotWithATenKilogramPayloadThatNobodyTouchesDoesNotMove) {
  const std::string scenario = std::string(kSourceDir) + "/scenarios/guidance_lead_10kg.yaml";
  const auto r = RunClever("run " + scenario + " --out " + Out("run") +
                           " --quiet --no-video --no-plot --set duration_s=5"
                           " --set 'operator.segments=[]' --set 'expect=[]'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto cols = ReadColumns(Out("run/trajectory.csv"));
  ASSERT_EQ(cols.at("t").size(), 21u);  // t = 0, 0.25, ..., 5 s
  const double goal_m = MaxDisplacement_m(cols, "tcp_goal_");
  const double tcp_m = MaxDisplacement_m(cols, "tcp_");
  const auto summary = nlohmann::json::parse(ReadFile(Out("run/summary.json")));
  const double user_N = summary["metrics"]["user_max_force_no_contact_N"].get<double>();
  std::printf("over 5 s: TCP goal moved %.2e m, TCP %.2e m; largest user force %.3f N\n", goal_m,
              tcp_m, user_N);
  // The noise floor: F/T noise 0.5 N per axis gives |F_user| < 2.5 N (5 sigma), where guidance's
  // dead band (equation 1, F_max 40 N) steps by at most e^(1 - 40/2.5) * 0.15 m/s * 0.25 s = 1.1e-8
  // m a period: 2.3e-7 m over the 20 periods. Bound 1e-6 m (measured: 6e-15 m).
  EXPECT_LT(goal_m, 1e-6);
  // The TCP settles 0.15 mm in the first period and stays (measured 1.51e-4 m): the platform rests
  // 78 um sunk and 66 urad pitched on its contacts, which odometry and the arm's kinematics (in the
  // nominal platform frame) do not see. Bound 10x: 1.5 mm. The phantom lifted it by 37 mm.
  EXPECT_LT(tcp_m, 1.5e-3);
  EXPECT_LT(user_N, 2.5);  // 5 sigma of the noise, as in the scenario's expectation
}

// Each control period's user wrench (columns user_fx, user_fy, user_fz) at and after `from_s`.
double LargestUserForceFrom_N(const std::map<std::string, std::vector<double>>& c, double from_s) {
  double worst = 0.0;
  for (std::size_t i = 0; i < c.at("t").size(); ++i) {
    if (c.at("t")[i] < from_s) continue;
    worst = std::max(worst, std::hypot(c.at("user_fx")[i], c.at("user_fy")[i], c.at("user_fz")[i]));
  }
  return worst;
}

TEST_F(StandingStill, AveragedOverThePeriodTheUserForceOfNobodyIsTheNoiseOfTheMeanOf250Readings) {
  const std::string scenario = std::string(kSourceDir) + "/scenarios/guidance_lead_10kg.yaml";
  auto run = [&](const std::string& input) {
    const auto r = RunClever("run " + scenario + " --out " + Out(input) +
                             " --quiet --no-video --no-plot --set duration_s=5"
                             " --set 'operator.segments=[]' --set 'expect=[]'"
                             " --set control.ft_input=" +
                             input);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ReadColumns(Out(input + "/trajectory.csv"));
  };
  const auto sample = run("sample");
  const auto mean = run("period_mean");
  const double sample_N = LargestUserForceFrom_N(sample, 0.5);
  const double mean_N = LargestUserForceFrom_N(mean, 0.5);
  std::printf(
      "largest user force from 0.5 s: one sample %.3f N, period mean %.3f N; first period "
      "%.3f N, %.3f N\n",
      sample_N, mean_N, LargestUserForceFrom_N(sample, 0.25), LargestUserForceFrom_N(mean, 0.25));
  // 0.5 N per axis over the 250 readings of a 4 Hz period at 1 kHz: sigma 0.5 / sqrt(250) = 0.032 N
  // per axis. 0.2 N is 6.3 sigma of the norm (chi, 3 dof: 1e-8 a period). One sample has sigma
  // 0.5 N: its 5 sigma bound is 2.5 N, and it exceeds 0.2 N in nearly every period.
  EXPECT_LT(mean_N, 0.2);
  EXPECT_GT(sample_N, 0.2);
}

}  // namespace
