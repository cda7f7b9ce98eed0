#include "clever/scenario/scenario_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "clever/core/error.h"

namespace clever::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// Writes a scenario next to a copy-free reference to the real hall model, so paths resolve.
class ScenarioFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& body) {
    dir_ = fs::temp_directory_path() /
           ("clever_scn_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::string path = (dir_ / "s.yaml").string();
    std::ofstream(path) << "model: " << CLEVER_SOURCE_DIR << "/models/clever.xml\n" << body;
    return path;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Loads and returns the error message; fails the test when loading succeeds.
  std::string ErrorOf(const std::string& body, const std::vector<std::string>& sets = {}) {
    try {
      LoadScenario(Write(body), sets);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  }

  fs::path dir_;
};

TEST_F(ScenarioFile, DefaultsApplyWhenKeysAreMissing) {
  const Scenario s = LoadScenario(Write("duration_s: 2\n"));
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.control.f_c_hz, 4.0);  // the paper's control rate
  EXPECT_EQ(s.control.shunting.intention.epsilon_N2m, -50.0);
  EXPECT_EQ(s.name, "s");  // from the file name
}

TEST_F(ScenarioFile, UnknownKeyNamesLineKeyAndSuggestsTheClosestKnownKey) {
  // Line 1 is the model line the fixture writes; f_c_hzz is on line 4.
  const std::string msg = ErrorOf("duration_s: 2\ncontrol:\n  f_c_hzz: 4\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4"));
  EXPECT_THAT(msg, HasSubstr("control.f_c_hzz"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'f_c_hz'"));
}

TEST_F(ScenarioFile, WrongTypeSaysWhatWasExpected) {
  const std::string msg = ErrorOf("duration_s: ten\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:2"));
  EXPECT_THAT(msg, HasSubstr("duration_s"));
  EXPECT_THAT(msg, HasSubstr("expected a number, got 'ten'"));
}

TEST_F(ScenarioFile, OutOfRangeValueQuotesTheBounds) {
  const std::string msg = ErrorOf("timestep_s: 0.5\n");
  EXPECT_THAT(msg, HasSubstr("timestep_s"));
  EXPECT_THAT(msg, HasSubstr("out of range"));
  EXPECT_THAT(msg, HasSubstr("[0.0001, 0.01]"));
}

TEST_F(ScenarioFile, BadEnumValueListsTheChoicesAndSuggestsOne) {
  const std::string msg = ErrorOf("control:\n  mode: shuntin\n");
  EXPECT_THAT(msg, HasSubstr("control.mode"));
  EXPECT_THAT(msg, HasSubstr("hold, guidance, shunting"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'shunting'"));
}

TEST_F(ScenarioFile, MalformedYamlGivesFileAndLine) {
  const std::string msg = ErrorOf("duration_s: 2\ncontrol: [unclosed\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:"));
  EXPECT_THAT(msg, HasSubstr("malformed YAML"));
}

TEST_F(ScenarioFile, MissingFileIsReported) {
  try {
    LoadScenario("/nonexistent/dir/none.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/none.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("no such file"));
  }
}

// Issue 18, results that look valid but are not: a repeated key, a second document.
TEST_F(ScenarioFile, AKeyGivenTwiceIsAnErrorNamingBothLines) {
  const std::string msg =
      ErrorOf("control: {mode: hold}\nduration_s: 2\ncontrol: {mode: guidance}\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4"));
  EXPECT_THAT(msg, HasSubstr("control"));
  EXPECT_THAT(msg, HasSubstr("given twice (first at line 2)"));
  const std::string nested = ErrorOf(
      "operator:\n  segments:\n    - {start_s: 1, force_N: [1, 0, 0], force_N: [2, 0, 0]}\n");
  EXPECT_THAT(nested, HasSubstr("operator.segments.0.force_N"));
  EXPECT_THAT(nested, HasSubstr("given twice"));
}

TEST_F(ScenarioFile, ASecondYamlDocumentIsAnErrorNotIgnored) {
  const std::string msg = ErrorOf("duration_s: 2\n---\nduration_s: 3\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:"));
  EXPECT_THAT(msg, HasSubstr("a second YAML document"));
}

TEST_F(ScenarioFile, AKeyThatIsAListOrAMapIsAnError) {
  const std::string msg = ErrorOf("? [duration_s, seed]\n: 2\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:2"));
  EXPECT_THAT(msg, HasSubstr("a key must be a plain name"));
}

// Found by fuzz_set: a --set value is not walked as a file is, and a map as a key inside it
// (`{x: 1}: 2`) escaped as yaml-cpp's conversion error and aborted the process.
TEST_F(ScenarioFile, AKeyThatIsAMapInASetValueIsAnErrorNamingTheSet) {
  const std::string msg = ErrorOf("duration_s: 2\n", {"expect=[{metric: a, {x: 1}: 2}]"});
  EXPECT_THAT(msg, HasSubstr("--set expect="));
  EXPECT_THAT(msg, HasSubstr("a key must be a plain name"));
}

// Found by fuzz_set and fuzz_scenario (the CI dry run's million-input runs): a path component
// longer than the file system allows made std::filesystem::exists throw (ENAMETOOLONG), which
// escaped the loader as a library error. Now it is bad input naming the key.
TEST_F(ScenarioFile, AModelOrTimelinePathTooLongForTheFileSystemIsAnErrorNamingTheKey) {
  const std::string name(300, 'x');
  std::string msg = ErrorOf("duration_s: 2\n", {"model=" + name});
  EXPECT_THAT(msg, HasSubstr("model"));
  EXPECT_THAT(msg, HasSubstr("cannot be accessed"));
  msg = ErrorOf("duration_s: 2\n",
                {"operator.segments=[{start_s: 0, duration_s: 1, frame: world, shape: recorded, "
                 "file: " +
                 name + "}]"});
  EXPECT_THAT(msg, HasSubstr("operator.segments.0.file"));
  EXPECT_THAT(msg, HasSubstr("cannot be accessed"));
}

TEST_F(ScenarioFile, AnAliasBombStopsWithAnErrorInsteadOfExpanding) {
  // Seven levels of ten aliases each: 10^7 values once expanded.
  std::string body = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 7; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    body += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) body += (i ? ", " : "") + prev;
    body += "]\n";
  }
  const std::string msg = ErrorOf(body);
  EXPECT_THAT(msg, HasSubstr("aliases expanding without end"));
}

// Issue 18, inputs of the wrong kind: only a regular file is a scenario.
TEST_F(ScenarioFile, ADirectoryOrAnEndlessStreamIsNotAScenario) {
  const std::string path = Write("");
  const fs::path dir = fs::path(path).parent_path() / "x.yaml";
  fs::create_directories(dir);
  for (const std::string& p : {dir.string(), std::string("/dev/zero")}) {
    try {
      LoadScenario(p);
      ADD_FAILURE() << p << " loaded";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(p));
      EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
    }
  }
}

TEST_F(ScenarioFile, MissingModelFileNamesTheResolvedPath) {
  const std::string path = Write("");
  std::ofstream(path) << "model: nothere.xml\n";
  try {
    LoadScenario(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key 'model'"));
    EXPECT_THAT(e.what(), HasSubstr("nothere.xml"));
  }
}

TEST_F(ScenarioFile, PreferredPointOnTheWheelAxisIsRefusedAsSingular) {
  const std::string msg = ErrorOf("control:\n  platform:\n    r_pref_P_m: [0.0, 0.3]\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4"));
  EXPECT_THAT(msg, HasSubstr("wheel axis"));
}

TEST_F(ScenarioFile, ARenamedKeyIsAnErrorNamingItsNewName) {
  const std::string msg = ErrorOf("platform:\n  max_v_lin_mps: 0.4\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:3:"));  // line 1 is the model written by Write()
  EXPECT_THAT(msg, HasSubstr("platform.max_v_lin_mps"));
  EXPECT_THAT(msg, HasSubstr("renamed (did you mean 'platform.v_lin_max_mps'?)"));
}

TEST_F(ScenarioFile, TheComponentsOwnParamsAreReadUnderTheScenarioKeys) {
  const Scenario s = LoadScenario(
      Write("platform: {v_lin_max_mps: 0.4, a_rot_max_radps2: 3}\n"
            "sensors: {odometry: {left_scale: 1.01}}\n"
            "operator: {tremor: {force_std_N: 2, bandwidth_hz: 7}}\n"
            "control: {platform: {g_P_per_s: 2, r_pref_P_m: [0.7, 0.1], v_rot_max_radps: 0.5}}\n"));
  EXPECT_EQ(s.platform.v_lin_max_mps, 0.4);
  EXPECT_EQ(s.platform.a_rot_max_radps2, 3.0);
  EXPECT_EQ(s.sensors.odometry.left_scale, 1.01);
  EXPECT_EQ(s.operator_.tremor.force_std_N, 2.0);
  EXPECT_EQ(s.operator_.tremor.bandwidth_hz, 7.0);
  EXPECT_EQ(s.control.platform.law.g_P_per_s, 2.0);
  EXPECT_EQ(s.control.platform.law.r_pref_P, Eigen::Vector2d(0.7, 0.1));
  EXPECT_EQ(s.control.platform.law.v_rot_max_radps, 0.5);
}

TEST_F(ScenarioFile, TheControlLawsParamsAreReadUnderGuidanceShuntingAndArmBridge) {
  const Scenario s = LoadScenario(
      Write("arm_bridge: {qd_max_radps: 0.8, limit_policy: refuse}\n"
            "control:\n"
            "  guidance: {F_max_N: 30, law: admittance, admittance: {mass_kg: [20, 20, 40]}}\n"
            "  shunting: {epsilon_N2m: -40, h_m: 0.03}\n"));
  EXPECT_EQ(s.arm_bridge.bridge.qd_max_radps, 0.8);
  EXPECT_EQ(s.arm_bridge.bridge.policy, sensors::ArmBridge::LimitPolicy::kRefuse);
  EXPECT_EQ(s.control.guidance.paper.F_max_N, 30.0);
  EXPECT_EQ(s.control.guidance.admittance.mass_kg, Eigen::Vector3d(20, 20, 40));
  EXPECT_EQ(s.control.shunting.intention.epsilon_N2m, -40.0);
  EXPECT_EQ(s.control.shunting.preferred_point.h_m, 0.03);
}

TEST_F(ScenarioFile, AnAdmittanceKeyAtTheGuidanceLevelNamesItsNewPlace) {
  const std::string msg = ErrorOf("control:\n  guidance:\n    rot_damping_Nms_per_rad: 10\n");
  EXPECT_THAT(msg, HasSubstr("control.guidance.rot_damping_Nms_per_rad"));
  EXPECT_THAT(
      msg, HasSubstr("renamed (did you mean 'control.guidance.admittance.damping_Nms_per_rad'?)"));
}

TEST_F(ScenarioFile, APreferredPointNeedsExactlyTwoCoordinates) {
  const std::string msg = ErrorOf("control:\n  platform:\n    r_pref_P_m: [0.8]\n");
  EXPECT_THAT(msg, HasSubstr("control.platform.r_pref_P_m"));
  EXPECT_THAT(msg, HasSubstr("expected a list of 2 numbers"));
}

TEST_F(ScenarioFile, AnArmPoseNeedsSevenOffsetsAndNamesItsLineAndKey) {
  const std::string msg = ErrorOf(
      "arm_poses:\n"
      "  - {start_s: 1, duration_s: 2, offset_rad: [0, 0, 0, 0, 0, 0, 0]}\n"
      "  - {start_s: 4, duration_s: 2, offset_rad: [0.5, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4"));
  EXPECT_THAT(msg, HasSubstr("arm_poses.1.offset_rad"));
  EXPECT_THAT(msg, HasSubstr("expected 7 joint offsets, got 2"));
}

TEST_F(ScenarioFile, TheHandoverSectionAndItsWorkersHandAreReadUnderHandover) {
  const Scenario s = LoadScenario(
      Write("handover:\n"
            "  enabled: true\n"
            "  object_body: payload_5kg\n"
            "  confirmation_s: 0.75\n"
            "  worker: {enabled: true, ramp_s: 0.4, target_fraction: 0.7, carry_W_m: [0, 0.2, 0],\n"
            "           tremor: {force_std_N: 1.5}}\n"));
  EXPECT_TRUE(s.handover.enabled);
  EXPECT_EQ(s.handover.object_body, "payload_5kg");
  EXPECT_DOUBLE_EQ(s.handover.confirmation_s, 0.75);
  EXPECT_TRUE(s.handover.worker.enabled);
  EXPECT_DOUBLE_EQ(s.handover.worker.hand.ramp_s, 0.4);
  EXPECT_DOUBLE_EQ(s.handover.worker.hand.target_fraction, 0.7);
  EXPECT_DOUBLE_EQ(s.handover.worker.hand.carry_W_m.y(), 0.2);
  EXPECT_DOUBLE_EQ(s.handover.worker.hand.tremor.force_std_N, 1.5);
}

TEST_F(ScenarioFile, AHandoverPoseNeedsSevenOffsetsAndNamesItsLineAndKey) {
  const std::string msg = ErrorOf(
      "handover:\n"
      "  enabled: true\n"
      "  object_body: payload_5kg\n"
      "  pose_offset_rad: [0, 0.1]\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:5"));
  EXPECT_THAT(msg, HasSubstr("handover.pose_offset_rad"));
  EXPECT_THAT(msg, HasSubstr("expected 7 joint offsets or none, got 2"));
}

TEST_F(ScenarioFile, AnUnknownKeyOfTheWorkersHandSuggestsTheKnownOne) {
  const std::string msg = ErrorOf("handover:\n  worker:\n    grip_strenght_N: 50\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4"));
  EXPECT_THAT(msg, HasSubstr("handover.worker.grip_strenght_N"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'grip_strength_N'"));
}

TEST_F(ScenarioFile, AnArmPoseStartingBeforeThePreviousIsReachedIsAnError) {
  const std::string msg = ErrorOf(
      "arm_poses:\n"
      "  - {start_s: 1, duration_s: 2, offset_rad: [0, 0, 0, 0, 0, 0, 0]}\n"
      "  - {start_s: 2.5, duration_s: 2, offset_rad: [0.5, 0, 0, 0, 0, 0, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("arm_poses.1.start_s"));
  EXPECT_THAT(msg, HasSubstr("after the previous one is reached (at 3.00 s)"));
}

TEST_F(ScenarioFile, ShapeSpecificKeysAreUnknownForOtherShapes) {
  const std::string msg = ErrorOf(
      "operator:\n  segments:\n    - {shape: constant, force_N: [1, 0, 0], frequency_hz: 2}\n");
  EXPECT_THAT(msg, HasSubstr("operator.segments.0.frequency_hz"));
  EXPECT_THAT(msg, HasSubstr("unknown key"));
}

TEST_F(ScenarioFile, SetOverridesAValueAndIsNamedInErrors) {
  const Scenario s = LoadScenario(Write("duration_s: 2\n"), {"control.f_c_hz=20", "duration_s=3"});
  EXPECT_EQ(s.control.f_c_hz, 20.0);
  EXPECT_EQ(s.duration_s, 3.0);
  const std::string msg = ErrorOf("duration_s: 2\n", {"control.f_c_hz=abc"});
  EXPECT_THAT(msg, HasSubstr("--set control.f_c_hz=abc"));
  EXPECT_THAT(msg, HasSubstr("expected a number"));
}

TEST_F(ScenarioFile, SetIntoAListByIndexAndOutOfRangeIndexIsAnError) {
  const std::string body = "operator:\n  segments:\n    - {shape: constant, force_N: [1, 0, 0]}\n";
  const Scenario s = LoadScenario(Write(body), {"operator.segments.0.start_s=2.5"});
  EXPECT_EQ(s.operator_.segments[0].start_s, 2.5);
  const std::string msg = ErrorOf(body, {"operator.segments.3.start_s=1"});
  EXPECT_THAT(msg, HasSubstr("out of range"));
}

// Issue 18, results that look valid but are not: a time of 1e16 s overflowed the tick conversion
// and its event silently never came. Every time is bounded, wherever it is.
TEST_F(ScenarioFile, ATimeOfMoreThanAMillionSecondsIsOutOfRangeWhereverItIs) {
  std::string msg = ErrorOf("duration_s: 2\nevents:\n  - {at_s: 1.0e16, action: close_gripper}\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4"));
  EXPECT_THAT(msg,
              HasSubstr("events.0.at_s': value 1e+16 is out of range: expected in [0, 1e+06]"));
  msg = ErrorOf("duration_s: 2\n", {"handover.worker.let_go_at_s=-1e300"});
  EXPECT_THAT(msg, HasSubstr("handover.worker.let_go_at_s"));
  EXPECT_THAT(msg, HasSubstr("out of range"));
  const Scenario s = LoadScenario(Write("duration_s: 2\n"), {"handover.start_s=999999"});
  EXPECT_EQ(s.handover.start_s, 999999.0);
}

// Issue 18, unclear messages: a trailing dot in a --set path named a map instead of the mistake.
TEST_F(ScenarioFile, ASetPathEndingInADotNamesTheEmptyComponent) {
  const std::string msg = ErrorOf("duration_s: 2\n", {"control.=4"});
  EXPECT_THAT(msg, HasSubstr("--set control.=4"));
  EXPECT_THAT(msg, HasSubstr("empty component in the key path (a trailing '.')"));
}

// Issue 18, paths: the name makes the default output directory runs/NAME.
TEST_F(ScenarioFile, ANameWithAPathInItIsAnErrorOnItsLine) {
  const std::string msg = ErrorOf("duration_s: 2\nname: ../../elsewhere\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:3"));
  EXPECT_THAT(msg, HasSubstr("key 'name'"));
  EXPECT_THAT(msg, HasSubstr("path separator"));
}

// Issue 18, inputs that never end: found by fuzz/fuzz_scenario. yaml-cpp 0.7 loops on a line that
// begins with ',' ("# c\n, x\n"), building nodes without reading on until memory runs out (a
// scenario so edited took 100 s and gigabytes). The parser's events are now counted first.
TEST_F(ScenarioFile, AnInputThatStallsTheYamlParserIsRefusedAtItsLine) {
  const std::string path = Write("");  // the fixture's directory; the file rewritten below
  std::ofstream(path, std::ios::trunc) << "# a comment\n, paper section 3\nduration_s: 2\n";
  try {
    LoadScenario(path);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.yaml:2"));
    EXPECT_THAT(e.what(), HasSubstr("malformed YAML: the parser stopped advancing here"));
  }
}

TEST_F(ScenarioFile, ResolvedYamlLoadsBackToTheSameScenario) {
  const Scenario a = LoadScenario(Write("duration_s: 2.5\nseed: 42\ncontrol: {f_c_hz: 8}\n"));
  const std::string resolved = ToResolvedYaml(a);
  const std::string path = (dir_ / "resolved.yaml").string();
  std::ofstream(path) << resolved;
  const Scenario b = LoadScenario(path);
  EXPECT_EQ(ToResolvedYaml(b), resolved);
  EXPECT_EQ(b.duration_s, 2.5);
  EXPECT_EQ(b.seed, 42u);
}

TEST(ScenarioSchema, DocumentsEveryTopLevelKeyWithItsDefault) {
  const std::string md = ScenarioSchemaMarkdown();
  for (const char* key : {"`timestep_s`", "`control.f_c_hz`", "`control.shunting.epsilon_N2m`",
                          "`operator.segments[i].shape`", "`expect[i].metric`"}) {
    EXPECT_THAT(md, HasSubstr(key));
  }
}

TEST(ScenarioReadme, EmbedsTheCurrentSchema) {
  // scenarios/README.md is regenerated with: tools/update-scenario-docs
  std::ifstream in(std::string(CLEVER_SOURCE_DIR) + "/scenarios/README.md");
  std::stringstream buffer;
  buffer << in.rdbuf();
  EXPECT_THAT(buffer.str(), HasSubstr(ScenarioSchemaMarkdown()))
      << "scenarios/README.md is out of date: run tools/update-scenario-docs";
}

// LoadScenarioText: the same strict loader over text in memory (what the Python bindings' dicts
// become, as JSON), errors naming the given source and the line in the text.
TEST(ScenarioText, LoadsLikeAFileWithTheModelResolvedAgainstTheBaseDirectory) {
  const Scenario s = LoadScenarioText("{\"model\": \"models/clever.xml\", \"duration_s\": 2}",
                                      "<dict>", CLEVER_SOURCE_DIR, {"control.f_c_hz=8"});
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.control.f_c_hz, 8.0);
  EXPECT_EQ(s.model_path, std::string(CLEVER_SOURCE_DIR) + "/models/clever.xml");
  EXPECT_EQ(s.source_file, "<dict>");
}

TEST(ScenarioText, AnUnknownKeyNamesTheSourceTheLineAndTheKey) {
  try {
    LoadScenarioText("{\n  \"model\": \"models/clever.xml\",\n  \"control\": {\"f_c_hzz\": 4}\n}",
                     "<dict>", CLEVER_SOURCE_DIR);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "<dict>");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "control.f_c_hzz");
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'f_c_hz'"));
  }
}

}  // namespace
}  // namespace clever::scenario

namespace clever::scenario {
namespace {

TEST_F(ScenarioFile, ACropBoxOfFiveNumbersNamesTheKey) {
  const std::string msg = ErrorOf(

      "teach:\n  enabled: true\n  crop_m: [0, 0, 0, 1, 1]\n  phases: [{at_s: 1, phase: grasp}]\n");
  EXPECT_THAT(msg, HasSubstr("teach.crop_m"));
  EXPECT_THAT(msg, HasSubstr("got 5 values"));
}

TEST_F(ScenarioFile, PhaseMarksOutOfTimeOrderNameTheMark) {
  const std::string msg = ErrorOf(
      "teach:\n  enabled: true\n  crop_m: [0, 0, 0, 1, 1, 1]\n"
      "  phases: [{at_s: 2, phase: grasp}, {at_s: 1, phase: lift}]\n");
  EXPECT_THAT(msg, HasSubstr("teach.phases.1.at_s"));
}

TEST_F(ScenarioFile, AMissingTaughtFileNamesItsKeyAndPath) {
  const std::string msg = ErrorOf(

      "replay:\n  enabled: true\n  taught_file: nowhere.taught.yaml\n  model_file: nowhere.ply\n"
      "  guess: [0.6, 0.08, 0.755, 0]\n");
  EXPECT_THAT(msg, HasSubstr("replay.taught_file"));
  EXPECT_THAT(msg, HasSubstr("nowhere.taught.yaml' does not exist"));
}

TEST_F(ScenarioFile, AHintFromABodyNeedsItsTruthBody) {
  const std::string msg = ErrorOf(
      "replay:\n  enabled: true\n  taught_file: a\n  model_file: b\n  guess: [0.6, 0.08, 0.755, "
      "0]\n"
      "  guess_body: cup_2\n");
  EXPECT_THAT(msg, HasSubstr("replay.guess_body"));
}

TEST_F(ScenarioFile, AGuessOfThreeNumbersNamesTheKey) {
  const std::string msg = ErrorOf(
      "replay:\n  enabled: true\n  taught_file: a\n  model_file: b\n  guess: [0.6, 0.08, 0]\n");
  EXPECT_THAT(msg, HasSubstr("replay.guess"));
  EXPECT_THAT(msg, HasSubstr("got 3 values"));
}

TEST_F(ScenarioFile, AnObjectPlacementWithoutABodyNamesTheEntry) {
  const std::string msg = ErrorOf("initial:\n  objects: [{x_m: 0.6, y_m: 0.1}]\n");
  EXPECT_THAT(msg, HasSubstr("initial.objects.0.body"));
}

}  // namespace
}  // namespace clever::scenario
