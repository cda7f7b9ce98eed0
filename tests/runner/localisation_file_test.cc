// localisation.yaml: what a replay writes reads back to the same pose, and a quaternion of any
// length reads as the rotation it points at (the file's bad inputs:
// tests/render/scan_overlay_test.cc, through the overlay that reads it).
#include "clever/runner/localisation_file.h"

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

class LocalisationFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() /
             ("clever_localisation_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  std::string path_;
};

TEST_F(LocalisationFile, WhatAReplayWritesReadsBackToTheSamePose) {
  LocalisationRecord a;
  a.recognised = true;
  a.status = "recognised";
  a.X_WO.p = Eigen::Vector3d(1.6, 1.0 / 3.0, 0.75);
  a.X_WO.R = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  a.mse_m2 = 1.2e-6;
  a.hypotheses = 8;
  WriteLocalisationFile(path_, a);
  const LocalisationRecord b = ReadLocalisationFile(path_);
  EXPECT_TRUE(b.recognised);
  EXPECT_EQ(b.X_WO.p, a.X_WO.p);  // 17 digits
  EXPECT_LT((b.X_WO.R - a.X_WO.R).cwiseAbs().maxCoeff(), 1e-15);
  a.recognised = false;
  WriteLocalisationFile(path_, a);
  EXPECT_FALSE(ReadLocalisationFile(path_).recognised);
  fs::remove(path_);
  EXPECT_THAT([&] { (void)ReadLocalisationFile(path_); },
              ThrowsMessage<InputError>(HasSubstr(path_ + ": missing: ")));
}

// Found reading the reader for fuzz_localisation: the squared length of [1e300, 1e300, 0, 0]
// overflowed to infinity, the quaternion normalised to zero and the pose read as the identity (the
// model drawn unturned, no error). A quaternion is scaled by its largest component before its
// length is taken; one of no length is still refused.
TEST_F(LocalisationFile, AQuaternionOfAnyLengthReadsAsTheRotationItPointsAt) {
  const auto rotation = [&](const std::string& quat) {
    std::ofstream(path_, std::ios::trunc)
        << "recognised: true\np_WO_m: [1, 2, 3]\nquat_WO_wxyz: " << quat << "\n";
    return ReadLocalisationFile(path_).X_WO.R;
  };
  const Eigen::Matrix3d quarter_x =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const char* q :
       {"[1, 1, 0, 0]", "[1e300, 1e300, 0, 0]", "[1.7e308, 1.7e308, 0, 0]", "[1e-5, 1e-5, 0, 0]"}) {
    EXPECT_LT((rotation(q) - quarter_x).cwiseAbs().maxCoeff(), 1e-15) << q;
  }
  EXPECT_THAT(
      [&] { (void)rotation("[1e-300, 1e-300, 0, 0]"); },
      ThrowsMessage<InputError>(HasSubstr("key 'quat_WO_wxyz': a quaternion of no length")));
}

// Found by fuzz_localisation at its 397th input: a file without `recognised` (the key's letters
// changed) made yaml-cpp throw YAML::InvalidNode ("invalid node; first invalid key") out of the
// reader. Every key is looked up so that a missing one is a null value, refused naming the key.
TEST_F(LocalisationFile, AMissingKeyIsAnErrorNamingTheKey) {
  const std::string recognised = "recognised: true\n", p = "p_WO_m: [1, 2, 3]\n",
                    q = "quat_WO_wxyz: [1, 0, 0, 0]\n";
  const auto refused = [&](const std::string& text, const std::string& key) {
    std::ofstream(path_, std::ios::trunc) << text;
    EXPECT_THAT([&] { (void)ReadLocalisationFile(path_); },
                ThrowsMessage<InputError>(HasSubstr("key '" + key + "': ")))
        << text;
  };
  refused("fecognised: true\n" + p + q, "recognised");
  refused(p + q, "recognised");
  refused(recognised + q, "p_WO_m");
  refused(recognised + p, "quat_WO_wxyz");
  refused("", "p_WO_m");
}

}  // namespace
}  // namespace clever::runner
