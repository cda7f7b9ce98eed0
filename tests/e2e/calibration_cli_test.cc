// Payload calibration end to end (issue 5): `clever run` of the calibration scenarios, their
// summary metrics against the MJCF's truth, the determinism of a calibration run, and a refused
// pose set failing the run (exit 1) with the skill's message in summary.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
const std::string kSource = ::clever::test::kSourceDir;

/// The exit code of `clever ARGS`; its output is not kept.
int RunClever(const std::string& args) { return ::clever::test::RunClever(args).exit_code; }

nlohmann::json Summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

class CalibrationCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = ::clever::test::SuiteTempDir("clever_calibration_");
    gripper_rc_ = RunClever("run " + kSource + "/scenarios/calibration.yaml --out " +
                            (dir_ / "gripper").string());
    payload_rc_ = RunClever("run " + kSource + "/scenarios/calibration_payload_5kg.yaml --out " +
                            (dir_ / "payload").string());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
  static int gripper_rc_, payload_rc_;
};
fs::path CalibrationCli::dir_;
int CalibrationCli::gripper_rc_ = -1;
int CalibrationCli::payload_rc_ = -1;

void ExpectWithinIssueLimits(const nlohmann::json& m, double true_mass_kg) {
  EXPECT_NEAR(m["calibration_mass_true_kg"].get<double>(), true_mass_kg, 1e-3);
  EXPECT_LE(m["calibration_mass_error_kg"].get<double>(), std::max(0.01 * true_mass_kg, 0.02));
  EXPECT_LE(m["calibration_com_error_m"].get<double>(), 3e-3);
  EXPECT_LE(m["calibration_poses"].get<double>(), 8.0);
  EXPECT_LT(m["calibration_time_s"].get<double>(), 20.0);
  EXPECT_GT(m["calibration_total_time_s"].get<double>(), m["calibration_time_s"].get<double>());
  EXPECT_LT(m["calibration_condition_force"].get<double>(), 30.0);
  EXPECT_LT(m["calibration_condition_torque"].get<double>(), 30.0);
  EXPECT_LT(m["user_max_force_no_contact_N"].get<double>(), 1.0);
  // The controllers compensate with the estimate (refined on-line when enabled), not the truth:
  // the model is the on-line estimate the last control tick handed over (the estimate itself
  // moves on after that tick, by up to about a gram, depending on the noise).
  if (m.contains("online_payload_mass_kg")) {
    EXPECT_EQ(m["payload_model_mass_kg"].get<double>(),
              m["online_payload_mass_set_kg"].get<double>());
  } else {
    EXPECT_EQ(m["payload_model_mass_kg"].get<double>(), m["calibration_mass_kg"].get<double>());
  }
}

TEST_F(CalibrationCli, GripperAloneMeetsTheIssueLimits) {
  ASSERT_EQ(gripper_rc_, 0);
  const auto s = Summary(dir_ / "gripper");
  EXPECT_TRUE(s["passed"].get<bool>());
  ExpectWithinIssueLimits(s["metrics"], 1.2);
  EXPECT_EQ(s["metrics"]["calibration_payload_carried"].get<double>(), 0.0);
}

TEST_F(CalibrationCli, FiveKilogramPayloadMeetsTheIssueLimitsAndTheOnlineEstimateStaysClose) {
  ASSERT_EQ(payload_rc_, 0);
  const auto s = Summary(dir_ / "payload");
  const auto& m = s["metrics"];
  ExpectWithinIssueLimits(m, 6.2);
  EXPECT_EQ(m["calibration_payload_carried"].get<double>(), 1.0);
  EXPECT_GT(m["online_payload_updates"].get<double>(), 1000.0);
  EXPECT_LE(m["online_payload_mass_error_kg"].get<double>(), 0.062);
  EXPECT_LE(m["online_payload_com_error_m"].get<double>(), 3e-3);
}

TEST_F(CalibrationCli, TheModeColumnShowsTheCalibration) {
  const std::string csv = ReadFile(dir_ / "gripper" / "trajectory.csv");
  ASSERT_FALSE(csv.empty());
  // The skill has the arm from t = 0: the row of t = 0.25 s (the second data row) has mode 3 (the
  // last column).
  const auto first_row = csv.find('\n', csv.find('\n') + 1) + 1;
  const auto row_end = csv.find('\n', first_row);
  const std::string row = csv.substr(first_row, row_end - first_row);
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "3") << row;
}

TEST_F(CalibrationCli, ACalibrationRunIsDeterministic) {
  ASSERT_EQ(gripper_rc_, 0);
  ASSERT_EQ(RunClever("run " + kSource + "/scenarios/calibration.yaml --out " +
                      (dir_ / "again").string()),
            0);
  EXPECT_EQ(ReadFile(dir_ / "gripper" / "trajectory.csv"),
            ReadFile(dir_ / "again" / "trajectory.csv"));
  EXPECT_EQ(Summary(dir_ / "gripper")["metrics"]["calibration_mass_kg"].get<double>(),
            Summary(dir_ / "again")["metrics"]["calibration_mass_kg"].get<double>());
}

TEST_F(CalibrationCli, ADegeneratePoseSetFailsTheRunWithTheSkillsMessage) {
  // Three poses turning only j7 (about the approach axis, with gravity across it at home) plus a
  // repeat: the gravity directions lie on one circle's arc of 0.02 rad, far too close together.
  const int rc = RunClever(
      "run " + kSource + "/scenarios/calibration.yaml --out " + (dir_ / "degenerate").string() +
      " --set 'calibration.pose_offsets_rad=[[0,0,0,0,0,0,0],[0,0,0,0,0,0,0.01],"
      "[0,0,0,0,0,0,0.02]]'");
  EXPECT_EQ(rc, 1);
  const auto s = Summary(dir_ / "degenerate");
  EXPECT_FALSE(s["complete"].get<bool>());
  EXPECT_FALSE(s["passed"].get<bool>());
  const std::string failure = s["failure"].get<std::string>();
  EXPECT_NE(failure.find("calibration refused"), std::string::npos) << failure;
  EXPECT_FALSE(fs::exists(dir_ / "degenerate" / "trajectory.csv"));
}

}  // namespace
