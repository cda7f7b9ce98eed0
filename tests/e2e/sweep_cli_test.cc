// End-to-end tests of `clever sweep`: a small sweep of real runs, resume, a failing variant,
// SIGINT and rerun, --jobs 1 against --jobs 2, collect and the emitted scripts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "clever/core/directory_lock.h"
#include "clever/core/error.h"
#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;
using ::testing::HasSubstr;
using ::testing::Not;

/// results.csv without its last column (wall_time_s, the only one that differs between runs).
std::string WithoutWallTime(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

const std::string kSource = ::clever::test::kSourceDir;

class SweepCli : public ::clever::test::TempDirTest {
 protected:
  SweepCli() : TempDirTest("clever_sweep_e2e_") {}
  void SetUp() override {
    TempDirTest::SetUp();
    std::ofstream(dir_ / "base.yaml")
        << "model: " << kSource << "/models/clever.xml\nduration_s: 1\nseed: 3\n"
        << "sensors: {ft: {noise_force_N: 0.5}}\n"
        << "operator:\n  segments:\n"
        << "    - {start_s: 0.2, duration_s: 0.6, frame: platform, shape: constant, "
           "force_N: [0, 10, 0]}\n";
  }
  /// `clever sweep SWEEP --jobs 1 --out OUT` as a child process, its output in `log`; its pid.
  static pid_t StartSweep(const std::string& sweep, const std::string& log,
                          const std::string& out) {
    const pid_t pid = fork();
    if (pid == 0) {
      std::freopen(log.c_str(), "w", stdout);
      std::freopen(log.c_str(), "a", stderr);
      execl(CLEVER_EXE, CLEVER_EXE, "sweep", sweep.c_str(), "--jobs", "1", "--out", out.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }
  /// A 2 x 2 sweep (4 variants) of the base scenario; `noise` is the list of noise values.
  [[nodiscard]] std::string Sweep(const std::string& noise = "[0, 1]",
                                  const std::string& extra = "") const {
    std::string p = (dir_ / "small.sweep.yaml").string();
    std::ofstream(p) << "base: base.yaml\n"
                     << extra << "metrics: [operator_max_force_N, user_max_force_N]\n"
                     << "parameters:\n"
                     << "  - {key: operator.segments.0.force_N.1, values: [5, 15]}\n"
                     << "  - {key: sensors.ft.noise_force_N, values: " << noise << "}\n";
    return p;
  }
};

TEST_F(SweepCli, RunsEveryVariantIntoItsOwnDirectoryAndCollectsOneTable) {
  const auto r = RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("4 variants: 4 ran now, 0 already finished, 0 failed"));
  for (int i = 0; i < 4; ++i) {
    const fs::path v = dir_ / "s" / ("variant_000" + std::to_string(i));
    for (const char* f :
         {"variant.json", "summary.json", "trajectory.csv", "scenario.resolved.yaml", "log.txt"})
      EXPECT_TRUE(fs::exists(v / f)) << v / f;
  }
  EXPECT_THAT(ReadFile(dir_ / "s" / "variant_0003" / "scenario.resolved.yaml"),
              HasSubstr("noise_force_N: 1\n"));
  const std::string csv = ReadFile(dir_ / "s" / "results.csv");
  EXPECT_THAT(csv, HasSubstr("variant,operator.segments.0.force_N.1,sensors.ft.noise_force_N,"
                             "repeat,finished,complete,passed,operator_max_force_N,"
                             "user_max_force_N,wall_time_s\n"));
  EXPECT_THAT(csv, HasSubstr("\nvariant_0002,15,0,0,true,true,true,15.000000000000002,"));
  // collect on its own writes the same table.
  fs::remove(dir_ / "s" / "results.csv");
  const auto c = RunClever("sweep collect " + Out("s"));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(ReadFile(dir_ / "s" / "results.csv"), csv);
  EXPECT_THAT(ReadFile(dir_ / "s" / "results.json"), HasSubstr("\"sensors.ft.noise_force_N\": 1"));
}

TEST_F(SweepCli, ARerunSkipsCompleteVariantsAndRedoesTheRest) {
  ASSERT_EQ(RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s")).exit_code, 0);
  const fs::path kept = dir_ / "s" / "variant_0000" / "summary.json";
  const auto mtime = fs::last_write_time(kept);
  fs::remove(dir_ / "s" / "variant_0002" / "summary.json");  // as if it had not finished
  const auto r = RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 already finished, 1 to run"));
  EXPECT_THAT(r.output, HasSubstr("variant_0002 passed"));
  EXPECT_THAT(r.output, Not(HasSubstr("variant_0000 passed")));
  EXPECT_EQ(fs::last_write_time(kept), mtime);
  EXPECT_TRUE(fs::exists(dir_ / "s" / "variant_0002" / "summary.json"));
}

// Issue 18, results that look valid but are not: a corrupt summary.json kept the stale
// results.csv (collect stopped at it) and a resumed sweep counted the variant as done.
TEST_F(SweepCli, ACorruptSummaryIsNoResultCollectSaysSoAndTheRerunRedoesIt) {
  ASSERT_EQ(RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s")).exit_code, 0);
  const std::string good = ReadFile(dir_ / "s" / "results.csv");
  std::ofstream(dir_ / "s" / "variant_0001" / "summary.json") << "{\"complete\": tr";
  std::ofstream(dir_ / "s" / "variant_0003" / "summary.json")
      << "{\"complete\": 1, \"passed\": true}";
  const auto c = RunClever("sweep collect " + Out("s"));
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_THAT(c.output, HasSubstr("2 variants have an unreadable summary.json"));
  const std::string table = ReadFile(dir_ / "s" / "results.csv");
  EXPECT_NE(table, good);  // rewritten, not left stale
  EXPECT_THAT(table, HasSubstr("variant_0001,5,1,0,false,false,false,,,"));
  EXPECT_THAT(ReadFile(dir_ / "s" / "results.json"), HasSubstr("no boolean 'complete'"));
  const auto r = RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2 already finished, 2 to run"));
  EXPECT_EQ(WithoutWallTime(ReadFile(dir_ / "s" / "results.csv")), WithoutWallTime(good));
}

// Issue 18, outputs that belong to one run: a second sweep into the same directory is refused.
TEST_F(SweepCli, ASecondSweepIntoTheSameDirectoryExitsTwo) {
  fs::create_directories(dir_ / "s");
  const clever::DirectoryLock held((dir_ / "s").string(), "--out");
  const auto r = RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is writing there"));
  EXPECT_FALSE(fs::exists(dir_ / "s" / "sweep.json"));
}

// Issue 18, emitted scripts: a newline in a value split one variant's command line in two.
TEST_F(SweepCli, AValueWithANewlineExitsTwoNamingItsLineBeforeAnythingIsWritten) {
  const auto r =
      RunClever("sweep " + Sweep("[0, \"1\\n2\"]") + " --emit parallel --out " + Out("s"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("small.sweep.yaml:5: key 'parameters.1.values.1'"));
  EXPECT_THAT(r.output, HasSubstr("control character"));
  EXPECT_FALSE(fs::exists(dir_ / "s"));
}

TEST_F(SweepCli, AFailingVariantIsReportedWithItsErrorAndTheOthersFinish) {
  // A noise of 1000 N is beyond the key's bound of 100: that run exits 2.
  const auto r = RunClever("sweep " + Sweep("[0, 1000]") + " --jobs 2 --out " + Out("s"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("variant_0001: FAILED: exit 2: error: --set "
                                  "sensors.ft.noise_force_N=1000"));
  EXPECT_THAT(r.output, HasSubstr("out of range"));
  EXPECT_THAT(r.output, HasSubstr("4 variants: 4 ran now"));
  EXPECT_THAT(r.output, HasSubstr("2 failed"));
  EXPECT_TRUE(fs::exists(dir_ / "s" / "variant_0000" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "s" / "variant_0002" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "s" / "variant_0003" / "summary.json"));
  EXPECT_THAT(ReadFile(dir_ / "s" / "variant_0003" / "log.txt"), HasSubstr("out of range"));
  const std::string csv = ReadFile(dir_ / "s" / "results.csv");
  EXPECT_THAT(csv, HasSubstr("\nvariant_0003,15,1000,0,false,false,false,,,\n"));
  EXPECT_EQ(RunClever("sweep collect " + Out("s")).exit_code, 1);
}

TEST_F(SweepCli, SigintStopsCleanlyAndTheRerunCompletesOnlyWhatIsMissing) {
  // Longer runs (60 s simulated, about 2 s of wall time), one at a time, so that the interrupt
  // falls inside variant_0001.
  const std::string sweep = Sweep("[0, 1]", "set: [duration_s=60]\n");
  const std::string log = Out("first.log");
  const pid_t pid = StartSweep(sweep, log, Out("s"));
  ASSERT_GE(pid, 0);
  const fs::path first = dir_ / "s" / "variant_0000" / "summary.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(first)) << ReadFile(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // variant_0001 is running
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << ReadFile(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << ReadFile(log);
  const std::string out = ReadFile(log);
  EXPECT_THAT(out, HasSubstr("interrupted"));
  EXPECT_FALSE(fs::exists(dir_ / "s" / "variant_0001" / "summary.json")) << out;
  EXPECT_FALSE(fs::exists(dir_ / "s" / "variant_0003" / "summary.json")) << out;

  const auto mtime = fs::last_write_time(first);
  const auto r = RunClever("sweep " + sweep + " --jobs 2 --out " + Out("s"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 already finished, 3 to run"));
  EXPECT_EQ(fs::last_write_time(first), mtime);
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(fs::exists(dir_ / "s" / ("variant_000" + std::to_string(i)) / "summary.json"));
}

// Issue 18, emitted scripts and processes: a sweep killed outright (SIGKILL: nothing to forward)
// left its running variant orphaned, still writing into the sweep's directory.
TEST_F(SweepCli, ASweepKilledOutrightTakesItsRunningVariantWithIt) {
  const std::string sweep = Sweep("[0, 1]", "set: [duration_s=600]\n");  // minutes per variant
  const std::string log = Out("killed.log");
  const pid_t pid = StartSweep(sweep, log, Out("s"));
  ASSERT_GE(pid, 0);
  // The variant's run holds its directory's lock (with its pid) while it runs.
  const fs::path variant = dir_ / "s" / "variant_0000";
  const auto running = [&] {
    try {
      const clever::DirectoryLock probe(variant.string(), "--out");
      return false;
    } catch (const clever::InputError&) {
      return true;
    }
  };
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!(fs::exists(variant / ".clever.lock") && running()) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(running()) << ReadFile(log);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(running()) << "the variant's run outlived its sweep";
  EXPECT_FALSE(fs::exists(variant / "summary.json"));
}

TEST_F(SweepCli, OneAndTwoJobsCollectIdenticalResults) {
  ASSERT_EQ(RunClever("sweep " + Sweep() + " --jobs 1 --out " + Out("j1")).exit_code, 0);
  ASSERT_EQ(RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("j2")).exit_code, 0);
  const std::string a = WithoutWallTime(ReadFile(dir_ / "j1" / "results.csv"));
  EXPECT_EQ(a, WithoutWallTime(ReadFile(dir_ / "j2" / "results.csv")));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 5);
  EXPECT_EQ(ReadFile(dir_ / "j1" / "variant_0001" / "trajectory.csv"),
            ReadFile(dir_ / "j2" / "variant_0001" / "trajectory.csv"));
}

TEST_F(SweepCli, BadSweepFileExitsTwoWithFileLineAndKey) {
  const std::string p = (dir_ / "bad.yaml").string();
  std::ofstream(p) << "base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [4]}\n"
                   << "repats: 2\n";
  const auto r = RunClever("sweep " + p + " --out " + Out("s"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(p + ":4: key 'repats': unknown key (did you mean 'repeats'?)"));
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  const auto c = RunClever("sweep collect " + Out("nothing"));
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_THAT(c.output, HasSubstr("not a sweep directory"));
}

TEST_F(SweepCli, AMisspelledMetricExitsTwoBeforeAnyVariantRuns) {
  // In the sweep's metrics: list ...
  const std::string metrics = (dir_ / "metrics.yaml").string();
  std::ofstream(metrics) << "base: base.yaml\nmetrics: [user_max_forse_N]\n"
                         << "parameters:\n  - {key: control.f_c_hz, values: [4]}\n";
  auto r = RunClever("sweep " + metrics + " --out " + Out("m"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key 'metrics.0': 'user_max_forse_N' is not a metric (did you "
                                  "mean 'user_max_force_N'?)"));
  EXPECT_FALSE(fs::exists(dir_ / "m"));
  // ... and in the base scenario's expect:.
  std::ofstream(dir_ / "base.yaml", std::ios::app)
      << "expect:\n  - {metric: operator_max_forse_N, op: lt, value: 100}\n";
  r = RunClever("sweep " + Sweep() + " --out " + Out("e"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("base.yaml:9: key 'expect.0.metric'"));
  EXPECT_THAT(r.output, HasSubstr("did you mean 'operator_max_force_N'?"));
  EXPECT_FALSE(fs::exists(dir_ / "e"));
}

TEST_F(SweepCli, EmitWritesTheSameCommandLinesForSlurmAndParallel) {
  const auto r = RunClever("sweep " + Sweep() + " --emit slurm --jobs 2 --out " + Out("s"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string sbatch = ReadFile(dir_ / "s" / "sweep.sbatch");
  EXPECT_THAT(sbatch, HasSubstr("#SBATCH --array=0-3%2\n"));
  EXPECT_THAT(sbatch, HasSubstr("%A_%a.out"));
  const std::string jobs = ReadFile(dir_ / "s" / "jobs.txt");
  EXPECT_THAT(
      jobs, HasSubstr(std::string(" run ") + (dir_ / "base.yaml").string() + " --out " + Out("s") +
                      "/variant_0003 --quiet --no-video --no-plot --set "
                      "operator.segments.0.force_N.1=15 --set "
                      "sensors.ft.noise_force_N=1\n"));
  EXPECT_FALSE(fs::exists(dir_ / "s" / "variant_0000" / "summary.json"));  // nothing ran
  // The job list runs as is, and collect works on its outputs.
  ASSERT_EQ(std::system(("bash -e " + Out("s") + "/jobs.txt > /dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("local")).exit_code, 0);
  ASSERT_EQ(RunClever("sweep collect " + Out("s")).exit_code, 0);
  EXPECT_EQ(WithoutWallTime(ReadFile(dir_ / "s" / "results.csv")),
            WithoutWallTime(ReadFile(dir_ / "local" / "results.csv")));
  const auto p = RunClever("sweep " + Sweep() + " --emit parallel --out " + Out("p"));
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_THAT(p.output, HasSubstr("parallel --jobs"));
}

TEST_F(SweepCli, CollectPlotsAMetricOverOneOrTwoParameters) {
  ASSERT_EQ(RunClever("sweep " + Sweep() + " --jobs 2 --out " + Out("s")).exit_code, 0);
  auto r = RunClever("sweep collect " + Out("s") +
                     " --plot operator_max_force_N --x operator.segments.0.force_N.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(
      fs::exists(dir_ / "s" / "plot_operator_max_force_N_over_operator.segments.0.force_N.1.png"));
  r = RunClever("sweep collect " + Out("s") +
                " --plot user_max_force_N --x operator.segments.0.force_N.1 --y "
                "sensors.ft.noise_force_N --plot-out " +
                Out("heat.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "heat.png"));
  r = RunClever("sweep collect " + Out("s") +
                " --plot user_max_forc_N --x sensors.ft.noise_force_N");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("did you mean 'user_max_force_N'"));
}

}  // namespace
