// Golden trajectories (issue 18, results that look valid but are not): a golden file that lacks
// columns of the run, repeats a column, or comes with Windows line ends or a byte-order mark.
#include "clever/runner/golden.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/error.h"

namespace clever::runner {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class GoldenFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p =
        fs::temp_directory_path() /
        ("clever_golden_" + std::to_string(::getpid()) + "_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name);
    std::ofstream(p, std::ios::binary) << text;
    written_.push_back(p);
    return p.string();
  }
  void TearDown() override {
    for (const fs::path& p : written_) fs::remove(p);
  }
  std::vector<fs::path> written_;
};

TEST_F(GoldenFile, AGoldenFileLackingColumnsOfTheRunDoesNotMatch) {
  const CsvTable run = ReadCsv(Write("run.csv", "t,x,y\n0,1,2\n1,1,2\n"));
  const CsvTable only_t = ReadCsv(Write("golden.csv", "t\n0\n1\n"));
  const GoldenComparison c = CompareTrajectories(only_t, run, Tolerances{});
  EXPECT_FALSE(c.equal_within_tolerance);
  EXPECT_THAT(c.messages,
              ::testing::Contains(HasSubstr("column x is in the run but not in the golden")));
  EXPECT_TRUE(CompareTrajectories(run, run, Tolerances{}).equal_within_tolerance);
}

TEST_F(GoldenFile, AColumnGivenTwiceIsAnErrorNamingBothPositions) {
  const std::string p = Write("dup.csv", "t,x,x\n0,1,2\n");
  EXPECT_THAT([&] { (void)ReadCsv(p); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr(p + ":1"), HasSubstr("x"), HasSubstr("columns 2 and 3"))));
}

TEST_F(GoldenFile, WindowsLineEndsAndAByteOrderMarkReadAsTheSameTable) {
  const CsvTable unix_table = ReadCsv(Write("unix.csv", "t,x\n0,1.5\n1,2.5\n"));
  const CsvTable windows = ReadCsv(Write("windows.csv", "\xEF\xBB\xBFt,x\r\n0,1.5\r\n1,2.5\r\n"));
  EXPECT_EQ(windows.columns, unix_table.columns);
  EXPECT_EQ(windows.rows, unix_table.rows);
}

TEST_F(GoldenFile, ADirectoryOrAnEndlessStreamIsNotAGoldenFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("clever_golden_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_THAT([&] { (void)ReadCsv(dir.string()); },
              ThrowsMessage<InputError>(HasSubstr("not a regular file")));
  EXPECT_THAT([&] { (void)ReadCsv("/dev/zero"); },
              ThrowsMessage<InputError>(HasSubstr("not a regular file")));
  fs::remove(dir);
}

}  // namespace
}  // namespace clever::runner
