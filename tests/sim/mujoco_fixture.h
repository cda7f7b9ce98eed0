// The MuJoCo-in-the-loop fixture of the sim tests: any warning MuJoCo reports through
// mju_user_warning while a test runs fails that test. Models are found under the source tree's
// models/ (CLEVER_SOURCE_DIR).
#ifndef CLEVER_TESTS_SIM_MUJOCO_FIXTURE_H_
#define CLEVER_TESTS_SIM_MUJOCO_FIXTURE_H_

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace clever::test {

/// `<source>/models/<rel>`.
inline std::string ModelPath(const std::string& rel) {
  return std::string(CLEVER_SOURCE_DIR) + "/models/" + rel;
}

/// Warnings MuJoCo reported through mju_user_warning since the running test began.
inline std::vector<std::string>& MujocoWarnings() {
  static std::vector<std::string> w;
  return w;
}
inline void RecordMujocoWarning(const char* msg) { MujocoWarnings().emplace_back(msg); }

/// Records MuJoCo's warnings while a test runs (restoring the previous handler after it) and adds
/// a failure for each one.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MujocoWarnings().clear();
    previous_ = mju_user_warning;
    mju_user_warning = RecordMujocoWarning;
  }
  void TearDown() override {
    mju_user_warning = previous_;
    for (const auto& w : MujocoWarnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }

 private:
  void (*previous_)(const char*) = nullptr;
};

}  // namespace clever::test

#endif  // CLEVER_TESTS_SIM_MUJOCO_FIXTURE_H_
