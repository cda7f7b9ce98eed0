// The taught-motion file: what is written reads back to the same motion, and a hand-edited file
// with a mistake fails naming the file, the line and the key.
#include "clever/runner/taught_motion_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/error.h"

namespace clever::runner {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class TaughtMotionFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() /
             ("clever_taught_motion_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  void WriteText(const std::string& text) { std::ofstream(path_) << text; }

  std::string path_;
};

skills::TaughtMotion Motion() {
  skills::TaughtMotion m;
  Transform X_WO;
  X_WO.p = Eigen::Vector3d(1.6, 0.0, 0.74);
  X_WO.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Transform X_WT;
  X_WT.p = Eigen::Vector3d(1.5, 0.05, 0.85);
  X_WT.R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  m.Append(skills::TaughtMotion::Relative(0.0, "cup", X_WO, X_WT, 0.05, "approach"));
  X_WT.p.z() += 0.1;
  m.Append(skills::TaughtMotion::Relative(1.25, "cup", X_WO, X_WT, 0.0, "grasp"));
  m.Append(
      skills::TaughtMotion::Relative(4.0, skills::kWorldFrame, Transform{}, X_WT, 0.0, "lift"));
  return m;
}

TEST_F(TaughtMotionFile, WhatIsWrittenReadsBackToTheSameMotion) {
  const skills::TaughtMotion m = Motion();
  WriteTaughtMotionFile(path_, m, "taught by the test\nsecond line");
  const skills::TaughtMotion back = ReadTaughtMotionFile(path_);
  ASSERT_EQ(back.waypoints().size(), m.waypoints().size());
  for (std::size_t i = 0; i < m.waypoints().size(); ++i) {
    const skills::TaughtWaypoint& a = m.waypoints()[i];
    const skills::TaughtWaypoint& b = back.waypoints()[i];
    EXPECT_EQ(b.t_s, a.t_s);
    EXPECT_EQ(b.frame, a.frame);
    EXPECT_EQ(b.phase, a.phase);
    EXPECT_EQ(b.gripper_opening_m, a.gripper_opening_m);
    EXPECT_LT((b.X_FT.p - a.X_FT.p).norm(), 1e-15) << i;  // 17 digits
    EXPECT_LT((b.X_FT.R - a.X_FT.R).norm(), 1e-14) << i;
  }
  std::ifstream in(path_);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# taught by the test");
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
}

TEST_F(TaughtMotionFile, TheGuisWaypointsAreMarkedAndTheLedOnesWrittenAsBefore) {
  skills::TaughtMotion m = Motion();
  skills::TaughtWaypoint w = m.waypoints().back();
  w.t_s = 5.0;
  w.phase = "transfer";
  w.by_gui = true;
  m.Append(w);
  WriteTaughtMotionFile(path_, m, "gui and led");
  std::ifstream in(path_);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // One `source:` line, the GUI's; the led waypoints carry none (the format of a led-only file
  // is unchanged).
  EXPECT_EQ(text.find("source:"), text.rfind("source:"));
  EXPECT_THAT(text, HasSubstr("source: \"gui\""));
  const skills::TaughtMotion back = ReadTaughtMotionFile(path_);
  ASSERT_EQ(back.waypoints().size(), 4u);
  EXPECT_FALSE(back.waypoints()[0].by_gui);
  EXPECT_FALSE(back.waypoints()[2].by_gui);
  EXPECT_TRUE(back.waypoints()[3].by_gui);
}

TEST_F(TaughtMotionFile, AFileOfTheShippedTeachingRunReadsAsLedOnly) {
  const skills::TaughtMotion m =
      ReadTaughtMotionFile(std::string(CLEVER_SOURCE_DIR) + "/scenarios/taught/cup.taught.yaml");
  ASSERT_FALSE(m.empty());
  for (const auto& w : m.waypoints()) EXPECT_FALSE(w.by_gui);
}

TEST_F(TaughtMotionFile, ASourceOtherThanGuiOrLedNamesItsKey) {
  WriteText(
      "format: clever-taught-motion\nversion: 1\nwaypoints:\n"
      "  - {t_s: 0, frame: W, p_FT_m: [0, 0, 1], quat_FT_wxyz: [1, 0, 0, 0],\n"
      "     gripper_opening_m: 0.05, phase: approach, source: mouse}\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(HasSubstr("waypoints.0.source")));
}

TEST_F(TaughtMotionFile, AnEditedFileReadsWithFramesAndPhasesByName) {
  WriteText(
      "format: clever-taught-motion\nversion: 1\nwaypoints:\n"
      "  - {t_s: 0, frame: cup, p_FT_m: [-0.1, 0, 0.1], quat_FT_wxyz: [1, 0, 0, 0], "
      "gripper_opening_m: 0.05, phase: approach}\n"
      "  - {t_s: 2, frame: container, p_FT_m: [0, 0, 0.15], quat_FT_wxyz: [0.7071068, 0, "
      "0.7071068, 0], phase: place}\n");
  const skills::TaughtMotion m = ReadTaughtMotionFile(path_);
  EXPECT_EQ(m.frames(), (std::vector<std::string>{"cup", "container"}));
  EXPECT_NEAR(m.waypoints()[1].X_FT.R(0, 2), 1.0, 1e-6);  // a quarter turn about y
}

TEST_F(TaughtMotionFile, MistakesAreErrorsNamingTheFileLineAndKey) {
  const std::string head = "format: clever-taught-motion\nversion: 1\nwaypoints:\n";
  const std::string ok =
      "  - {t_s: 1, frame: cup, p_FT_m: [0, 0, 0.1], quat_FT_wxyz: [1, 0, 0, 0]}\n";
  WriteText(head + ok + "  - {t_s: 2, frame: cup, p_FT_m: [0, 0, 0.1], quat_FT_wxyz: [1, 0, 0]}\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(path_ + ":5"),
                                              HasSubstr("waypoints.1.quat_FT_wxyz"),
                                              HasSubstr("3 numbers (expected 4"))));
  WriteText(head + ok +
            "  - {t_s: 2, frame: cup, p_FT_m: [0, 0, 0.1], quat_FT_wxyz: [1, 0, 0, 1]}\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(":5"), HasSubstr("norm 1.41"))));
  WriteText(head + ok + "  - {t_s: 0.5, frame: cup, p_FT_m: [0, 0, 0.1]}\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(":5"), HasSubstr("waypoints.1"),
                                              HasSubstr("is before the previous"))));
  WriteText(head + "  - {t_s: 1, frame: cup, p_FT_m: [0, 0, 0.1], gripper: 0.05}\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(AllOf(HasSubstr(":4"), HasSubstr("gripper"))));
  WriteText("format: clever-scenario\nversion: 1\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr(":1"), HasSubstr("expected 'clever-taught-motion'"))));
  WriteText("- 1\n- 2\n");
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(HasSubstr("must be a map")));
}

}  // namespace
}  // namespace clever::runner

namespace clever::runner {
namespace {

class TaughtPosesFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() /
             ("clever_taught_poses_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  std::string path_;
};

TEST_F(TaughtPosesFile, WhereTheObjectAndThePlatformStoodWhenTaughtReadsBack) {
  skills::TaughtMotion m = Motion();
  Transform X_WO;
  X_WO.p = Eigen::Vector3d(0.6, 0.08, 0.755);
  X_WO.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.SetTaughtFramePose("cup", X_WO);
  m.SetTaughtPlatformPose({0.1, -0.2, 0.05});
  WriteTaughtMotionFile(path_, m, "");
  const skills::TaughtMotion back = ReadTaughtMotionFile(path_);
  ASSERT_TRUE(back.taught_platform_pose().has_value());
  EXPECT_DOUBLE_EQ(back.taught_platform_pose()->y_m, -0.2);
  ASSERT_EQ(back.taught_frame_poses().count("cup"), 1u);
  EXPECT_TRUE(back.taught_frame_poses().at("cup").p.isApprox(X_WO.p, 1e-15));
  EXPECT_TRUE(back.taught_frame_poses().at("cup").R.isApprox(X_WO.R, 1e-14));
}

TEST_F(TaughtPosesFile, AFileWithoutTheTaughtPosesStillReads) {
  WriteTaughtMotionFile(path_, Motion(), "");
  const skills::TaughtMotion back = ReadTaughtMotionFile(path_);
  EXPECT_FALSE(back.taught_platform_pose().has_value());
  EXPECT_TRUE(back.taught_frame_poses().empty());
}

TEST_F(TaughtPosesFile, ATaughtPlatformPoseOfTwoNumbersNamesItsKey) {
  std::string text = TaughtMotionYaml(Motion(), "");
  text.replace(text.find("waypoints:"), 10, "taught_platform_pose: [1, 2]\nwaypoints:");
  std::ofstream(path_) << text;
  EXPECT_THAT([&] { (void)ReadTaughtMotionFile(path_); },
              ThrowsMessage<InputError>(HasSubstr("taught_platform_pose")));
}

}  // namespace
}  // namespace clever::runner
