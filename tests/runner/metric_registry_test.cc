// The metric registry: every metric a real run produces is registered (and every registered one is
// produced by some run), units agree with the names' suffixes, `expect:` names are checked at
// load time with file, line, key and a "did you mean", and scenarios/README.md embeds the table.
#include "clever/runner/metric_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/runner/runner.h"
#include "clever/scenario/scenario_loader.h"

namespace clever::runner {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSource = CLEVER_SOURCE_DIR;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

TEST(MetricRegistry, NamesAreUniqueAndEachHasAUnitAndADoc) {
  std::set<std::string> seen;
  for (const MetricInfo& m : Metrics()) {
    EXPECT_TRUE(seen.insert(m.name).second) << "registered twice: " << m.name;
    EXPECT_FALSE(m.unit.empty()) << m.name;
    EXPECT_FALSE(m.doc.empty()) << m.name;
    EXPECT_EQ(m.doc.find('\n'), std::string::npos) << m.name << ": the doc is one line";
  }
}

TEST(MetricRegistry, UnitsAgreeWithTheNamesSuffixes) {
  // The project's unit suffixes (STYLE.md: units in names); counts, flags and ratios have none.
  const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_mps", "m/s"},    {"_radps", "rad/s"}, {"_Nm", "N m"}, {"_N", "N"},
      {"_kg", "kg"},      {"_rad", "rad"},     {"_m", "m"},    {"_s", "s"},
      {"_mps2", "m/s^2"}, {"_m2", "m^2"},      {"_deg", "deg"}};
  for (const MetricInfo& m : Metrics()) {
    std::string expected;
    std::size_t longest = 0;
    for (const auto& [suffix, unit] : suffixes) {
      if (EndsWith(m.name, suffix) && suffix.size() > longest) {
        longest = suffix.size();
        expected = unit;
      }
    }
    if (expected.empty()) {
      EXPECT_THAT((std::vector<std::string>{"count", "0/1", "1", "m/m"}),
                  ::testing::Contains(m.unit))
          << m.name << " has no unit suffix, so it is a count, a flag or a pure number";
    } else {
      EXPECT_EQ(m.unit, expected) << m.name;
    }
  }
}

TEST(MetricRegistry, FindsFamilyMembersAndNothingElse) {
  ASSERT_NE(FindMetric("calibration_mass_kg"), nullptr);
  EXPECT_EQ(FindMetric("calibration_mass_kg")->presence, MetricPresence::kCalibration);
  ASSERT_NE(FindMetric("recalibration_com_true_z_m"), nullptr);
  EXPECT_EQ(FindMetric("recalibration_com_true_z_m")->presence, MetricPresence::kRecalibration);
  // The bias is kept by a recalibration: no recalibration_bias_* metrics.
  EXPECT_NE(FindMetric("calibration_bias_force_error_N"), nullptr);
  EXPECT_EQ(FindMetric("recalibration_bias_force_error_N"), nullptr);
  EXPECT_EQ(FindMetric("base_displacement"), nullptr);
  EXPECT_EQ(FindMetric(""), nullptr);
}

TEST(ScenarioReadme, EmbedsTheCurrentMetricTable) {
  // scenarios/README.md is regenerated with: tools/update-scenario-docs
  EXPECT_THAT(ReadFile(kSource + "/scenarios/README.md"), HasSubstr(MetricsMarkdown()))
      << "scenarios/README.md is out of date: run tools/update-scenario-docs";
}

TEST(MetricsMarkdown, HasARowPerMetricOrFamilyMember) {
  const std::string md = MetricsMarkdown();
  for (const MetricInfo& m : Metrics()) EXPECT_THAT(md, HasSubstr("`" + m.name + "`"));
  EXPECT_THAT(md, HasSubstr("| `calibration_mass_kg`, `recalibration_mass_kg` | kg |"));
}

// --- the load-time check of `expect:` ---

class ExpectationCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() /
             ("clever_metric_registry_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  scenario::Scenario Load(const std::string& body, const std::vector<std::string>& sets = {}) {
    std::ofstream(path_) << "model: " << kSource << "/models/clever.xml\n" << body;
    return scenario::LoadScenario(path_, sets);
  }
  /// The InputError of CheckExpectationMetrics; fails the test when it does not throw.
  InputError ErrorOf(const scenario::Scenario& s) {
    try {
      CheckExpectationMetrics(s);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error";
    return InputError("");
  }
  std::string path_;
};

TEST_F(ExpectationCheck, AcceptsRegisteredMetrics) {
  const auto s = Load(
      "expect:\n"
      "  - {metric: base_displacement_m, op: lt, value: 1}\n"
      "  - {metric: ft_saturated_steps, op: le, value: 0}\n");
  EXPECT_NO_THROW(CheckExpectationMetrics(s));
}

TEST_F(ExpectationCheck, AMisspelledMetricNamesFileLineKeyAndTheClosestName) {
  const auto s = Load(
      "duration_s: 2\n"
      "expect:\n"
      "  - {metric: base_displacement_m, op: lt, value: 1}\n"
      "  - metric: odometry_final_eror_m\n"
      "    op: lt\n"
      "    value: 0.05\n");
  const InputError e = ErrorOf(s);
  EXPECT_EQ(e.file(), path_);
  EXPECT_EQ(e.line(), 5);  // the model line, then the body's 4th line
  EXPECT_EQ(e.key(), "expect.1.metric");
  EXPECT_THAT(e.what(), HasSubstr("'odometry_final_eror_m' is not a metric"));
  EXPECT_THAT(e.what(), HasSubstr("did you mean 'odometry_final_error_m'?"));
}

TEST_F(ExpectationCheck, ANameFarFromEveryMetricGetsNoSuggestion) {
  const InputError e = ErrorOf(Load("expect:\n  - {metric: banana, op: gt, value: 0}\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.what(), HasSubstr("'banana' is not a metric;"));
  EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("did you mean")));
}

TEST_F(ExpectationCheck, AMetricSetOnTheCommandLineIsReportedAgainstTheSet) {
  const auto s =
      Load("expect:\n  - {metric: kappa_max, op: lt, value: 1}\n", {"expect.0.metric=kapa_max"});
  const InputError e = ErrorOf(s);
  EXPECT_EQ(e.file(), "--set expect.0.metric=kapa_max");
  EXPECT_EQ(e.line(), 0);
  EXPECT_THAT(e.what(), HasSubstr("did you mean 'kappa_max'?"));
}

TEST_F(ExpectationCheck, AMetricTheScenarioCannotProduceIsBadInput) {
  // calibration_* exist only after the calibration skill ran; the default source is ideal.
  const InputError e =
      ErrorOf(Load("expect:\n  - {metric: calibration_mass_error_kg, op: lt, value: 0.1}\n"));
  EXPECT_EQ(e.key(), "expect.0.metric");
  EXPECT_THAT(e.what(), HasSubstr("only measured with `calibration.source: skill`"));
  // With the skill it is fine.
  EXPECT_NO_THROW(CheckExpectationMetrics(
      Load("calibration: {source: skill}\n"
           "expect:\n  - {metric: calibration_mass_error_kg, op: lt, value: 0.1}\n")));
  for (const char* metric : {"lead_final_position_error_m", "recalibration_mass_kg",
                             "recalibrations", "online_payload_updates"}) {
    EXPECT_THROW(CheckExpectationMetrics(Load(std::string("expect:\n  - {metric: ") + metric +
                                              ", op: gt, value: 0}\n")),
                 InputError)
        << metric;
  }
}

TEST(ShippedScenarios, NameOnlyMetricsTheyCanProduce) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const scenario::Scenario s = scenario::LoadScenario(entry.path().string());
    EXPECT_NO_THROW(CheckExpectationMetrics(s)) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// --- real runs: what Run() puts into metrics is what the registry lists ---

struct ProbeRun {
  std::string file;
  std::vector<std::string> sets;
};

std::map<std::string, double> RunMetrics(const scenario::Scenario& s) {
  RunOptions options;
  options.write_outputs = false;
  options.quiet = true;
  const RunResult r = Run(s, options);
  EXPECT_TRUE(r.complete) << s.name << ": " << r.failure;
  return r.metrics;
}

// Two short runs that between them reach every branch producing metrics:
// - the calibration scenario cut to 25 s (about 3 s of wall time): the skill's full calibration
//   (default poses, shorter settling: solved at 12 s, home at 12.5 s), a recalibrate event queued
//   behind it (solved at 20.5 s, home at 23 s), the on-line estimator, and a lead segment after
//   that;
// - the shunting zigzag cut to 4 s: a sideways operator, shunting (kappa, the virtual preferred
//   point), the platform controller;
// - the drop scenario cut to 1 s: the grasp metrics of `grasp.object_body` (the close and the
// hold);
// - the teaching and replay scenarios to their scans: the teach_*, replay_*, localisation and
// container metrics.
std::vector<ProbeRun> ProbeRuns() {
  return {
      {kSource + "/scenarios/calibration.yaml",
       {"duration_s=25", "calibration.settle_s=0.1", "calibration.average_s=0.1",
        "calibration.online=true", "events=[{at_s: 0.5, action: recalibrate}]",
        // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one --set value over two lines
        "operator.segments=[{start_s: 23.5, duration_s: 1.5, shape: lead, frame: world, "
        "waypoints: [[0.7, 0.0, 0.9, 0.0]]}]",
        "expect=[]"}},
      {kSource + "/scenarios/zigzag_shunting.yaml", {"duration_s=4", "expect=[]"}},
      {kSource + "/scenarios/grasp_drop.yaml", {"duration_s=1", "expect=[]"}},
      {kSource + "/scenarios/handover_fast_ramp.yaml", {"duration_s=4", "expect=[]"}},
      // The teaching run to its first recorded waypoint (the scan ends at 10.1 s), the replay to
      // its localisation.
      {kSource + "/scenarios/teach_cup.yaml",
       {"duration_s=11.5", "teach.phases=[{at_s: 11, phase: approach}]", "expect=[]"}},
      {kSource + "/scenarios/replay_cup.yaml", {"duration_s=11", "expect=[]"}},
      // The teaching with the GUI's crude moves into its first one (it starts at 11 s).
      {kSource + "/scenarios/teach_cup_gui.yaml", {"duration_s=11.5", "expect=[]"}},
  };
}

TEST(MetricRegistry, EveryMetricOfARealRunIsRegisteredAndEveryRegisteredOneIsProduced) {
  std::set<std::string> produced;
  for (const ProbeRun& probe : ProbeRuns()) {
    const scenario::Scenario s = scenario::LoadScenario(probe.file, probe.sets);
    const auto metrics = RunMetrics(s);
    for (const auto& [name, value] : metrics) {
      produced.insert(name);
      const MetricInfo* m = FindMetric(name);
      if (m == nullptr) {
        ADD_FAILURE() << s.name << " produced '" << name
                      << "', which is not registered: add it to src/runner/metric_registry.cc";
        continue;
      }
      EXPECT_TRUE(CanBePresent(m->presence, s))
          << s.name << " produced '" << name << "', registered as needing "
          << PresenceRequirement(m->presence);
    }
    // A metric registered as always present is in every run.
    for (const MetricInfo& m : Metrics()) {
      if (m.presence == MetricPresence::kAlways) {
        EXPECT_EQ(metrics.count(m.name), 1u) << s.name << " lacks '" << m.name << "'";
      }
    }
  }
  for (const MetricInfo& m : Metrics()) {
    EXPECT_EQ(produced.count(m.name), 1u)
        << "'" << m.name << "' is registered but no probe run produced it";
  }
}

}  // namespace
}  // namespace clever::runner
