// End-to-end tests of `clever run --video/--frames` and `clever render`: frame counts, sizes and
// durations by ffprobe, stills, replay, bad options (exit 2) and failed runs (no complete-looking
// video). Short scenarios (2 s), draft quality, 320x240.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::RunClever;
using ::clever::test::Shell;
using ::testing::HasSubstr;

const std::string kDemo = std::string(CLEVER_SOURCE_DIR) + "/scenarios/demo_push.yaml";
const std::string kShort = kDemo + " --set duration_s=2 --set expect=[] --quiet";

/// "width,height,r_frame_rate,frames" of the first video stream.
std::string ProbeStream(const std::string& path) {
  return Shell(
             "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
             "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames -of csv=p=0 '" +
             path + "'")
      .output;
}

double ProbeDuration(const std::string& path) {
  return std::stod(
      Shell("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + path + "'").output);
}

class RenderCli : public ::clever::test::TempDirTest {
 protected:
  RenderCli() : TempDirTest("clever_render_e2e_") {}
};

// 2 s at 30 fps and a 1 ms timestep: a frame every round(33.3) = 33 ticks, at ticks 0, 33, ...,
// 1980 (60 * 33 <= 2000 < 61 * 33): 61 frames, encoded at the exact 1000/33 frames/s, so the
// video lasts 61 * 0.033 = 2.013 s, the simulated 2 s plus the last frame's display time.
TEST_F(RenderCli, RunWithVideoWritesAnH264MovieWithTheExpectedFramesSizeAndDuration) {
  const std::string video = Out("run/video.mp4");
  const auto r = RunClever("run " + kShort + " --out " + Out("run") + " --video " + video +
                           " --fps 30 --size 320x240 --quality draft --camera top");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(video)) << r.output;
  EXPECT_FALSE(fs::exists(Out("run/video.partial.mp4")));
  EXPECT_EQ(ProbeStream(video), "h264,320,240,yuv420p,1000/33,61\n");
  EXPECT_NEAR(ProbeDuration(video), 61 * 0.033, 0.002);
}

TEST_F(RenderCli, RunPrintsTheEffectiveFrameRateAndTheWallTime) {
  const auto r = RunClever("run " + kDemo + " --set duration_s=2 --set expect=[] --out " +
                           Out("run") + " --video " + Out("v.mp4") + " --size 320x240");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("61 frames 320x240 at 30.3 fps (a frame every 33 ticks"));
  EXPECT_THAT(r.output, HasSubstr("nearest whole number of ticks to the asked 30.0 fps"));
  EXPECT_THAT(r.output, HasSubstr("with rendering: 2.00 s simulated in"));
}

TEST_F(RenderCli, FramesWritesAStillEverySoManySecondsIncludingTheFirstAndLastTick) {
  const auto r = RunClever("run " + kShort + " --out " + Out("run") + " --frames " + Out("stills") +
                           " --every 0.5 --size 320x240 --no-overlay text");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "stills")) {
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
    ++pngs;
  }
  EXPECT_EQ(pngs, 5);  // t = 0, 0.5, 1, 1.5, 2 s
  EXPECT_EQ(Shell("ffprobe -v error -show_entries stream=width,height -of csv=p=0 '" +
                  Out("stills/frame_00004.png") + "'")
                .output,
            "320,240\n");
}

TEST_F(RenderCli, RenderReplaysARecordedRunToAVideoAndStills) {
  ASSERT_EQ(RunClever("run " + kShort + " --out " + Out("run")).exit_code, 0);
  const std::string video = Out("replay.mp4");
  const auto r =
      RunClever("render " + Out("run") + " --video " + video +
                " --size 320x240 --camera follow --frames " + Out("stills") + " --every 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("replayed 61 recorded states"));
  // state.bin holds a state every 33 ticks (logging.state_rate_hz 30): the same 61 frames.
  EXPECT_EQ(ProbeStream(video), "h264,320,240,yuv420p,1000/33,61\n");
  EXPECT_TRUE(fs::exists(Out("stills/frame_00000.png")));
  EXPECT_TRUE(fs::exists(Out("stills/frame_00001.png")));
  EXPECT_FALSE(fs::exists(Out("stills/frame_00003.png")));
}

// Issue 18, results that look valid but are not: a state file with NaN frames rendered garbage and
// exited 0. Now the corrupt frame is named, the exit is 2 and no video is left.
TEST_F(RenderCli, RenderOfACorruptStateFileExitsTwoNamingTheFrameAndLeavesNoVideo) {
  ASSERT_EQ(RunClever("run " + kShort + " --out " + Out("run")).exit_code, 0);
  const fs::path state = dir_ / "run" / "state.bin";
  {
    std::fstream f(state, std::ios::in | std::ios::out | std::ios::binary);
    const auto middle = static_cast<std::streamoff>(fs::file_size(state) / 2 / 8 * 8);
    f.seekp(middle);
    const std::string nans(64, '\xff');  // eight NaN doubles
    f.write(nans.data(), static_cast<std::streamsize>(nans.size()));
  }
  const auto r = RunClever("render " + Out("run") + " --video " + Out("replay.mp4") +
                           " --size 320x240 --quality draft");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("corrupt state file"));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("frame [0-9]+: "));
  EXPECT_FALSE(fs::exists(Out("replay.mp4")));
  EXPECT_FALSE(fs::exists(Out("replay.partial.mp4")));
}

// The run directory's own files are input too: a summary.json that is a directory, or a
// scenario.resolved.yaml that stalls yaml-cpp, is exit 2 naming the file, and no video.
TEST_F(RenderCli, RenderOfARunWhoseSummaryOrResolvedScenarioIsNotAFileExitsTwoNamingIt) {
  ASSERT_EQ(RunClever("run " + kShort + " --out " + Out("run")).exit_code, 0);
  const fs::path summary = dir_ / "run" / "summary.json";
  const std::string kept = ::clever::test::ReadFile(summary);
  fs::remove(summary);
  fs::create_directories(summary);
  auto r = RunClever("render " + Out("run") + " --video " + Out("a.mp4") + " --size 320x240");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("summary.json: not a regular file"));
  EXPECT_FALSE(fs::exists(Out("a.mp4")));

  fs::remove_all(summary);
  std::string no_model = kept;
  const std::size_t at = no_model.find("\"model\"");
  ASSERT_NE(at, std::string::npos);
  no_model.replace(at, 7, "\"unused\"");  // so that render looks into the resolved scenario
  std::ofstream(summary) << no_model;
  std::ofstream(dir_ / "run" / "scenario.resolved.yaml", std::ios::trunc) << ", x\n";
  r = RunClever("render " + Out("run") + " --video " + Out("b.mp4") + " --size 320x240");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("scenario.resolved.yaml"));
  EXPECT_FALSE(fs::exists(Out("b.mp4")));
}

TEST_F(RenderCli, RenderFindsTheModelFromAnotherWorkingDirectory) {
  // Run from the source tree with a relative scenario path: summary.json's model is relative to
  // it. Replayed from /, the model is found under the source root the binary was built from.
  ASSERT_EQ(Shell("cd '" + std::string(CLEVER_SOURCE_DIR) + "' && " + CLEVER_EXE +
                  " run scenarios/demo_push.yaml --set duration_s=0.5 --set expect=[] --quiet"
                  " --out " +
                  Out("run"))
                .exit_code,
            0);
  const auto r = Shell("cd / && " + std::string(CLEVER_EXE) + " render " + Out("run") +
                       " --video " + Out("v.mp4") + " --size 160x120");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(Out("v.mp4")));
  const auto given = Shell("cd / && " + std::string(CLEVER_EXE) + " render " + Out("run") +
                           " --frames " + Out("f") + " --size 160x120 --model " +
                           CLEVER_SOURCE_DIR + "/models/scenes/factory_hall.xml");
  EXPECT_EQ(given.exit_code, 0) << given.output;
  const auto wrong = RunClever("render " + Out("run") + " --frames " + Out("f") + " --model " +
                               CLEVER_SOURCE_DIR + "/models/clever.xml");
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;  // the state file refuses another model
}

TEST_F(RenderCli, BadRenderingOptionsExitTwoWithAMessageAndRunNothing) {
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"--video " + Out("v.mp4") + " --size 321x240", "even width"},
      {"--video " + Out("v.mp4") + " --size 320by240", "expected WIDTHxHEIGHT"},
      {"--video " + Out("v.mp4") + " --size 8000x240", "[16, 3840]"},
      {"--video " + Out("v.mp4") + " --camera nosuch", "unknown camera 'nosuch'"},
      {"--video " + Out("v.mp4") + " --fps 0", "--fps"},
      {"--video " + Out("v.mp4") + " --fps -5", "--fps"},
      {"--video " + Out("v.mp4") + " --quality ultra", "expected draft, high or best"},
      {"--video " + Out("v.mp4") + " --no-overlay sparkles", "arrows, preferred, trails or text"},
      {"--frames " + Out("f") + " --every 0", "--every"},
      {"--every 1", "needs --frames"},
      {"--size 320x240", "without --video"},
      {"--video " + Out("v.mp4") + " --no-video", "--no-video"},
      {"--set render.quality=ultra", "render.quality"},
      {"--set output.plot=maybe", "output.plot"},
      {"--set output.video=true --set render.width=321", "render.width"},
  };
  for (const Case& c : cases) {
    const auto r = RunClever("run " + kShort + " --out " + Out("run") + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message)) << c.args;
    EXPECT_FALSE(fs::exists(Out("run/trajectory.csv"))) << c.args << ": ran anyway";
    EXPECT_FALSE(fs::exists(Out("v.mp4"))) << c.args;
  }
  const auto r = RunClever("render " + Out("no_such_run") + " --video " + Out("v.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no_such_run"));
  const auto nothing = RunClever("render " + Out("no_such_run"));
  EXPECT_EQ(nothing.exit_code, 2) << nothing.output;
}

TEST_F(RenderCli, RunWithPlotDrawsThePathsWrenchesAndKappaIntoTheRunDirectory) {
  const auto r = RunClever("run " + kShort + " --out " + Out("run") + " --plot");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"plot_xy", "plot_wrench", "plot_kappa"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = dir_ / "run" / (std::string(name) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 1000u) << p;
    }
  }
  EXPECT_FALSE(fs::exists(Out("run/video.mp4"))) << "--plot alone renders no video";
}

TEST_F(RenderCli, TheScenariosOutputSectionMakesVideoAndPlotsUnlessTheCommandLineSaysNo) {
  const std::string wanted = " --set output.video=true --set output.plot=true --size 160x120";
  const auto r = RunClever("run " + kShort + " --out " + Out("run") + wanted);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(ProbeStream(Out("run/video.mp4")), HasSubstr("h264,160,120,yuv420p,1000/33,61"));
  EXPECT_TRUE(fs::exists(Out("run/plot_xy.png")));

  const auto no =
      RunClever("run " + kShort + " --out " + Out("no") + wanted + " --no-video --no-plot");
  ASSERT_EQ(no.exit_code, 2) << "--size without a video is refused\n" << no.output;
  const auto none = RunClever("run " + kShort + " --out " + Out("none") +
                              " --set output.video=true --set output.plot=true --no-video "
                              "--no-plot");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_TRUE(fs::exists(Out("none/trajectory.csv")));
  EXPECT_FALSE(fs::exists(Out("none/video.mp4")));
  EXPECT_FALSE(fs::exists(Out("none/plot_xy.png")));
}

// A run that fails (here: kinetic energy above 0.5 J once the platform drives at 1 s) keeps the
// frames it rendered as video.partial.mp4, like trajectory.partial.csv, and never a video.mp4.
TEST_F(RenderCli, AFailedRunLeavesOnlyAPartiallyNamedVideo) {
  const std::string video = Out("run/video.mp4");
  const auto r = RunClever("run " + kShort + " --out " + Out("run") + " --video " + video +
                           " --size 320x240 --set stability.max_kinetic_energy_J=0.5");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(fs::exists(video));
  EXPECT_TRUE(fs::exists(Out("run/video.partial.mp4"))) << r.output;
  EXPECT_TRUE(fs::exists(Out("run/trajectory.partial.csv")));
  EXPECT_THAT(r.output, HasSubstr("video.partial.mp4"));
  for (const auto& e : fs::directory_iterator(dir_ / "run")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".ffmpeg.log"), std::string::npos) << name;
    EXPECT_EQ(name.find(".mp4.partial"), std::string::npos) << name;
  }
}

TEST_F(RenderCli, AStaleVideoOfAnEarlierRunIsRemovedWhenTheNextRunFails) {
  const std::string video = Out("run/video.mp4");
  ASSERT_EQ(
      RunClever("run " + kShort + " --out " + Out("run") + " --video " + video + " --size 160x120")
          .exit_code,
      0);
  ASSERT_TRUE(fs::exists(video));
  const auto r = RunClever("run " + kShort + " --out " + Out("run") + " --video " + video +
                           " --size 160x120 --set stability.max_kinetic_energy_J=0.5");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(fs::exists(video));
}

TEST_F(RenderCli, HelpMentionsTheVideoOptionsAndTheRenderCommand) {
  EXPECT_THAT(RunClever("run --help").output, HasSubstr("--video"));
  const auto r = RunClever("render --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("RUN_DIR"));
}

}  // namespace
