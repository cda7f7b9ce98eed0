#include "clever/render/replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/error.h"
#include "clever/runner/golden.h"
#include "clever/runner/runner.h"
#include "clever/scenario/scenario_loader.h"
#include "command.h"

namespace clever::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::TempDir;

const std::string kDemo = std::string(CLEVER_SOURCE_DIR) + "/scenarios/demo_push.yaml";

/// Runs the demo for 3 s (the platform starts at 1 s, the push at 2 s) into `dir` with trajectory
/// rows at the state file's rate: both every round(1 / (30 * 0.001)) = 33 ticks.
void RecordDemo(const std::string& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> sets = {"duration_s=3", "expect=[]", "logging.rate_hz=30",
                                   "logging.state_rate_hz=30"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const scenario::Scenario s = scenario::LoadScenario(kDemo, sets);
  runner::RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  const runner::RunResult r = runner::Run(s, o);
  ASSERT_TRUE(r.complete) << r.failure;
}

int Col(const runner::CsvTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << name;
  return static_cast<int>(it - t.columns.begin());
}

// The state file at 30 Hz and trajectory rows at 30 Hz: both every 33 ticks, at the same ticks.
// The platform's true pose (columns base_true_x/y, from qpos) and the TCP (from the site, whose
// position the adapter recomputes after each mj_step) are reproduced exactly.
TEST(Replay, ReplayingTheStateFileReproducesTheRecordedPlatformAndTcpPoses) {
  TempDir dir("clever_replay_traj");
  const std::string run_dir = dir.File("run");
  RecordDemo(run_dir);
  RecordedRun run(run_dir);
  const runner::CsvTable traj = runner::ReadCsv(run_dir + "/trajectory.csv");
  ASSERT_EQ(run.state_period_ticks(), 33);
  // 3000 ticks: states and rows at ticks 0, 33, ..., 2970: 91 of each.
  ASSERT_EQ(run.frame_count(), 91);
  ASSERT_EQ(static_cast<long>(traj.rows.size()), run.frame_count());
  const int base = mj_name2id(run.model(), mjOBJ_BODY, "base");
  const int tcp = mj_name2id(run.model(), mjOBJ_SITE, "tcp");
  const auto t = static_cast<std::size_t>(Col(traj, "t"));
  const auto bx = static_cast<std::size_t>(Col(traj, "base_true_x"));
  const auto by = static_cast<std::size_t>(Col(traj, "base_true_y"));
  const auto tx = static_cast<std::size_t>(Col(traj, "tcp_x"));
  double max_base = 0.0, max_tcp = 0.0, moved = 0.0;
  for (long i = 0; i < run.frame_count(); ++i) {
    const std::int64_t tick = run.Load(i);
    const auto& row = traj.rows[static_cast<std::size_t>(i)];
    ASSERT_NEAR(static_cast<double>(tick) * 0.001, row[t], 1e-12);
    const mjData* d = run.data();
    max_base = std::max({max_base, std::abs(d->xpos[3 * base] - row[bx]),
                         std::abs(d->xpos[3 * base + 1] - row[by])});
    for (std::size_t k = 0; k < 3; ++k)
      max_tcp =
          std::max(max_tcp, std::abs(d->site_xpos[3 * tcp + static_cast<int>(k)] - row[tx + k]));
    moved = std::max(moved, std::abs(d->xpos[3 * base] - traj.rows[0][bx]));
  }
  EXPECT_GT(moved, 0.2) << "the platform drove: the comparison is not of a still scene";
  EXPECT_LT(max_base, 1e-9);
  EXPECT_LT(max_tcp, 1e-9) << "the logged TCP is of the same instant as the logged state";
}

// With a state every tick, each trajectory row's TCP and platform pose are exactly the replayed
// ones at the row's time.
TEST(Replay, ReplayingEveryTickReproducesTheRecordedTcpAtTheSameTick) {
  TempDir dir("clever_replay_tick");
  const std::string run_dir = dir.File("run");
  RecordDemo(run_dir, {"duration_s=2", "logging.state_rate_hz=1000"});
  RecordedRun run(run_dir);
  const runner::CsvTable traj = runner::ReadCsv(run_dir + "/trajectory.csv");
  ASSERT_EQ(run.state_period_ticks(), 1);
  ASSERT_EQ(run.frame_count(), 2001);
  const int base = mj_name2id(run.model(), mjOBJ_BODY, "base");
  const int tcp = mj_name2id(run.model(), mjOBJ_SITE, "tcp");
  const auto t = static_cast<std::size_t>(Col(traj, "t"));
  const auto bx = static_cast<std::size_t>(Col(traj, "base_true_x"));
  const auto by = static_cast<std::size_t>(Col(traj, "base_true_y"));
  const auto tx = static_cast<std::size_t>(Col(traj, "tcp_x"));
  ASSERT_EQ(traj.rows.size(), 61u);  // ticks 0, 33, ..., 1980
  double max_base = 0.0, max_tcp = 0.0;
  for (const auto& row : traj.rows) {
    const long k = std::lround(row[t] / 0.001);
    ASSERT_EQ(run.Load(k), k);
    max_base = std::max({max_base, std::abs(run.data()->xpos[3 * base] - row[bx]),
                         std::abs(run.data()->xpos[3 * base + 1] - row[by])});
    for (std::size_t c = 0; c < 3; ++c) {
      max_tcp = std::max(
          max_tcp, std::abs(run.data()->site_xpos[3 * tcp + static_cast<int>(c)] - row[tx + c]));
    }
  }
  EXPECT_LT(max_base, 1e-9);
  EXPECT_LT(max_tcp, 1e-9);
}

TEST(Replay, ControllerValuesComeFromTheTrajectoryAndTheOperatorForceFromTheState) {
  TempDir dir("clever_replay_values");
  const std::string run_dir = dir.File("run");
  RecordDemo(run_dir);
  RecordedRun run(run_dir);
  ASSERT_TRUE(run.has_trajectory());
  // The push ramps from 0 at 2 s to 25 N at 4 s along P's y: at 2.97 s about 12 N.
  run.Load(run.frame_count() - 1);
  const FrameQuantities q = run.Quantities();
  EXPECT_NEAR(q.t_s, 2.97, 1e-12);
  EXPECT_TRUE(q.has_control);
  EXPECT_EQ(q.mode, 0);
  EXPECT_TRUE(q.has_operator);
  EXPECT_NEAR(q.operator_force_W.norm(), 12.1, 2.5);
  EXPECT_NEAR(q.v_lin_mps, 0.3, 1e-9);
}

TEST(Replay, VideoPeriodsAreWholeMultiplesOfTheRecordingsPeriod) {
  TempDir dir("clever_replay_period");
  const std::string run_dir = dir.File("run");
  RecordDemo(run_dir);
  RecordedRun run(run_dir);
  EXPECT_EQ(ReplayVideoPeriodTicks(run, 30.0), 33);
  EXPECT_EQ(ReplayVideoPeriodTicks(run, 60.0), 33);  // no more states than recorded
  EXPECT_EQ(ReplayVideoPeriodTicks(run, 15.0), 66);
  EXPECT_THROW(ReplayVideoPeriodTicks(run, 0.0), InputError);
}

TEST(Replay, AMissingRunDirectoryOrStateFileIsAnInputErrorNamingIt) {
  TempDir dir("clever_replay_missing");
  try {
    RecordedRun run(dir.File("nothing"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nothing"));
  }
  const std::string run_dir = dir.File("run");
  RecordDemo(run_dir, {"duration_s=0.1"});
  fs::remove(run_dir + "/state.bin");
  try {
    RecordedRun run(run_dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("state.bin"));
  }
}

}  // namespace
}  // namespace clever::render
