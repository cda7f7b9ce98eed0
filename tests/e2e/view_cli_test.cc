// `clever view` without a display: it says so and exits 2 at once (never waits for a window),
// whether or not this build has the viewer.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "cli_util.h"

namespace clever::test {
namespace {

TEST(ViewCli, WithoutADisplayItSaysSoAndExits2) {
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = Shell("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(CLEVER_EXE) +
                                " view " + std::string(kSourceDir) + "/scenarios/demo_push.yaml");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: clever view: "), std::string::npos) << r.output;
  EXPECT_LT(s, 20.0);
}

TEST(ViewCli, ADisplayThatDoesNotAnswerIsNamedAndExits2) {
  // A display number no X server listens on.
  const CommandResult r = Shell("env -u WAYLAND_DISPLAY DISPLAY=:987 " + std::string(CLEVER_EXE) +
                                " view " + std::string(kSourceDir) + "/scenarios/demo_push.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: clever view: "), std::string::npos) << r.output;
}

// A person's demonstration as a regression test (scenarios/guidance_mouse_replay.yaml): the
// recorded mouse drag replayed headless gives the live run's trajectory, the golden, exactly.
TEST(ViewCli, TheShippedMouseDemonstrationReplaysToTheLiveRunsTrajectoryExactly) {
  const std::string src = kSourceDir;
  const fs::path out =
      fs::temp_directory_path() / ("clever_view_demo_" + std::to_string(::getpid()));
  const CommandResult r =
      RunClever("check " + src + "/scenarios/guidance_mouse_replay.yaml --golden " + src +
                "/tests/golden/guidance_mouse_replay.csv --tol 0 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("trajectory matches"), std::string::npos) << r.output;
  EXPECT_EQ(ReadFile(out / "trajectory.csv"),
            ReadFile(src + "/tests/golden/guidance_mouse_replay.csv"));
  fs::remove_all(out);
}

// A timeline file with a bad number is bad input naming the file, line and column (exit 2).
TEST(ViewCli, ABadTimelineFileIsBadInputNamingFileLineAndColumn) {
  const fs::path bad =
      fs::temp_directory_path() / ("clever_bad_timeline_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream f(bad);
    f << "t_s,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm\n0,1,2,3,0,0,0\n0.5,1,2,oops,0,0,0\n";
  }
  const CommandResult r = RunClever(
      "validate " + std::string(kSourceDir) +
      "/scenarios/guidance_arm_only.yaml --set 'operator.segments=[{shape: recorded, file: " +
      bad.string() + "}]'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":3: column 4: 'oops' is not a finite number"),
            std::string::npos)
      << r.output;
  fs::remove(bad);
}

}  // namespace
}  // namespace clever::test
