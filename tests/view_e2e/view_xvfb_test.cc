// `clever view` under Xvfb, driven by xdotool as a person would drive it (tests/view_e2e/
// drag_gripper.sh): the mouse drags the gripper, guidance moves the tool the way the push goes, the
// hand's wrench is saved as an operator timeline, and the same scenario replayed headless with that
// timeline gives the live run's trajectory exactly (clever check against it with tolerance 0).
// Skipped, with the reason, where xvfb-run or xdotool is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "../e2e/cli_util.h"
#include "clever/operator/recorded_timeline.h"

namespace clever::test {
namespace {

class ViewXvfb : public TempDirTest {
 protected:
  ViewXvfb() : TempDirTest("clever_view_xvfb_") {}
};

bool Have(const std::string& program) {
  return Shell("command -v " + program + " >/dev/null").exit_code == 0;
}

TEST_F(ViewXvfb, ADragOnTheGripperGuidesTheToolAndItsTimelineReplaysHeadlessExactly) {
  if (!Have("xvfb-run") || !Have("xdotool"))
    GTEST_SKIP() << "xvfb-run or xdotool not installed (Debian xvfb, xauth, xdotool)";
  const std::string scenario = std::string(kSourceDir) + "/scenarios/guidance_arm_only.yaml";
  const std::string live = Out("live"), timeline = Out("timeline.csv");
  // Arm-only guidance (platform braked), the scripted operator off: only the mouse pushes. The
  // drag starts 1.5 s after the window shows and is held 1.5 s; the run lasts 10 s, so that the
  // tool has time to come to rest after it even when a loaded machine delays the drag (one CI
  // dry run at load 7 ended a 6 s run with the tool still at 1.03 mm/s).
  const CommandResult v =
      Shell("xvfb-run -a -s '-screen 0 1280x800x24' " + std::string(kSourceDir) +
            "/tests/view_e2e/drag_gripper.sh 1.5 80 1.5 -- " + CLEVER_EXE + " view " + scenario +
            " --set duration_s=10 --no-expect --select gripper --quit-at-end --record-timeline " +
            timeline + " --out " + live);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  ASSERT_TRUE(fs::exists(live + "/trajectory.csv")) << v.output;

  // The hand: a push of more than 5 N, from a timeline of more than 100 rows.
  const std::vector<op::RecordedRow> hand = op::ReadRecordedTimeline(timeline).rows;
  ASSERT_GT(hand.size(), 100u) << ReadFile(timeline).substr(0, 400);
  // The push's impulse in the x-y plane of W (rows held to the next row's time, the last to 10 s)
  // and when it ended (the last row above 0.5 N).
  double ix = 0, iy = 0, peak = 0, released_s = 0;
  for (std::size_t i = 0; i < hand.size(); ++i) {
    const double until = i + 1 < hand.size() ? hand[i + 1].t_s : 10.0;
    const Eigen::Vector3d& f = hand[i].wrench_W.force_N;
    ix += f.x() * (until - hand[i].t_s);
    iy += f.y() * (until - hand[i].t_s);
    peak = std::max(peak, std::hypot(f.x(), f.y()));
    if (f.norm() > 0.5) released_s = until;
  }
  EXPECT_GT(peak, 5.0);
  // Guidance (equation 1) moves the tool along the force: the tool's x-y displacement points the
  // way of the push's impulse (cosine above 0.9; measured 0.998 in two runs) and is more than 1 cm.
  const auto traj = ReadColumns(live + "/trajectory.csv");
  const double dx = traj.at("tcp_x").back() - traj.at("tcp_x").front();
  const double dy = traj.at("tcp_y").back() - traj.at("tcp_y").front();
  const double moved = std::hypot(dx, dy);
  EXPECT_GT(moved, 0.01);
  const double cosine = (dx * ix + dy * iy) / (moved * std::hypot(ix, iy));
  std::printf("tool moved %.4f m; cosine to the push %.4f; peak push %.1f N\n", moved, cosine,
              peak);
  EXPECT_GT(cosine, 0.9) << "tool moved (" << dx << ", " << dy << ") m, impulse (" << ix << ", "
                         << iy << ") N s";

  // Released, the tool stops (the dead band of equation 1): the summary's final TCP speed, at
  // least 3 s after the hand let go.
  const auto summary = nlohmann::json::parse(ReadFile(live + "/summary.json"));
  const double final_speed = summary["metrics"]["tcp_final_speed_mps"].get<double>();
  std::printf("hand let go at %.2f s; final tool speed %.2e m/s\n", released_s, final_speed);
  ASSERT_LT(released_s, 7.0) << "the drag ended too late to judge the stop (machine overloaded?)";
  EXPECT_LT(final_speed, 1e-3);

  // The demonstration as a regression test: the scenario with the timeline replayed headless
  // against the live trajectory as its golden, tolerance 0 (the timeline holds every tick's wrench
  // to 17 digits, the run is deterministic).
  const std::string replay_set =
      "--set 'operator.segments=[{start_s: 0, duration_s: 1000000, frame: world, shape: recorded, "
      "file: " +
      timeline + "}]' --set duration_s=10";
  const CommandResult c = RunClever("check " + scenario + " " + replay_set + " --golden " + live +
                                    "/trajectory.csv --tol 0 --out " + Out("replay"));
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(ReadFile(Out("replay") + "/trajectory.csv"), ReadFile(live + "/trajectory.csv"));
}

TEST_F(ViewXvfb, WritesAScreenshotOfTheWindowAndReportsFrameRateAndRealTimeFactor) {
  if (!Have("xvfb-run")) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb, xauth)";
  const std::string png = Out("shot.png");
  const CommandResult v = Shell("xvfb-run -a -s '-screen 0 1280x800x24' " +
                                std::string(CLEVER_EXE) + " view " + std::string(kSourceDir) +
                                "/scenarios/demo_push.yaml --set duration_s=2 --no-expect "
                                "--quit-at-end --screenshot " +
                                png + " --screenshot-at 1 --size 640x400 --out " + Out("run"));
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const std::string bytes = ReadFile(png);
  ASSERT_GT(bytes.size(), 640u * 400u * 3u);  // stored (uncompressed) PNG of the whole window
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_NE(v.output.find("frames/s; real-time factor"), std::string::npos) << v.output;
  EXPECT_TRUE(fs::exists(Out("run") + "/trajectory.csv"));
  EXPECT_TRUE(fs::exists(Out("run") + "/disturbances.csv"));
}

// Nobody touching, --operator keep: the view's run is `clever run`'s, byte for byte (the hooks add
// nothing, and the scripted operator plays).
TEST_F(ViewXvfb, UntouchedWithTheScriptedOperatorKeptTheRunIsTheHeadlessOne) {
  if (!Have("xvfb-run")) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb, xauth)";
  const std::string demo = std::string(kSourceDir) + "/scenarios/demo_push.yaml";
  const CommandResult v =
      Shell("xvfb-run -a -s '-screen 0 1280x800x24' " + std::string(CLEVER_EXE) + " view " + demo +
            " --operator keep --set duration_s=3 --no-expect --quit-at-end "
            "--size 640x400 --out " +
            Out("view"));
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const CommandResult r =
      RunClever("run " + demo + " --set duration_s=3 --no-expect --no-plot --out " + Out("run"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string viewed = ReadFile(Out("view") + "/trajectory.csv");
  EXPECT_FALSE(viewed.empty());
  EXPECT_TRUE(viewed == ReadFile(Out("run") + "/trajectory.csv"));
  const auto summary = nlohmann::json::parse(ReadFile(Out("view") + "/summary.json"));
  EXPECT_GT(summary["metrics"]["operator_max_force_N"].get<double>(), 10.0);  // the script's ramp
}

// The real-time factor the view reports ("real-time factor X"), or -1.
double ReportedRealTimeFactor(const std::string& output) {
  std::smatch m;
  static const std::regex kFactor("real-time factor ([0-9.]+)");
  return std::regex_search(output, m, kFactor) ? std::stod(m[1].str()) : -1.0;
}

TEST_F(ViewXvfb, PausedItStepsOneTickPerRightArrowResetsOnBackspaceAndQuitsOnQ) {
  if (!Have("xvfb-run") || !Have("xdotool"))
    GTEST_SKIP() << "xvfb-run or xdotool not installed (Debian xvfb, xauth, xdotool)";
  // Started paused: two ticks, a reset (the new run starts paused too), one tick, C twice, the
  // help, quit.
  const CommandResult v =
      Shell("xvfb-run -a -s '-screen 0 1280x800x24' " + std::string(kSourceDir) +
            "/tests/view_e2e/press_keys.sh 0.5 Right Right BackSpace Right c c h q -- " +
            CLEVER_EXE + " view " + std::string(kSourceDir) +
            "/scenarios/demo_push.yaml --paused --no-expect --out " + Out("run"));
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("view: reset at t = 0.002 s"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("stopped by the user at t = 0.001 s"), std::string::npos) << v.output;
  // A run quit before its end keeps its trajectory as partial, as any incomplete run does.
  EXPECT_TRUE(fs::exists(Out("run") + "/trajectory.partial.csv"));
  EXPECT_FALSE(fs::exists(Out("run") + "/trajectory.csv"));
}

TEST_F(ViewXvfb, SlowMotionRunsAtItsRate) {
  if (!Have("xvfb-run") || !Have("xdotool"))
    GTEST_SKIP() << "xvfb-run or xdotool not installed (Debian xvfb, xauth, xdotool)";
  // Started paused, S (slow, 0.2x) then Space: 1 s simulated in about 5 s; measured 0.200.
  const CommandResult v =
      Shell("xvfb-run -a -s '-screen 0 1280x800x24' " + std::string(kSourceDir) +
            "/tests/view_e2e/press_keys.sh 0.5 s space -- " + CLEVER_EXE + " view " +
            std::string(kSourceDir) +
            "/scenarios/demo_push.yaml --paused --set duration_s=1 --no-expect --quit-at-end "
            "--size 640x400 --out " +
            Out("run"));
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NEAR(ReportedRealTimeFactor(v.output), 0.2, 0.03) << v.output;
}

TEST_F(ViewXvfb, ADragOnThePlatformIsAnExternalDisturbanceLoggedAsSuch) {
  if (!Have("xvfb-run") || !Have("xdotool"))
    GTEST_SKIP() << "xvfb-run or xdotool not installed (Debian xvfb, xauth, xdotool)";
  const CommandResult v =
      Shell("xvfb-run -a -s '-screen 0 1280x800x24' " + std::string(kSourceDir) +
            "/tests/view_e2e/drag_gripper.sh 1 100 1 -- " + CLEVER_EXE + " view " +
            std::string(kSourceDir) +
            "/scenarios/demo_push.yaml --select base --set duration_s=4 --no-expect --quit-at-end "
            "--record-timeline " +
            Out("t.csv") + " --out " + Out("run"));
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("external disturbance on 'base' (mouse drag) starts"), std::string::npos)
      << v.output;
  EXPECT_NE(v.output.find("1 disturbance(s)"), std::string::npos) << v.output;
  const auto rows = ReadFile(Out("run") + "/disturbances.csv");
  EXPECT_GT(std::count(rows.begin(), rows.end(), '\n'), 100) << rows.substr(0, 300);
  EXPECT_NE(rows.find(",base,"), std::string::npos);
  // Not the operator's: the hand's timeline holds only zeros (its one row at t = 0).
  EXPECT_EQ(op::ReadRecordedTimeline(Out("t.csv")).rows.size(), 1u);
}

}  // namespace
}  // namespace clever::test
