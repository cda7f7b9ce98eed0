#pragma once
// A file path in a directory of this test process alone: ctest runs tests in parallel, each test
// in its own process, so a shared directory would let one test overwrite another's file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace clever::perception::test {

inline std::string TempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  const auto dir = std::filesystem::temp_directory_path() /
                   ("clever_perception_test_" + std::to_string(::getpid()) + "_" + test);
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace clever::perception::test
