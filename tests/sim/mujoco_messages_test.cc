// MuJoCo's messages routed by the adapter (issue 18, paths: MUJOCO_LOG.TXT landed in the working
// directory; an error would wait for Enter on stdin and exit).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "clever/core/error.h"
#include "clever/sim/mujoco_handles.h"

namespace clever::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// Runs the test in an empty directory with MuJoCo's default (null) handlers, then restores both.
class MujocoMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    warning_ = mju_user_warning;
    error_ = mju_user_error;
    mju_user_warning = nullptr;
    mju_user_error = nullptr;
    cwd_ = fs::current_path();
    dir_ = fs::temp_directory_path() / ("clever_mjmsg_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(cwd_);
    fs::remove_all(dir_);
    mju_user_warning = warning_;
    mju_user_error = error_;
  }
  void (*warning_)(const char*) = nullptr;
  void (*error_)(const char*) = nullptr;
  fs::path cwd_, dir_;
};

TEST_F(MujocoMessages, AWarningGoesToStderrAndNoLogFileIsWritten) {
  RouteMujocoMessages();
  ::testing::internal::CaptureStderr();
  mju_warning_i("something odd at %d", 7);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, HasSubstr("MuJoCo warning: something odd at 7"));
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
}

TEST_F(MujocoMessages, AnErrorThrowsARunErrorInsteadOfExiting) {
  RouteMujocoMessages();
  try {
    mju_error_s("broken %s", "thing");
    ADD_FAILURE() << "mju_error returned";
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("MuJoCo error: broken thing"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
}

TEST_F(MujocoMessages, AHandlerAlreadyInstalledIsKept) {
  static int calls = 0;
  mju_user_warning = [](const char*) { ++calls; };
  RouteMujocoMessages();
  mju_warning("mine");
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace clever::sim
