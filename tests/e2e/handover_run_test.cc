// End-to-end tests of the hand-over in a run (issue 15), from the trajectory: the `mode` column
// goes through the state machine's phases, the gripper opens only after the state machine's
// release command, and never when the worker lifts too little or lets go during the confirmation.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_util.h"

namespace {

using ::clever::test::ReadColumns;
using ::clever::test::RunClever;

class HandoverRun : public ::clever::test::TempDirTest {
 protected:
  HandoverRun() : TempDirTest("clever_handover_run_") {}
  std::map<std::string, std::vector<double>> Run(const std::string& scenario) {
    const auto r = RunClever("run " + std::string(CLEVER_SOURCE_DIR) + "/scenarios/" + scenario +
                             ".yaml --quiet --no-video --no-plot --out " + Out(scenario));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ReadColumns(Out(scenario) + "/trajectory.csv");
  }
};

std::vector<double> DistinctRuns(const std::vector<double>& v) {
  std::vector<double> out;
  for (const double x : v) {
    if (out.empty() || out.back() != x) out.push_back(x);
  }
  return out;
}

// The skill starts at 0.5 s at the pose it is in (no pose offset): present ends at once, so the
// first hand-over mode logged is wait.
TEST_F(HandoverRun, TheModeGoesFromHoldThroughWaitConfirmReleaseAndRetractToDone) {
  const auto cols = Run("handover_slow_ramp");
  EXPECT_EQ(DistinctRuns(cols.at("mode")), (std::vector<double>{0, 11, 12, 13, 14, 15}));
}

TEST_F(HandoverRun, TheGripperOpensOnlyAfterTheStateMachineCommandsTheRelease) {
  const auto cols = Run("handover_slow_ramp");
  const auto& width = cols.at("gripper_width");
  const auto& mode = cols.at("mode");
  for (std::size_t i = 0; i < width.size(); ++i) {
    // The row logs the last control tick's mode: a wider gripper only after a release (13).
    if (width[i] > width[0] + 1e-4) {
      EXPECT_GE(mode[i], 13) << "t = " << cols.at("t")[i];
    }
    if (mode[i] >= 11 && mode[i] <= 12) {
      EXPECT_NEAR(width[i], width[0], 1e-4) << "t = " << cols.at("t")[i];
    }
  }
  EXPECT_GT(width.back(), width[0] + 0.03);  // open in the end
}

TEST_F(HandoverRun, TheGripperNeverOpensWhenTheWorkerLiftsTooLittle) {
  const auto cols = Run("handover_too_little");
  for (const double w : cols.at("gripper_width")) EXPECT_NEAR(w, cols.at("gripper_width")[0], 1e-4);
  EXPECT_EQ(cols.at("mode").back(), 16);  // timed out, the block kept
}

TEST_F(HandoverRun, TheGripperNeverOpensWhenTheWorkerLetsGoDuringTheConfirmation) {
  const auto cols = Run("handover_let_go");
  for (const double w : cols.at("gripper_width")) EXPECT_NEAR(w, cols.at("gripper_width")[0], 1e-4);
  const auto modes = DistinctRuns(cols.at("mode"));
  EXPECT_EQ(modes, (std::vector<double>{0, 11, 12, 11, 17}));  // confirm, back to wait, aborted
}

}  // namespace
