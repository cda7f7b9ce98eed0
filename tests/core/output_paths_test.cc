// Outputs that belong to one run and land where they were asked to: the output directory lock and
// the check of a scenario's or sweep's name (issue 18, "two runs with the same --out mix their
// files", "the scenario name can put outputs anywhere").
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/directory_lock.h"
#include "clever/core/error.h"
#include "clever/core/file_io.h"

namespace clever {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path TempDir(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("clever_lock_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(DirectoryLock, ASecondWriterOfTheSameDirectoryIsRefusedNamingTheOwner) {
  const fs::path d = TempDir("second");
  const DirectoryLock first(d.string(), "--out");
  try {
    const DirectoryLock second(d.string(), "--out");
    ADD_FAILURE() << "the second lock was granted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--out"));
    EXPECT_THAT(e.what(), HasSubstr(d.string() + ": another clever process (pid " +
                                    std::to_string(::getpid()) + ") is writing there"));
  }
  fs::remove_all(d);
}

TEST(DirectoryLock, TheDirectoryIsFreeAgainOnceTheLockIsGone) {
  const fs::path d = TempDir("free");
  { const DirectoryLock first(d.string(), "--out"); }
  EXPECT_NO_THROW(DirectoryLock(d.string(), "--out"));
  fs::remove_all(d);
}

TEST(DirectoryLock, ADirectoryThatCannotHoldTheLockFileIsBadInput) {
  EXPECT_THROW(DirectoryLock("/nonexistent/clever/dir", "--out"), InputError);
}

TEST(OutputName, APlainNameIsAcceptedAndAnythingThatLeavesRunsIsNot) {
  EXPECT_EQ(OutputNameProblem("zigzag_shunting"), "");
  EXPECT_EQ(OutputNameProblem("handover 10 kg.v2"), "");
  EXPECT_THAT(OutputNameProblem("../../x"), HasSubstr("path separator"));
  EXPECT_THAT(OutputNameProblem("/etc"), HasSubstr("path separator"));
  EXPECT_THAT(OutputNameProblem("a\\b"), HasSubstr("path separator"));
  EXPECT_THAT(OutputNameProblem(".."), HasSubstr("not a name of its own"));
  EXPECT_THAT(OutputNameProblem("."), HasSubstr("not a name of its own"));
  EXPECT_THAT(OutputNameProblem(""), HasSubstr("empty"));
  EXPECT_THAT(OutputNameProblem("two\nlines"), HasSubstr("control character"));
  EXPECT_THAT(OutputNameProblem(std::string(129, 'a')), HasSubstr("more than 128"));
}

}  // namespace
}  // namespace clever
