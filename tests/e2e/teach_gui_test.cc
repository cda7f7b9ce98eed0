// Teaching the paper's way through the CLI (docs/teaching.md): the crude moves by GUI waypoints
// (teach.gui_waypoints, the robot drives through the 4 Hz bridge, guidance off), the fine ones by
// leading. The run reproduces the shipped taught file byte for byte (the replay scenario
// replay_cup_gui.yaml reads it; its scenario test replays it), the file marks the GUI's
// waypoints and joins them to the led ones in the right frames, and a mistake in a GUI waypoint
// is bad input naming the file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "clever/runner/taught_motion_file.h"
#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;

std::string Source(const std::string& rel) {
  return std::string(::clever::test::kSourceDir) + "/" + rel;
}

class TeachGuiCli : public ::clever::test::TempDirTest {
 protected:
  TeachGuiCli() : TempDirTest("clever_teach_gui_") {}
  static void SetUpTestSuite() {
    run_dir_ = new fs::path(::clever::test::SuiteTempDir("clever_teach_gui_run_"));
    run_ = new ::clever::test::CommandResult(
        RunClever("run " + Source("scenarios/teach_cup_gui.yaml") +
                  " --quiet --no-video --no-plot --out " + run_dir_->string()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*run_dir_);
    delete run_dir_;
    delete run_;
  }
  /// The scenario with `from` replaced by `to` (the model's path made absolute), in the test's
  /// directory; `clever validate` on it.
  ::clever::test::CommandResult ValidateEdited(const std::string& from, const std::string& to) {
    std::string text = ReadFile(Source("scenarios/teach_cup_gui.yaml"));
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    text = std::regex_replace(text, std::regex("model: \\.\\./models/"),
                              "model: " + Source("models/"));
    const std::string path = Out("teach_cup_gui.yaml");
    std::ofstream(path) << text;
    return RunClever("validate " + path);
  }
  static fs::path* run_dir_;
  static ::clever::test::CommandResult* run_;
};
fs::path* TeachGuiCli::run_dir_ = nullptr;
::clever::test::CommandResult* TeachGuiCli::run_ = nullptr;

TEST_F(TeachGuiCli, TheRunReachesItsGuiGoalsAndReproducesTheShippedTaughtFile) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  EXPECT_EQ(ReadFile(*run_dir_ / "taught.yaml"),
            ReadFile(Source("scenarios/taught/cup_gui.taught.yaml")))
      << "regenerate: clever run scenarios/teach_cup_gui.yaml, then copy taught.yaml to "
         "scenarios/taught/cup_gui.taught.yaml";
  // The same scan and cut as teach_cup: replay_cup_gui.yaml uses teach_cup's model and truth.
  EXPECT_EQ(ReadFile(*run_dir_ / "model.ply"), ReadFile(Source("scenarios/taught/cup.ply")));
  EXPECT_EQ(ReadFile(*run_dir_ / "model.truth.yaml"),
            ReadFile(Source("scenarios/taught/cup.truth.yaml")));
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(*run_dir_ / "summary.json"));
  const nlohmann::json& m = summary["metrics"];
  EXPECT_EQ(m["teach_gui_moves_done"].get<double>(), 3.0);
  EXPECT_EQ(m["teach_gui_moves_missing"].get<double>(), 0.0);
  EXPECT_EQ(m["teach_gui_moves_off_goal"].get<double>(), 0.0);
  EXPECT_LT(m["teach_gui_max_error_m"].get<double>(), 0.01);
  // Within the joint speed limit of the bridge (arm_bridge.qd_max_radps, 1 rad/s by default).
  EXPECT_LE(m["teach_gui_max_joint_speed_radps"].get<double>(), 1.0 + 1e-9);
}

TEST_F(TeachGuiCli, TheGuisMovesAreMarkedAndJoinedToTheLedOnesInTheirFrames) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const clever::skills::TaughtMotion motion =
      clever::runner::ReadTaughtMotionFile((*run_dir_ / "taught.yaml").string());
  const auto& w = motion.waypoints();
  ASSERT_GT(w.size(), 100u);
  int gui_runs = 0;
  std::size_t gui = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i].by_gui) {
      ++gui;
      if (i == 0 || !w[i - 1].by_gui) ++gui_runs;
      // The crude moves: the approach and the transfer, in W.
      EXPECT_TRUE(w[i].phase == "approach" || w[i].phase == "transfer") << i << " " << w[i].phase;
      EXPECT_EQ(w[i].frame, "W") << i;
    } else if (w[i].phase == "grasp" || w[i].phase == "lift") {
      EXPECT_EQ(w[i].frame, "cup") << i;  // led fine moves about the cup, in its frame
    }
  }
  EXPECT_EQ(gui_runs, 3);  // three moves, each its own stretch of waypoints
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(*run_dir_ / "summary.json"));
  EXPECT_EQ(static_cast<double>(gui), summary["metrics"]["teach_gui_waypoints"].get<double>());
  // Led waypoints on both sides of each crude move: the motion is one joined trajectory.
  EXPECT_FALSE(w.back().by_gui);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_GE(w[i].t_s, w[i - 1].t_s);
}

TEST_F(TeachGuiCli, AGuiWaypointsMistakeIsBadInputNamingTheFileLineAndKey) {
  const std::string first = "{at_s: 11, duration_s: 3, tool_W: [0.12, 0.45, 0.95, 1.5708],";
  auto r = ValidateEdited(first, "{at_s: 11, duration_s: 3, tool_W: [0.12, 0.45, 0.95],");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("teach_cup_gui.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("teach.gui_waypoints.0.tool_W"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected [x_m, y_m, z_m, yaw_rad], got 3 values"), std::string::npos)
      << r.output;

  r = ValidateEdited(first, first + " q_rad: [0, 0, 0, 0, 0, 0, 0],");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("either as tool_W"), std::string::npos) << r.output;

  r = ValidateEdited("{at_s: 14.5, duration_s: 5,", "{at_s: 13, duration_s: 5,");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("teach.gui_waypoints.1.at_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("after the previous one's duration (at 14.0 s)"), std::string::npos)
      << r.output;

  r = ValidateEdited(first, "{at_s: 11, duration_s: 3, tool_w: [0.12, 0.45, 0.95, 1.5708],");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("did you mean 'tool_W'"), std::string::npos) << r.output;
}

}  // namespace
