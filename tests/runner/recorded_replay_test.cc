// A hand's wrench recorded tick by tick through RunOptions::on_operator (as `clever view` records
// a person's drag) and replayed headless by a `recorded` operator segment gives the same run, byte
// for byte; RunOptions::on_physics and stop_requested.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "clever/core/file_io.h"
#include "clever/operator/recorded_timeline.h"
#include "clever/runner/runner.h"
#include "clever/scenario/scenario_loader.h"
#include "clever/sim/clever_sim.h"

namespace clever::runner {
namespace {
namespace fs = std::filesystem;

const std::string kSource = CLEVER_SOURCE_DIR;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path TempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("clever_recorded_replay_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RecordedReplay, AHandRecordedPerTickReplaysToAByteIdenticalTrajectory) {
  // demo_push (guidance) for 3 s with its scripts out: whatever moves, the hand below moves.
  const std::vector<std::string> quiet = {"duration_s=3", "platform_script=[]", "arm_script=[]",
                                          "operator.segments=[]", "expect=[]"};
  const scenario::Scenario live =
      scenario::LoadScenario(kSource + "/scenarios/demo_push.yaml", quiet);
  const fs::path dir = TempDir("case");

  // The live hand: a spring that pulls the TCP toward a point 0.15 m to its left from 0.5 s to
  // 2 s, as a mouse drag would (state dependent, different every tick).
  op::TimelineRecorder recorder(live.timestep_s);
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();
  RunOptions o;
  o.quiet = true;
  o.out_dir = (dir / "live").string();
  o.on_operator = [&](std::int64_t tick, const op::Observation& obs, Wrench& hand_W) {
    if (tick == 0) target_W = obs.X_W_tcp.p + Eigen::Vector3d(0.0, 0.15, 0.0);
    if (tick >= 500 && tick < 2000) {
      hand_W.force_N = 120.0 * (target_W - obs.X_W_tcp.p) - 8.0 * obs.v_tcp_W;
      hand_W.torque_Nm = Eigen::Vector3d(0.0, 0.0, 0.01 * static_cast<double>(tick % 7));
    }
    recorder.Add(tick, hand_W);
  };
  const RunResult r_live = runner::Run(live, o);
  ASSERT_TRUE(r_live.complete) << r_live.failure;
  ASSERT_GT(recorder.rows().size(), 1000u);  // a row for every tick of the push
  const fs::path timeline = dir / "timeline.csv";
  WriteFileAtomically(timeline.string(), op::FormatRecordedTimeline(recorder.rows()));

  std::vector<std::string> replay_set = quiet;
  replay_set[3] =
      "operator.segments=[{start_s: 0, duration_s: 100, frame: world, shape: recorded, "
      "file: " +
      timeline.string() + "}]";
  const scenario::Scenario replay =
      scenario::LoadScenario(kSource + "/scenarios/demo_push.yaml", replay_set);
  RunOptions o2;
  o2.quiet = true;
  o2.out_dir = (dir / "replay").string();
  const RunResult r_replay = runner::Run(replay, o2);
  ASSERT_TRUE(r_replay.complete) << r_replay.failure;

  const std::string a = Slurp(dir / "live" / "trajectory.csv");
  const std::string b = Slurp(dir / "replay" / "trajectory.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "the replay's trajectory differs from the live run's";
  // The hand did push (a spring of 120 N/m stretched by 0.15 m at first).
  EXPECT_GT(r_live.metrics.at("operator_max_force_N"), 5.0);
}

TEST(RecordedReplay, StopRequestedEndsTheRunThereAsStoppedByTheCaller) {
  const scenario::Scenario s =
      scenario::LoadScenario(kSource + "/scenarios/demo_push.yaml", {"duration_s=2", "expect=[]"});
  RunOptions o;
  o.write_outputs = false;
  o.quiet = true;
  std::int64_t last_tick = -1;
  int physics_calls = 0;
  o.on_physics = [&](std::int64_t tick, sim::CleverSim& sim) {
    last_tick = tick;
    ++physics_calls;
    EXPECT_NE(sim.model(), nullptr);
  };
  o.stop_requested = [&] { return last_tick >= 299; };
  const RunResult r = runner::Run(s, o);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.failure, "stopped by the caller at t = 0.3 s");
  EXPECT_EQ(r.steps, 300);
  EXPECT_EQ(physics_calls, 300);
}

}  // namespace
}  // namespace clever::runner
