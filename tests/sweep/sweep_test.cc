// Sweep files, variant generation, plans and emitted scripts (no runs: see tests/e2e).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "clever/core/error.h"
#include "clever/sweep/collect.h"
#include "clever/sweep/sweep_plan.h"
#include "clever/sweep/sweep_spec.h"
#include "clever/sweep/variants.h"

namespace clever::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kSource = CLEVER_SOURCE_DIR;

class SweepFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("clever_sweep_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "base.yaml")
        << "model: " << kSource << "/models/clever.xml\nduration_s: 1\nseed: 40\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& body) const {
    const std::string p = (dir_ / "s.sweep.yaml").string();
    std::ofstream(p) << body;
    return p;
  }
  /// The InputError message of loading `body` (and making its plan); "" when it loads.
  std::string ErrorOf(const std::string& body) const {
    try {
      MakePlan(Write(body), (dir_ / "out").string(), "/bin/true");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

std::vector<double> Column(const std::vector<std::vector<std::string>>& points, std::size_t j) {
  std::vector<double> out;
  for (const auto& p : points) out.push_back(std::stod(p[j]));
  return out;
}

TEST_F(SweepFiles, GridIsTheCartesianProductWithTheLastParameterFastest) {
  const auto spec = LoadSweepSpec(
      Write("base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [2, 4]}\n"
            "  - {key: sensors.ft.noise_force_N, grid: {from: 0, to: 1, count: 3}}\n"));
  const auto pts = GeneratePoints(spec);
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_THAT(pts[0], ElementsAre("2", "0"));
  EXPECT_THAT(pts[1], ElementsAre("2", "0.5"));
  EXPECT_THAT(pts[2], ElementsAre("2", "1"));
  EXPECT_THAT(pts[3], ElementsAre("4", "0"));
  EXPECT_THAT(pts[5], ElementsAre("4", "1"));
  EXPECT_EQ(spec.name, "s");
  EXPECT_EQ(spec.base_path, (dir_ / "base.yaml").string());
}

TEST_F(SweepFiles, GridEndsAreExactAndValuesRoundTrip) {
  const auto spec =
      LoadSweepSpec(Write("base: base.yaml\nparameters:\n  - {key: duration_s, grid: {from: 0.1, "
                          "to: 0.7, count: 7}}\n"));
  const auto pts = GeneratePoints(spec);
  ASSERT_EQ(pts.size(), 7u);
  EXPECT_EQ(pts.front()[0], "0.1");
  EXPECT_EQ(pts.back()[0], "0.7");
  for (const auto& p : pts) EXPECT_LE(p[0].size(), 20u) << p[0];  // shortest round-trip text
}

TEST_F(SweepFiles, ListValuesArePassedOnAsWritten) {
  const auto spec = LoadSweepSpec(
      Write("base: base.yaml\nparameters:\n  - {key: control.mode, values: [hold, guidance]}\n"));
  const auto v = GenerateVariants(spec, 40);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].name, "variant_0001");
  EXPECT_THAT(v[1].sets, ElementsAre("control.mode=guidance"));
}

TEST_F(SweepFiles, RepeatsSetTheSeedFromTheBaseSeed) {
  const auto plan = MakePlan(Write("base: base.yaml\nrepeats: 3\nset: [duration_s=0.5]\n"
                                   "parameters:\n  - {key: control.f_c_hz, values: [2, 4]}\n"),
                             (dir_ / "out").string(), "/bin/true");
  ASSERT_EQ(plan.variants.size(), 6u);
  EXPECT_THAT(plan.variants[0].sets, ElementsAre("duration_s=0.5", "control.f_c_hz=2", "seed=40"));
  EXPECT_THAT(plan.variants[2].sets, ElementsAre("duration_s=0.5", "control.f_c_hz=2", "seed=42"));
  EXPECT_THAT(plan.variants[3].sets, ElementsAre("duration_s=0.5", "control.f_c_hz=4", "seed=40"));
  EXPECT_EQ(plan.variants[4].repeat, 1);
  EXPECT_EQ(plan.variants[4].point, 1);
}

TEST_F(SweepFiles, TheScenarioCheckRunsOnTheBaseAndEveryParameterLoadBeforeAnythingRuns) {
  // The CLI passes runner::CheckExpectationMetrics; here a check that records the f_c_hz it saw.
  std::vector<double> seen;
  const auto plan =
      MakePlan(Write("base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [2, 5]}\n"),
               (dir_ / "out").string(), "/bin/true",
               [&](const scenario::Scenario& s) { seen.push_back(s.control.f_c_hz); });
  // The base (default 4 Hz), then the base with the parameter's first value.
  EXPECT_THAT(seen, ElementsAre(4.0, 2.0));
  EXPECT_EQ(plan.variants.size(), 2u);
  // A failing check fails the plan, located at the parameter's line.
  bool first = true;
  try {
    (void)MakePlan(
        Write("base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [2, 5]}\n"),
        (dir_ / "out").string(), "/bin/true", [&](const scenario::Scenario&) {
          if (!first) throw InputError("base.yaml", 9, "expect.0.metric", "'x' is not a metric");
          first = false;
        });
    ADD_FAILURE() << "the check's error was lost";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.sweep.yaml:3"));
    EXPECT_THAT(e.what(), HasSubstr("'x' is not a metric"));
  }
}

TEST_F(SweepFiles, RandomSamplesAreReproducibleBySeedAndWithinTheirRanges) {
  const std::string body =
      "base: base.yaml\nsampling: random\nsamples: 200\nseed: SEED\nparameters:\n"
      "  - {key: sensors.ft.noise_force_N, uniform: {low: 0.5, high: 2}}\n"
      "  - {key: initial.base_x_m, normal: {mean: 1, std: 0.1}}\n"
      "  - {key: control.mode, values: [hold, guidance, shunting]}\n";
  auto with_seed = [&](const std::string& seed) {
    std::string b = body;
    b.replace(b.find("SEED"), 4, seed);
    return GeneratePoints(LoadSweepSpec(Write(b)));
  };
  const auto a = with_seed("3"), b = with_seed("3"), c = with_seed("4");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  const auto u = Column(a, 0), n = Column(a, 1);
  for (double x : u) {
    EXPECT_GE(x, 0.5);
    EXPECT_LT(x, 2);
  }
  double mean = 0;
  for (double x : n) mean += x / static_cast<double>(n.size());
  // Standard error of the mean: 0.1 / sqrt(200) = 0.007; allow 4 of them.
  EXPECT_NEAR(mean, 1.0, 0.03);
  std::set<std::string> modes;
  for (const auto& p : a) modes.insert(p[2]);
  EXPECT_EQ(modes.size(), 3u);
}

TEST_F(SweepFiles, LatinHypercubeHasOneSamplePerStratumPerParameter) {
  constexpr int kN = 50;
  const auto spec = LoadSweepSpec(
      Write("base: base.yaml\nsampling: latin_hypercube\nsamples: 50\nseed: 11\nparameters:\n"
            "  - {key: sensors.ft.noise_force_N, uniform: {low: 0, high: 5}}\n"
            "  - {key: initial.base_y_m, uniform: {low: -1, high: 1}}\n"
            "  - {key: initial.base_x_m, normal: {mean: 0, std: 1}}\n"));
  const auto pts = GeneratePoints(spec);
  ASSERT_EQ(pts.size(), static_cast<std::size_t>(kN));
  auto strata = [&](const std::vector<double>& u01) {
    std::set<int> s;
    for (double u : u01) s.insert(static_cast<int>(std::floor(u * kN)));
    return s;
  };
  std::vector<double> u0, u1, u2;
  for (double x : Column(pts, 0)) u0.push_back(x / 5);
  for (double x : Column(pts, 1)) u1.push_back((x + 1) / 2);
  // The normal parameter's strata are equal-probability: map back through the normal CDF.
  for (double x : Column(pts, 2)) u2.push_back(0.5 * std::erfc(-x / std::sqrt(2.0)));
  EXPECT_EQ(strata(u0).size(), static_cast<std::size_t>(kN));
  EXPECT_EQ(strata(u1).size(), static_cast<std::size_t>(kN));
  EXPECT_EQ(strata(u2).size(), static_cast<std::size_t>(kN));
  EXPECT_EQ(*strata(u0).begin(), 0);
  EXPECT_EQ(*strata(u0).rbegin(), kN - 1);
}

TEST(InverseNormalCdf, MatchesKnownQuantiles) {
  EXPECT_NEAR(InverseNormalCdf(0.5), 0.0, 1e-15);
  EXPECT_NEAR(InverseNormalCdf(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(InverseNormalCdf(0.001), -3.090232306167814, 1e-12);
  // 1 - 1e-10 is itself off by ~1e-17 (a relative 1e-7 of the tail): the quantile can be no closer.
  EXPECT_NEAR(InverseNormalCdf(1 - 1e-10), 6.361340902404056, 1e-7);
}

TEST(VariantName, HasFourDigitsUntilTenThousandVariants) {
  EXPECT_EQ(VariantName(7, 40), "variant_0007");
  EXPECT_EQ(VariantName(7, 10000), "variant_0007");
  EXPECT_EQ(VariantName(7, 10001), "variant_00007");
}

TEST_F(SweepFiles, BadSweepFilesNameFileLineAndKey) {
  const std::string f = (dir_ / "s.sweep.yaml").string();
  EXPECT_THAT(ErrorOf("base: base.yaml\nparamters: []\n"),
              HasSubstr(f + ":2: key 'paramters': unknown key (did you mean 'parameters'?)"));
  EXPECT_THAT(ErrorOf("base: base.yaml\nparameters:\n  - {key: duration_s, valuse: [1]}\n"),
              HasSubstr(f + ":3: key 'parameters.0.valuse': unknown key (did you mean 'values'?)"));
  EXPECT_THAT(
      ErrorOf("base: base.yaml\nparameters:\n  - {key: duration_s, grid: {from: 0, to: 1}}\n"),
      HasSubstr(f + ":3: key 'parameters.0.grid.count': 'count' is required"));
  EXPECT_THAT(
      ErrorOf("base: base.yaml\nparameters:\n  - {key: duration_s}\n"),
      HasSubstr(f + ":3: key 'parameters.0': give exactly one of values, grid, uniform, normal"));
  EXPECT_THAT(
      ErrorOf("base: base.yaml\nparameters:\n  - {key: duration_s, uniform: {low: 0, high: 1}}\n"),
      HasSubstr("key 'parameters.0': a distribution needs sampling: random or latin_hypercube"));
  EXPECT_THAT(ErrorOf("base: base.yaml\nsampling: latin_hypercub\nparameters:\n"
                      "  - {key: duration_s, values: [1]}\n"),
              HasSubstr(f + ":2: key 'sampling': 'latin_hypercub' is not one of: grid, random, "
                            "latin_hypercube (did you mean 'latin_hypercube'?)"));
  EXPECT_THAT(ErrorOf("base: base.yaml\nsampling: random\nparameters:\n"
                      "  - {key: duration_s, values: [1]}\n"),
              HasSubstr("key 'samples': random and latin_hypercube need samples: N"));
  EXPECT_THAT(ErrorOf("base: base.yaml\nrepeats: 0\nparameters:\n  - {key: seed, values: [1]}\n"),
              HasSubstr(f + ":2: key 'repeats': value 0 is out of range"));
  EXPECT_THAT(ErrorOf("base: missing.yaml\nparameters:\n  - {key: duration_s, values: [1]}\n"),
              HasSubstr(f + ":1: key 'base': base scenario"));
  EXPECT_THAT(ErrorOf("parameters:\n  - {key: duration_s, values: [1]}\n"),
              HasSubstr("key 'base': the base scenario is required"));
  EXPECT_THAT(ErrorOf("base: base.yaml\nparameters: [\n"), HasSubstr(f + ":"));
}

TEST_F(SweepFiles, AnUnknownScenarioKeyIsReportedAtItsParameterWithAHint) {
  const std::string f = (dir_ / "s.sweep.yaml").string();
  const std::string e = ErrorOf(
      "base: base.yaml\nparameters:\n  - {key: duration_s, values: [1]}\n"
      "  - {key: control.f_chz, values: [4]}\n");
  EXPECT_THAT(e, HasSubstr(f + ":4: key 'parameters.1.key': setting 'control.f_chz'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'f_c_hz'"));
}

TEST_F(SweepFiles, WritePlanRecordsVariantsAndForgetsResultsOfChangedVariants) {
  const std::string sweep =
      Write("base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [2, 4]}\n");
  const std::string out = (dir_ / "out").string();
  auto plan = MakePlan(sweep, out, "/bin/true");
  WritePlan(plan);
  ASSERT_TRUE(fs::exists(fs::path(out) / "sweep.json"));
  ASSERT_TRUE(fs::exists(fs::path(out) / "variant_0001" / "variant.json"));
  const char* summary = R"({"complete": true, "passed": true, "metrics": {}})";
  std::ofstream(fs::path(out) / "variant_0000" / "summary.json") << summary;
  std::ofstream(fs::path(out) / "variant_0001" / "summary.json") << summary;
  EXPECT_TRUE(VariantFinished(plan, plan.variants[0]));
  WritePlan(plan);  // unchanged: results kept
  EXPECT_TRUE(VariantFinished(plan, plan.variants[0]));
  plan =
      MakePlan(Write("base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [2, 5]}\n"),
               out, "/bin/true");
  WritePlan(plan);
  EXPECT_TRUE(VariantFinished(plan, plan.variants[0]));
  EXPECT_FALSE(VariantFinished(plan, plan.variants[1]));
}

// Issue 18: a summary that does not read as a run's is no result (the variant runs again).
TEST_F(SweepFiles, OnlyASummaryOfTheRightShapeCountsAsAFinishedVariant) {
  const fs::path p = dir_ / "summary.json";
  const auto problem = [&](const std::string& text) {
    std::ofstream(p, std::ios::trunc) << text;
    return SummaryProblem(p.string());
  };
  EXPECT_EQ(problem(R"({"complete": false, "passed": false, "failure": "x"})"), "");
  EXPECT_THAT(problem(R"({"complete": tr)"), HasSubstr("malformed JSON"));
  EXPECT_THAT(problem("[1, 2]"), HasSubstr("not a JSON object"));
  EXPECT_THAT(problem(R"({"complete": 1, "passed": true})"), HasSubstr("no boolean 'complete'"));
  EXPECT_THAT(problem(R"({"complete": true})"), HasSubstr("no boolean 'passed'"));
  EXPECT_THAT(problem(R"({"complete": true, "passed": true, "metrics": 3})"),
              HasSubstr("'metrics' is not an object"));
  fs::remove(p);
  fs::create_directories(p);
  EXPECT_THAT(SummaryProblem(p.string()), HasSubstr("not a regular file"));
}

TEST_F(SweepFiles, EmittedSlurmScriptIsAThrottledArrayOverTheJobList) {
  const auto plan = MakePlan(
      Write("base: base.yaml\nparameters:\n  - {key: control.f_c_hz, values: [1, 2, 4]}\n"),
      (dir_ / "out").string(), "/opt/clever");
  WritePlan(plan);
  const std::string script = EmitSlurm(plan, 2);
  std::ifstream in(script);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_THAT(s.str(), HasSubstr("#SBATCH --array=0-2%2\n"));
  EXPECT_THAT(s.str(), HasSubstr("#SBATCH --output=" + plan.out_dir + "/slurm/%A_%a.out\n"));
  EXPECT_THAT(s.str(), HasSubstr("printf 'variant_%04d'"));
  std::ifstream jobs(fs::path(plan.out_dir) / "jobs.txt");
  std::vector<std::string> lines;
  for (std::string l; std::getline(jobs, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2], ShellLine(plan.Command(plan.variants[2])));
  EXPECT_EQ(lines[2], "/opt/clever run " + plan.base_path + " --out " + plan.out_dir +
                          "/variant_0002 --quiet --no-video --no-plot --set control.f_c_hz=4");
}

TEST(ShellQuote, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(ShellQuote("a.b=1"), "a.b=1");
  EXPECT_EQ(ShellQuote("expect=[]"), "'expect=[]'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote(""), "''");
}

TEST_F(SweepFiles, CollectTabulatesFinishedAndMissingVariants) {
  const auto plan = MakePlan(Write("base: base.yaml\nmetrics: [m1, m2]\nparameters:\n"
                                   "  - {key: control.f_c_hz, values: [2, 4]}\n"),
                             (dir_ / "out").string(), "/bin/true");
  WritePlan(plan);
  std::ofstream(fs::path(plan.out_dir) / "variant_0000" / "summary.json")
      << R"({"complete": true, "passed": false, "failure": "", "wall_time_s": 0.25,
             "metrics": {"m1": 0.1, "m3": 3}})";
  const SweepTable t = CollectSweep(plan.out_dir);
  EXPECT_EQ(ToCsv(t),
            "variant,control.f_c_hz,repeat,finished,complete,passed,m1,m2,wall_time_s\n"
            "variant_0000,2,0,true,true,false,0.1,,0.25\n"
            "variant_0001,4,0,false,false,false,,,\n");
  EXPECT_EQ(t.CountIncomplete(), 1);
  EXPECT_THAT(ToJson(t), HasSubstr("\"control.f_c_hz\": 4.0"));
  EXPECT_THROW(CollectSweep(dir_.string()), InputError);
}

}  // namespace
}  // namespace clever::sweep
