// Teaching and replay end to end through the CLI (paper section 5, docs/teaching.md): the teaching
// run reproduces the shipped taught files byte for byte (they are its output, and runs are
// deterministic), and the paper's Figure 11 on the teaching run's scan: which cup is found depends
// on the guess, each at its true place, and the workpiece is rejected.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;

std::string Source(const std::string& rel) {
  return std::string(::clever::test::kSourceDir) + "/" + rel;
}

class TeachReplayCli : public ::clever::test::TempDirTest {
 protected:
  TeachReplayCli() : TempDirTest("clever_teach_") {}
  static void SetUpTestSuite() {
    teach_dir_ = new fs::path(fs::temp_directory_path() /
                              ("clever_teach_run_" + std::to_string(::getpid())));
    fs::remove_all(*teach_dir_);
    teach_ = new ::clever::test::CommandResult(
        RunClever("run " + Source("scenarios/teach_cup.yaml") +
                  " --quiet --no-video --no-plot --out " + teach_dir_->string()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*teach_dir_);
    delete teach_dir_;
    delete teach_;
  }
  static fs::path* teach_dir_;
  static ::clever::test::CommandResult* teach_;
};
fs::path* TeachReplayCli::teach_dir_ = nullptr;
::clever::test::CommandResult* TeachReplayCli::teach_ = nullptr;

TEST_F(TeachReplayCli, TheTeachingRunReproducesTheShippedTaughtFiles) {
  ASSERT_EQ(teach_->exit_code, 0) << teach_->output;
  EXPECT_EQ(ReadFile(*teach_dir_ / "taught.yaml"),
            ReadFile(Source("scenarios/taught/cup.taught.yaml")))
      << "regenerate: clever run scenarios/teach_cup.yaml, then copy taught.yaml, model.ply and "
         "model.truth.yaml to scenarios/taught/cup.{taught.yaml,ply,truth.yaml}";
  EXPECT_EQ(ReadFile(*teach_dir_ / "model.ply"), ReadFile(Source("scenarios/taught/cup.ply")));
  EXPECT_EQ(ReadFile(*teach_dir_ / "model.truth.yaml"),
            ReadFile(Source("scenarios/taught/cup.truth.yaml")));
  EXPECT_TRUE(fs::exists(*teach_dir_ / "scan.ply"));
  EXPECT_TRUE(fs::exists(*teach_dir_ / "scan.json"));
}

// The localised model frame's x, y from `clever localise`'s output.
Eigen::Vector2d Found(const std::string& out) {
  std::smatch m;
  const std::regex re("pose X_SO: p = (\\S+) (\\S+) ");
  if (!std::regex_search(out, m, re)) return Eigen::Vector2d::Constant(NAN);
  return {std::stod(m[1]), std::stod(m[2])};
}

TEST_F(TeachReplayCli, WhichCupIsFoundDependsOnTheGuessAndTheWorkpieceIsRejected) {
  ASSERT_EQ(teach_->exit_code, 0) << teach_->output;
  const nlohmann::json info = nlohmann::json::parse(ReadFile(*teach_dir_ / "scan.json"));
  const std::string scan = (*teach_dir_ / "scan.ply").string();
  // The station's recognition settings (scenarios/replay_cup.yaml).
  const std::string options =
      " --search-radius 0.1 --yaw-hypotheses 12 --visible-only --keep-height --threshold 6e-5 "
      "--surface-threshold 1.5e-5";
  for (const char* cup : {"cup_1", "cup_2", "cup_3"}) {
    const auto& p = info["X_W_objects"][cup]["p_m"];
    const double x = p[0], y = p[1];
    // A guess 3 cm off toward the robot: the cup it points at is found, none of the others.
    std::string args = "localise " + Source("scenarios/taught/cup.ply");
    args += " " + scan + " --guess " + std::to_string(x - 0.03) + "," + std::to_string(y);
    args += ",0.755,0" + options;
    const auto r = RunClever(args);
    EXPECT_EQ(r.exit_code, 0) << cup << ":\n" << r.output;
    // The model frame stands on the table under the cup's axis (the truth sidecar: 7 um off it).
    EXPECT_LT((Found(r.output) - Eigen::Vector2d(x, y)).norm(), 0.005) << cup << ":\n" << r.output;
  }
  const auto& w = info["X_W_objects"]["workpiece"]["p_m"];
  const auto r = RunClever("localise " + Source("scenarios/taught/cup.ply") + " " + scan +
                           " --guess " + std::to_string(static_cast<double>(w[0])) + "," +
                           std::to_string(static_cast<double>(w[1])) + ",0.755,0" + options);
  EXPECT_EQ(r.exit_code, 1) << r.output;  // not recognised
}

TEST_F(TeachReplayCli, TheCupOneAndAHalfTimesLargerIsRejectedByTheScanAboveTheModel) {
  ASSERT_EQ(teach_->exit_code, 0) << teach_->output;
  const nlohmann::json info = nlohmann::json::parse(ReadFile(*teach_dir_ / "scan.json"));
  const auto& p = info["X_W_objects"]["cup_large"]["p_m"];
  // The station's settings (scenarios/replay_cup.yaml), a guess 2 cm off.
  std::string args = "localise " + Source("scenarios/taught/cup.ply") + " " +
                     (*teach_dir_ / "scan.ply").string() + " --guess " +
                     std::to_string(static_cast<double>(p[0]) - 0.02) + "," +
                     std::to_string(static_cast<double>(p[1])) + ",0.755,0" +
                     " --search-radius 0.15 --yaw-hypotheses 12 --visible-only --keep-height"
                     " --threshold 6e-5 --surface-threshold 1.5e-5 --free-space 0";
  const auto errors_only = RunClever(args);
  // Its errors are those of the small cup (the model lies on its wall) ...
  EXPECT_EQ(errors_only.exit_code, 0) << errors_only.output;
  // ... but its upper wall stands above the model.
  const auto checked = RunClever(args + " --above-model 0.02");
  EXPECT_EQ(checked.exit_code, 1) << checked.output;
  EXPECT_NE(checked.output.find("scene_above_model"), std::string::npos) << checked.output;
}

}  // namespace
