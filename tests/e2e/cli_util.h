// Helpers of the end-to-end tests: run a shell command or the `clever` executable (CLEVER_EXE)
// and capture its exit code and output, read a file, and a fixture with a per-test temporary
// directory.
#ifndef CLEVER_TESTS_E2E_CLI_UTIL_H_
#define CLEVER_TESTS_E2E_CLI_UTIL_H_

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace clever::test {

namespace fs = std::filesystem;

/// The source tree the tests were built from (scenarios/, models/, tests/golden/).
inline constexpr char kSourceDir[] = CLEVER_SOURCE_DIR;

struct CommandResult {
  int exit_code = -1;  // -1 when the command could not start or did not exit normally
  std::string output;  // stdout and stderr
};

/// Runs `cmd` through the shell with its stderr appended to stdout (`cmd 2>&1`).
inline CommandResult Shell(const std::string& cmd) {
  CommandResult r;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs `clever ARGS` (the shell splits and expands `args`).
inline CommandResult RunClever(const std::string& args) {
  return Shell(std::string(CLEVER_EXE) + " " + args);
}

/// The whole file, byte for byte; empty when it cannot be read.
inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh, empty directory `<tmp>/<prefix><pid>_<test name>` for each test, removed after it.
class TempDirTest : public ::testing::Test {
 protected:
  explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (prefix_ + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// A path inside the test's directory.
  std::string Out(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;

 private:
  std::string prefix_;
};

/// The columns of a trajectory.csv (or any CSV of numbers with a header row) by name.
inline std::map<std::string, std::vector<double>> ReadColumns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) names.push_back(name);
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i)
      cols[names[i]].push_back(std::stod(cell));
  }
  return cols;
}

/// The directory `<tmp>/<prefix><pid>`, created; the caller removes it. For runs that several tests
/// share (made in SetUpTestSuite, removed in TearDownTestSuite).
inline fs::path SuiteTempDir(const std::string& prefix) {
  const fs::path dir = fs::temp_directory_path() / (prefix + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

}  // namespace clever::test

#endif  // CLEVER_TESTS_E2E_CLI_UTIL_H_
