// The paper's section 5 end to end with the `clever` CLI on the factory hall's table with three
// cups (models/scenes/factory_hall.xml): scan, cut a model of the middle cup (cup_2) out of a
// fine scan, localise it in a second scan taken with another seed, and check the pose against the
// cup's true pose, which `clever scan` writes into scan.json.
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
using ::clever::test::RunClever;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string Scene() {
  return std::string(::clever::test::kSourceDir) + "/models/scenes/factory_hall.xml";
}

// The tilt range that covers the table's cups from the home pose (the head looks 19-23 deg down
// at them, 1.95 m away): 16-26 deg, to keep the fine sweep short.
const char kCupSweep[] = " --tilt-start-deg 16 --tilt-end-deg 26";

Eigen::Isometry3d FromJson(const nlohmann::json& j) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(j["p_m"][0], j["p_m"][1], j["p_m"][2]);
  X.linear() =
      Eigen::Quaterniond(j["quat_wxyz"][0], j["quat_wxyz"][1], j["quat_wxyz"][2], j["quat_wxyz"][3])
          .toRotationMatrix();
  return X;
}

nlohmann::json ReadJson(const fs::path& p) {
  return nlohmann::json::parse(::clever::test::ReadFile(p));
}

// The fitted pose that `clever localise` prints.
bool ParsePose(const std::string& out, Eigen::Isometry3d* X) {
  const std::regex p_re("pose X_SO: p = (\\S+) (\\S+) (\\S+) m");
  const std::regex q_re("quat_wxyz: (\\S+) (\\S+) (\\S+) (\\S+)");
  std::smatch p, q;
  if (!std::regex_search(out, p, p_re) || !std::regex_search(out, q, q_re)) return false;
  X->setIdentity();
  X->translation() = Eigen::Vector3d(std::stod(p[1]), std::stod(p[2]), std::stod(p[3]));
  X->linear() =
      Eigen::Quaterniond(std::stod(q[1]), std::stod(q[2]), std::stod(q[3]), std::stod(q[4]))
          .normalized()
          .toRotationMatrix();
  return true;
}

class PerceptionCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = ::clever::test::SuiteTempDir("clever_perception_cli_");
    // The model scan: fine steps (0.25 deg beams, 0.1 deg of tilt per line), seed 1.
    model_scan_ = RunClever("scan " + Scene() + " --out " + (dir_ / "model_scan").string() +
                            " --seed 1 --resolution-deg 0.25 --tilt-step-deg 0.1" + kCupSweep);
    // The model of cup_2 (at 1.6, 0, 0.75 on the table top at 0.75): a box around it from 10 mm
    // below the table top, the table plane removed. Frame O: origin (1.6, 0, 0.74).
    model_ = RunClever("model-from-scan " + (dir_ / "model_scan/scan.ply").string() +
                       " --crop 1.52,-0.08,0.74,1.68,0.08,0.87 --remove-plane --out " +
                       (dir_ / "cup.ply").string());
    // The second scan: another seed, the same fine steps.
    scene_scan_ = RunClever("scan " + Scene() + " --out " + (dir_ / "scene_scan").string() +
                            " --seed 2 --resolution-deg 0.25 --tilt-step-deg 0.1" + kCupSweep);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string Localise(const std::string& guess) {
    return "localise " + (dir_ / "cup.ply").string() + " " +
           (dir_ / "scene_scan/scan.ply").string() + " --guess " + guess;
  }

  // The true X_SO of the model frame O in the second scan: O rides on cup_2, placed at
  // X_W_O0 = (1.6, 0, 0.74) when the model was scanned.
  static Eigen::Isometry3d TrueModelPose(const std::string& cup) {
    Eigen::Isometry3d X_WO0 = Eigen::Isometry3d::Identity();
    X_WO0.translation() = Eigen::Vector3d(1.6, 0.0, 0.74);
    const Eigen::Isometry3d X_W_cup_model =
        FromJson(ReadJson(dir_ / "model_scan/scan.json")["X_W_objects"]["cup_2"]);
    const Eigen::Isometry3d X_W_cup_now =
        FromJson(ReadJson(dir_ / "scene_scan/scan.json")["X_W_objects"][cup]);
    return X_W_cup_now * X_W_cup_model.inverse() * X_WO0;
  }

  static inline fs::path dir_;
  static inline ::clever::test::CommandResult model_scan_, model_, scene_scan_;
};

TEST_F(PerceptionCli, ScanWritesTheCloudAndASidecarWithTheTruePosesOfTheCups) {
  ASSERT_EQ(model_scan_.exit_code, 0) << model_scan_.output;
  std::cout << model_scan_.output;
  EXPECT_TRUE(fs::exists(dir_ / "model_scan/scan.ply"));
  EXPECT_TRUE(fs::exists(dir_ / "model_scan/scan.pcd"));
  const nlohmann::json info = ReadJson(dir_ / "model_scan/scan.json");
  EXPECT_EQ(info["format"], "clever-scan-1");
  EXPECT_EQ(info["seed"], 1);
  EXPECT_EQ(info["scanner"]["angular_resolution_deg"], 0.25);
  EXPECT_EQ(info["scanner"]["field_of_view_deg"], 100.0);  // the LMS 200's 0.25 deg mode
  EXPECT_GT(info["points"].get<int>(), 10000);
  // cup_2 rests where the MJCF puts it (1.6, 0, 0.75; its foot settles by micrometres): 1 mm.
  const Eigen::Isometry3d X_W_cup2 = FromJson(info["X_W_objects"]["cup_2"]);
  EXPECT_LT((X_W_cup2.translation() - Eigen::Vector3d(1.6, 0.0, 0.75)).norm(), 1e-3);
  EXPECT_NE(model_scan_.output.find("cup_2: "), std::string::npos);
}

TEST_F(PerceptionCli, TheModelIsCutFromTheScanAboveTheTable) {
  ASSERT_EQ(model_.exit_code, 0) << model_.output;
  std::cout << model_.output;
  const std::regex n_re("(\\d+) in the model");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(model_.output, m, n_re)) << model_.output;
  EXPECT_GT(std::stoi(m[1]), 150);
  EXPECT_NE(model_.output.find("on the table plane removed"), std::string::npos);
}

TEST_F(PerceptionCli, LocalisesTheCupInASecondScanWithinFiveMillimetresAndTwoDegrees) {
  ASSERT_EQ(scene_scan_.exit_code, 0) << scene_scan_.output;
  ASSERT_EQ(model_.exit_code, 0) << model_.output;
  // Guesses 2.8 cm / 10 deg and 3 cm / 15 deg off the truth (1.6, 0, 0.74, yaw 0). Measured
  // 0.65 mm / 0.48 deg (upright point-to-plane); the bound is the 5 mm / 2 deg, tighter
  // than ten times that.
  for (const char* guess : {"1.62,-0.02,0.74,10", "1.63,0,0.74,15"}) {
    SCOPED_TRACE(guess);
    const auto r = RunClever(Localise(guess));
    std::cout << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("recognised: yes"), std::string::npos);
    Eigen::Isometry3d X_SO = Eigen::Isometry3d::Identity();
    ASSERT_TRUE(ParsePose(r.output, &X_SO)) << r.output;
    const Eigen::Isometry3d X_true = TrueModelPose("cup_2");
    const double err_m = (X_SO.translation() - X_true.translation()).norm();
    const double err_rad = Eigen::AngleAxisd(X_SO.linear() * X_true.linear().transpose()).angle();
    std::printf("pose error %.2f mm %.2f deg\n", 1e3 * err_m, err_rad / kDeg);
    EXPECT_LT(err_m, 5e-3);
    EXPECT_LT(err_rad, 2.0 * kDeg);
  }
}

TEST_F(PerceptionCli, TheWorkpieceIsNotRecognisedAsTheCup) {
  ASSERT_EQ(model_.exit_code, 0) << model_.output;
  // The workpiece block (160 x 100 x 60 mm) at (1.95, -0.3, 0.78) on the table: measured MSE
  // 2.89e-4 m^2, ten times the threshold 3e-5 (its surface MSE, 2.24e-5, 2.5 times its own).
  const auto r = RunClever(Localise("1.95,-0.3,0.75,0"));
  std::cout << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("recognised: no"), std::string::npos);
}

TEST_F(PerceptionCli, AScanFromAnotherBasePoseRecordsThatPoseAndSeesTheTableFromThere) {
  const fs::path out = dir_ / "side_scan";
  const auto r = RunClever("scan " + Scene() + " --out " + out.string() +
                           " --base 0.6,-1.6,58 --tilt-start-deg 12 --tilt-end-deg 30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json info = ReadJson(out / "scan.json");
  const auto& pose = info["platform_pose_W"];
  EXPECT_NEAR(pose["x_m"].get<double>(), 0.6, 1e-6);
  EXPECT_NEAR(pose["y_m"].get<double>(), -1.6, 1e-6);
  EXPECT_NEAR(pose["phi_rad"].get<double>(), 58.0 * kDeg, 1e-6);
  // From there the head looks at the table's cups (1.9 m away, 58 deg to the left of +x).
  EXPECT_NE(r.output.find("cup_2: "), std::string::npos) << r.output;
  const auto bad =
      RunClever("scan " + Scene() + " --out " + (dir_ / "bad_base").string() + " --base 0.6,-1.6");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--base '0.6,-1.6' has 2 numbers"), std::string::npos) << bad.output;
}

TEST_F(PerceptionCli, BadInputExitsWithTwoNamingTheOptionOrFile) {
  const auto guess = RunClever(Localise("1.6,0,0.74"));
  EXPECT_EQ(guess.exit_code, 2);
  EXPECT_NE(guess.output.find("--guess '1.6,0,0.74' has 3 numbers"), std::string::npos)
      << guess.output;
  const auto crop = RunClever("model-from-scan " + (dir_ / "model_scan/scan.ply").string() +
                              " --crop 1,1,1,0,0,0 --out " + (dir_ / "x.ply").string());
  EXPECT_EQ(crop.exit_code, 2);
  EXPECT_NE(crop.output.find("--crop"), std::string::npos) << crop.output;
  const auto missing = RunClever("localise " + (dir_ / "none.ply").string() + " " +
                                 (dir_ / "none.ply").string() + " --guess 0,0,0,0");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("none.ply: no such file"), std::string::npos) << missing.output;
  const auto scene = RunClever("scan " + Scene() + ".txt --out " + (dir_ / "bad").string());
  EXPECT_EQ(scene.exit_code, 2) << scene.output;
}

}  // namespace
