// The lead scenarios (issue 6) make their own plots and video: `clever run` with nothing but the
// scenario file writes plot_xy/plot_wrench/plot_kappa and video.mp4 into the run directory.
// Shortened to 2 s and 160x120 here; the full runs are the scenario tests (scenario.<name>).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "cli_util.h"

namespace {

using ::clever::test::kSourceDir;
using ::clever::test::RunClever;
using ::clever::test::Shell;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

class LeadOutputs : public ::clever::test::TempDirTest,
                    public ::testing::WithParamInterface<const char*> {
 protected:
  LeadOutputs() : TempDirTest("clever_lead_outputs_") {}
};

TEST_P(LeadOutputs, ARunOfTheScenarioWritesItsPlotsAndATopCameraVideo) {
  const std::string scenario = std::string(kSourceDir) + "/scenarios/" + GetParam() + ".yaml";
  const auto r = RunClever("run " + scenario + " --out " + Out("run") +
                           " --set duration_s=2 --set expect=[] --size 160x120");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"plot_xy.png", "plot_wrench.png", "plot_kappa.png", "plot_xy.svg"}) {
    EXPECT_TRUE(fs::exists(dir_ / "run" / name)) << name;
  }
  const auto probe = Shell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
      Out("run/video.mp4") + "'");
  EXPECT_EQ(probe.output, "h264,160,120,61\n");  // ticks 0, 33, ..., 1980 of 2000
  EXPECT_THAT(r.output, HasSubstr("plots: "));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, LeadOutputs,
                         ::testing::Values("guidance_lead_across_hall", "guidance_lead_10kg"));

}  // namespace
