// End-to-end tests of the `clever` executable: exit codes, outputs, determinism, golden
// trajectories and the message of every bad-input class.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/directory_lock.h"
#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;
using ::testing::HasSubstr;

const std::string kSource = ::clever::test::kSourceDir;
const std::string kDemo = kSource + "/scenarios/demo_push.yaml";

class Cli : public ::clever::test::TempDirTest {
 protected:
  Cli() : TempDirTest("clever_e2e_") {}
  [[nodiscard]] std::string WriteScenario(const std::string& body) const {
    std::string path = Out("s.yaml");
    std::ofstream(path) << body;
    return path;
  }
};

TEST_F(Cli, RunWritesCompleteOutputsAndExitsZeroWhenExpectationsHold) {
  const auto r =
      RunClever("run " + kDemo + " --set duration_s=3 --set expect=[] --out " + Out("run"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"trajectory.csv", "summary.json", "scenario.resolved.yaml", "state.bin"}) {
    EXPECT_TRUE(fs::exists(dir_ / "run" / f)) << f;
  }
  for (const auto& e : fs::directory_iterator(dir_ / "run")) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
  const std::string summary = ReadFile(dir_ / "run" / "summary.json");
  EXPECT_THAT(summary, HasSubstr("\"complete\": true"));
  EXPECT_THAT(summary, HasSubstr("\"passed\": true"));
  // 3 s at 4 Hz: the initial row plus 12 control ticks, plus the header.
  const std::string traj = ReadFile(dir_ / "run" / "trajectory.csv");
  EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n'), 14);
  EXPECT_EQ(traj.rfind("t,base_x,base_y,base_yaw,base_true_x", 0), 0u);
}

TEST_F(Cli, TheSameScenarioAndSeedGiveByteIdenticalTrajectories) {
  ASSERT_EQ(RunClever("run " + kDemo + " --set duration_s=4 --out " + Out("a")).exit_code, 0);
  ASSERT_EQ(RunClever("run " + kDemo + " --set duration_s=4 --out " + Out("b")).exit_code, 0);
  const std::string a = ReadFile(dir_ / "a" / "trajectory.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, ReadFile(dir_ / "b" / "trajectory.csv"));
  // A different seed changes the noise, so the trajectory differs.
  ASSERT_EQ(
      RunClever("run " + kDemo + " --set duration_s=4 --set seed=99 --out " + Out("c")).exit_code,
      0);
  EXPECT_NE(a, ReadFile(dir_ / "c" / "trajectory.csv"));
}

TEST_F(Cli, TheResolvedScenarioReproducesTheRun) {
  ASSERT_EQ(RunClever("run " + kDemo + " --set duration_s=2 --set seed=5 --set expect=[] --out " +
                      Out("a"))
                .exit_code,
            0);
  // Issue 18, paths: the resolved file runs where it was written (its model path is absolute).
  const auto r =
      RunClever("run " + (dir_ / "a" / "scenario.resolved.yaml").string() + " --out " + Out("b"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(dir_ / "a" / "trajectory.csv"), ReadFile(dir_ / "b" / "trajectory.csv"));
}

TEST_F(Cli, AFailedExpectationExitsOneAndSaysWhich) {
  const auto r = RunClever("run " + kDemo + " --set duration_s=2 --set expect.0.value=100 --out " +
                           Out("run"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("base_forward_displacement_m gt 100"));
  EXPECT_THAT(r.output, HasSubstr("FAILED"));
}

// A path component longer than the file system allows (255 bytes on ext4) made std::filesystem
// throw out of `sweep collect` and `render` (exit 1, the library's text): such a path is bad input.
TEST_F(Cli, APathTheFileSystemCannotUseOnTheCommandLineExitsTwoNamingIt) {
  const std::string too_long = Out(std::string(300, 'a'));
  std::string run_args = "run " + kDemo;
  run_args += " --set duration_s=1 --out ";
  run_args += too_long;
  run_args += "/r";
  for (const std::string& args : {"sweep collect " + too_long, run_args}) {
    const auto r = RunClever(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(std::string(300, 'a'))) << args;
  }
}

TEST_F(Cli, AnUnknownMetricIsBadInputBeforeTheRun) {
  const auto r = RunClever("run " + kDemo +
                           " --set duration_s=1 --set expect.0.metric=no_such --out " + Out("r"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--set expect.0.metric=no_such: key 'expect.0.metric': "
                                  "'no_such' is not a metric"));
  EXPECT_FALSE(fs::exists(dir_ / "r" / "summary.json")) << "bad input must not leave outputs";
}

TEST_F(Cli, AMisspelledMetricExitsTwoWithLineAndDidYouMeanInEveryCommand) {
  const auto path = WriteScenario("model: " + kSource +
                                  "/models/clever.xml\nduration_s: 1\nexpect:\n"
                                  "  - {metric: base_displacment_m, op: lt, value: 1}\n");
  for (const std::string& command :
       {"validate " + path, "run " + path + " --out " + Out("r"),
        "check " + path + " --golden " + Out("none.csv") + " --update --out " + Out("c")}) {
    const auto r = RunClever(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr("s.yaml:4: key 'expect.0.metric'")) << command;
    EXPECT_THAT(r.output, HasSubstr("did you mean 'base_displacement_m'?")) << command;
  }
  EXPECT_FALSE(fs::exists(dir_ / "r" / "summary.json"));
  EXPECT_FALSE(fs::exists(Out("none.csv")));
}

TEST_F(Cli, AnUnstableRunExitsOneNamesTimeAndCauseAndLeavesNoCompleteTrajectory) {
  const auto r =
      RunClever("run " + kDemo + " --set stability.max_kinetic_energy_J=0.5 --out " + Out("run"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("physics became unstable at t = "));
  EXPECT_THAT(r.output, HasSubstr("energy blow-up"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "trajectory.partial.csv"));
  EXPECT_THAT(ReadFile(dir_ / "run" / "summary.json"), HasSubstr("\"complete\": false"));
}

TEST_F(Cli, ValidateAcceptsTheShippedScenarios) {
  for (const auto& e : fs::directory_iterator(kSource + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const auto r = RunClever("validate " + e.path().string());
    EXPECT_EQ(r.exit_code, 0) << e.path() << "\n" << r.output;
  }
}

TEST_F(Cli, MalformedYamlExitsTwoWithFileAndLine) {
  const auto path = WriteScenario("duration_s: 2\ncontrol: {f_c_hz: 4\n");
  const auto r = RunClever("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("s.yaml:"));
  EXPECT_THAT(r.output, HasSubstr("malformed YAML"));
}

TEST_F(Cli, UnknownKeyExitsTwoWithDidYouMean) {
  const auto path = WriteScenario("model: " + kSource + "/models/clever.xml\nduraton_s: 2\n");
  const auto r = RunClever("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("s.yaml:2"));
  EXPECT_THAT(r.output, HasSubstr("did you mean 'duration_s'"));
}

TEST_F(Cli, OutOfRangeValueExitsTwo) {
  const auto path =
      WriteScenario("model: " + kSource + "/models/clever.xml\ncontrol:\n  f_c_hz: 0\n");
  const auto r = RunClever("run " + path + " --out " + Out("r"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("control.f_c_hz"));
  EXPECT_THAT(r.output, HasSubstr("out of range"));
  EXPECT_FALSE(fs::exists(dir_ / "r" / "summary.json")) << "bad input must not leave outputs";
}

TEST_F(Cli, MissingScenarioFileExitsTwo) {
  const auto r = RunClever("run " + Out("nothere.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("nothere.yaml"));
}

TEST_F(Cli, BadMjcfExitsTwoWithMujocosMessage) {
  std::ofstream(Out("bad.xml"))
      << "<mujoco><worldbody><geom type=\"sphere\" size=\"oops\"/></worldbody></mujoco>\n";
  const auto path = WriteScenario("model: bad.xml\n");
  const auto r = RunClever("run " + path + " --out " + Out("r"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.xml"));
  EXPECT_THAT(r.output, HasSubstr("bad MJCF"));
}

TEST_F(Cli, AModelWithoutTheRobotsNamesExitsTwoNamingTheMissingName) {
  std::ofstream(Out("norobot.xml"))
      << "<mujoco><worldbody><geom type=\"plane\" size=\"1 1 .1\"/></worldbody></mujoco>\n";
  const auto path = WriteScenario("model: norobot.xml\n");
  const auto r = RunClever("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("has no body named 'base'"));
}

TEST_F(Cli, MalformedSetExitsTwo) {
  const auto r = RunClever("run " + kDemo + " --set duration_s");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("expected key.path=value"));
}

TEST_F(Cli, UnknownCommandLineOptionExitsTwo) {
  const auto r = RunClever("run " + kDemo + " --no-such-flag");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(Cli, VersionPrintsTheVersionAndMujocos) {
  const auto r = RunClever("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("clever 0."));
  EXPECT_THAT(r.output, HasSubstr("MuJoCo 2.2"));
}

TEST_F(Cli, EachCommandHasHelp) {
  for (const char* c : {"run", "validate", "check", "schema"}) {
    const auto r = RunClever(std::string(c) + " --help");
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_THAT(r.output, HasSubstr("Usage")) << c;
  }
}

TEST_F(Cli, CheckPassesAgainstTheShippedGoldenTrajectory) {
  const auto r = RunClever("check " + kDemo + " --golden " + kSource +
                           "/tests/golden/demo_push.csv --out " + Out("c"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("trajectory matches"));
}

TEST_F(Cli, CheckReportsTheFirstTimeAndColumnOfDivergence) {
  // A golden file with one value changed at the fifth row (t = 1 s) in column base_true_x.
  std::ifstream in(kSource + "/tests/golden/demo_push.csv");
  std::ofstream out(Out("golden.csv"));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (n == 5) {
      std::stringstream ss(line);
      std::string cell, rebuilt;
      int col = 0;
      while (std::getline(ss, cell, ',')) {
        if (col == 4) cell = "123";
        rebuilt += (col ? "," : "") + cell;
        ++col;
      }
      line = rebuilt;
    }
    out << line << "\n";
    ++n;
  }
  out.close();
  const auto r =
      RunClever("check " + kDemo + " --golden " + Out("golden.csv") + " --out " + Out("c"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("first divergence: t = 1 s, column base_true_x"));
}

TEST_F(Cli, CheckRejectsAToleranceForAnUnknownColumn) {
  const auto r = RunClever("check " + kDemo + " --golden " + kSource +
                           "/tests/golden/demo_push.csv --tol base_xx=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("did you mean 'base_x'"));
}

// Issue 18, outputs that belong to one run: a second writer of the same --out is refused before it
// touches anything (here the test holds the directory's lock, as a running `clever run` would).
TEST_F(Cli, ASecondRunIntoTheSameOutputDirectoryExitsTwoAndLeavesTheFirstRunsFiles) {
  const auto first = RunClever(
      "run " + kDemo + " --set duration_s=0.5 --set expect=[] --no-plot --out " + Out("run"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string trajectory = ReadFile(dir_ / "run" / "trajectory.csv");
  {
    const clever::DirectoryLock held((dir_ / "run").string(), "--out");
    const auto second = RunClever(
        "run " + kDemo + " --set duration_s=1 --set expect=[] --no-plot --out " + Out("run"));
    EXPECT_EQ(second.exit_code, 2) << second.output;
    EXPECT_THAT(second.output, HasSubstr("another clever process (pid " +
                                         std::to_string(::getpid()) + ") is writing there"));
  }
  EXPECT_EQ(ReadFile(dir_ / "run" / "trajectory.csv"), trajectory);
  EXPECT_TRUE(fs::exists(dir_ / "run" / "summary.json"));
}

// Issue 18, paths: a name with a path in it would put runs/NAME anywhere.
TEST_F(Cli, AScenarioNameThatIsAPathExitsTwoNamingTheKey) {
  const auto r =
      RunClever("run " + kDemo + " --set duration_s=0.5 --no-plot --set name=../../escaped");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key 'name': expected a plain name for the run's directory"));
  const std::string file = WriteScenario("name: /tmp/escaped\nmodel: " + kSource +
                                         "/models/clever.xml\nduration_s: 0.5\n");
  const auto f = RunClever("validate " + file);
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_THAT(f.output, HasSubstr(file + ":1"));
  EXPECT_THAT(f.output, HasSubstr("path separator"));
}

// Issue 18, inputs of the wrong kind: --out on a file, --video on a directory (which was removed
// when empty).
TEST_F(Cli, AnOutputThatIsTheWrongKindOfFileExitsTwoAndIsLeftAlone) {
  std::ofstream(Out("a_file")) << "keep me";
  const auto out =
      RunClever("run " + kDemo + " --set duration_s=0.5 --no-plot --out " + Out("a_file"));
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_THAT(out.output, HasSubstr("--out: " + Out("a_file") + ": exists and is not a directory"));
  EXPECT_EQ(ReadFile(dir_ / "a_file"), "keep me");
  fs::create_directories(dir_ / "empty_dir");
  const auto video = RunClever("run " + kDemo + " --set duration_s=0.5 --no-plot --out " +
                               Out("run") + " --video " + Out("empty_dir"));
  EXPECT_EQ(video.exit_code, 2) << video.output;
  EXPECT_THAT(video.output, HasSubstr("is a directory; give the video's file name"));
  EXPECT_TRUE(fs::is_directory(dir_ / "empty_dir"));
}

// Issue 18, unclear messages: NaN and infinity given to a number option (an unset --fps is NaN
// inside, so a given "nan" was taken for "not given"), and a tolerance without its column.
TEST_F(Cli, ANonFiniteNumberOnTheCommandLineExitsTwoNamingTheOption) {
  const std::string run = "run " + kDemo + " --set duration_s=0.3 --no-plot --out " + Out("run");
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {run + " --video " + Out("v.mp4") + " --fps nan", "--fps"},
           {run + " --frames " + Out("f") + " --every inf", "--every"},
           {"scan " + kSource + "/models/scenes/factory_hall.xml --out " + Out("scan") +
                " --resolution-deg nan",
            "--resolution-deg"}}) {
    const auto r = RunClever(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(option + ": expected a finite number")) << args;
  }
  const std::string check =
      "check " + kDemo + " --golden " + kSource + "/tests/golden/demo_push.csv";
  auto r = RunClever(check + " --tol =1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--tol =1: no column name before '='"));
  r = RunClever(check + " --tol base_x=inf");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("expected a finite non-negative number"));
}

// Issue 18, results that look valid but are not: the last write of a run failing (a full disk; here
// the summary's temporary name is taken by a directory) left a trajectory.csv without a summary.
// Now every file is written in full before any is renamed: nothing of the run's results is there.
TEST_F(Cli, ARunWhoseLastWriteFailsLeavesNeitherTrajectoryNorSummary) {
  fs::create_directories(dir_ / "run" / "summary.json.tmp" / "occupied");
  const auto r = RunClever("run " + kDemo + " --set duration_s=0.5 --no-plot --out " + Out("run"));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("summary.json.tmp: cannot open for writing"));
  for (const char* f : {"trajectory.csv", "trajectory.csv.tmp", "trajectory.partial.csv",
                        "summary.json", "state.bin", "state.bin.partial"}) {
    EXPECT_FALSE(fs::exists(dir_ / "run" / f)) << f;
  }
}

}  // namespace
