// End-to-end tests of what `clever run` reports (issue 20): --no-expect, expectations of a
// shortened run, the verdict as the last line, three significant digits, help text, and what
// `clever render` says about a directory that is not a run. demo_push is 12 s long; its
// expectations: base_forward_displacement_m gt 0.8 and odometry_final_error_m lt 0.05 need the
// whole run; operator_max_force_N lt 40 and the two no-contact user wrench bounds (running maxima)
// hold on any shorter one too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::RunClever;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSource = ::clever::test::kSourceDir;
const std::string kDemo = kSource + "/scenarios/demo_push.yaml";

class RunReport : public ::clever::test::TempDirTest {
 protected:
  RunReport() : TempDirTest("clever_report_e2e_") {}
};

std::string LastLine(const std::string& output) {
  std::istringstream in(output);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

TEST_F(RunReport, NoExpectSkipsEveryExpectationAndTheSummarySaysSo) {
  const auto r = RunClever("run " + kDemo + " --set duration_s=1 --no-expect --out " + Out("r"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("expect base_forward_displacement_m gt 0.800: skipped"));
  EXPECT_THAT(r.output, HasSubstr("5 expectations skipped: --no-expect"));
  EXPECT_EQ(LastLine(r.output), "PASSED");
  std::ifstream in(Out("r") + "/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(summary, HasSubstr("\"skipped_expectations\""));
  EXPECT_THAT(summary, HasSubstr("\"metric\": \"base_forward_displacement_m\""));
  EXPECT_THAT(summary, HasSubstr("\"skipped_reason\": \"--no-expect\""));
}

TEST_F(RunReport, AShortenedRunEvaluatesOnlyTheBoundsThatHoldOnAnyPartOfTheRun) {
  const auto r = RunClever("run " + kDemo + " --set duration_s=2 --out " + Out("r"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("expect operator_max_force_N lt 40.0: "));
  EXPECT_THAT(r.output, HasSubstr("expect base_forward_displacement_m gt 0.800: skipped"));
  EXPECT_THAT(r.output, HasSubstr("expect odometry_final_error_m lt 0.0500: skipped"));
  EXPECT_THAT(r.output, HasSubstr("2 expectations skipped: need the full 12.0 s run"));
}

TEST_F(RunReport, AShortenedRunFailsABoundItAlreadyBreaks) {
  // The first push ramps to 60 N by t = 4 s: the running maximum passes 40 N within the 4 s.
  const auto r = RunClever(
      "run " + kDemo + " --set duration_s=4 --set operator.segments.0.to_force_N=[0,60,0] --out " +
      Out("r"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("expect operator_max_force_N lt 40.0: "));
  EXPECT_THAT(r.output, HasSubstr("  FAILED"));
  EXPECT_EQ(LastLine(r.output), "FAILED");
}

TEST_F(RunReport, OverridingTheExpectationsSkipsNothing) {
  const auto r =
      RunClever("run " + kDemo + " --set duration_s=1 --set expect.0.value=100 --out " + Out("r"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("skipped")));
}

TEST_F(RunReport, TheVerdictComesAfterTheVideoAndPlotLinesAndNumbersHaveThreeDigits) {
  const auto r = RunClever("run " + kDemo + " --set duration_s=1 --out " + Out("r") + " --video " +
                           Out("r/v.mp4") + " --size 160x120 --plot");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(LastLine(r.output), "PASSED");
  const auto video = r.output.find("  video: ");
  const auto plots = r.output.find("  plots: ");
  EXPECT_NE(video, std::string::npos);
  EXPECT_NE(plots, std::string::npos);
  EXPECT_LT(video, r.output.find("PASSED"));
  EXPECT_LT(plots, r.output.find("PASSED"));
  EXPECT_THAT(r.output, HasSubstr("1.00 s simulated in "));
  EXPECT_THAT(r.output, HasSubstr("at 30.3 fps (a frame every 33 ticks of 1.00 ms"));
  EXPECT_THAT(r.output, Not(HasSubstr("-0.0")));
}

TEST_F(RunReport, RenderingADirectoryThatIsNoRunNamesTheRunThatMakesIt) {
  fs::create_directories(Out("demo_push"));
  const auto r = RunClever("render " + Out("demo_push") + " --frames " + Out("f"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("not a run directory"));
  EXPECT_THAT(r.output, HasSubstr("run the scenario first, e.g. `clever run "));
  EXPECT_THAT(r.output, HasSubstr("scenarios/demo_push.yaml --out " + Out("demo_push")));
  const auto missing = RunClever("render " + Out("nothing_here") + " --frames " + Out("f"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("no such run directory"));
  EXPECT_THAT(missing.output, HasSubstr("clever run FILE.yaml --out "));
}

TEST_F(RunReport, HelpTextHasNoCli11ArtefactsAndDescribesEachVideoOption) {
  const auto run = RunClever("run --help");
  EXPECT_THAT(run.output, HasSubstr("--no-expect"));
  EXPECT_THAT(run.output, Not(HasSubstr("{false}")));
  EXPECT_THAT(run.output, Not(HasSubstr("--plot,")));
  EXPECT_THAT(run.output, HasSubstr("render while simulating"));
  const auto render = RunClever("render --help");
  EXPECT_THAT(render.output, HasSubstr("write the replayed run as an H.264 MP4"));
  EXPECT_THAT(render.output, Not(HasSubstr("while running")));
  EXPECT_EQ(RunClever("run x.yaml --plot --no-plot").exit_code, 2);
}

}  // namespace
