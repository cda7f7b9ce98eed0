#include "clever/core/data_root.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace clever {
namespace {
namespace fs = std::filesystem;

/// Sets (or, with nullopt, unsets) CLEVER_DATA_DIR for one test and restores it after.
class DataDirEnv {
 public:
  explicit DataDirEnv(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("CLEVER_DATA_DIR")) old_ = old;
    if (value) {
      setenv("CLEVER_DATA_DIR", value->c_str(), 1);
    } else {
      unsetenv("CLEVER_DATA_DIR");
    }
  }
  ~DataDirEnv() {
    if (old_) {
      setenv("CLEVER_DATA_DIR", old_->c_str(), 1);
    } else {
      unsetenv("CLEVER_DATA_DIR");
    }
  }
  DataDirEnv(const DataDirEnv&) = delete;
  DataDirEnv& operator=(const DataDirEnv&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST(DataRoot, InTheBuildTreeIsBuildShareCleverLinkedToTheSourceTree) {
  const DataDirEnv env(std::nullopt);
  const fs::path root = DataRoot();
  // This test binary is BUILD/tests/core_tests: the data is BUILD/share/clever, as for
  // BUILD/tools/clever.
  EXPECT_TRUE(fs::equivalent(root, fs::path(CLEVER_BINARY_DIR) / "share" / "clever")) << root;
  EXPECT_TRUE(fs::equivalent(root / "models" / "clever.xml",
                             fs::path(CLEVER_SOURCE_DIR) / "models" / "clever.xml"));
  EXPECT_TRUE(fs::equivalent(root / "scenarios" / "demo_push.yaml",
                             fs::path(CLEVER_SOURCE_DIR) / "scenarios" / "demo_push.yaml"));
  EXPECT_TRUE(fs::exists(root / "tools" / "plot"));
  EXPECT_TRUE(fs::exists(root / "sweeps"));
}

TEST(DataRoot, CleverDataDirOverridesTheExecutablesPrefix) {
  const fs::path dir =
      fs::temp_directory_path() / ("clever_data_root_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "models");
  const DataDirEnv env(dir.string());
  EXPECT_EQ(DataRoot(), dir);
  fs::remove_all(dir);
}

TEST(DataRoot, CleverDataDirWithoutModelsIsAnErrorNamingIt) {
  const DataDirEnv env("/nonexistent/clever/share");
  EXPECT_THAT([] { (void)DataRoot(); },
              testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr(
                  "CLEVER_DATA_DIR is '/nonexistent/clever/share', which holds no models/")));
}

TEST(DataRoot, AnEmptyCleverDataDirIsIgnored) {
  const DataDirEnv env("");
  EXPECT_TRUE(fs::equivalent(DataRoot(), fs::path(CLEVER_BINARY_DIR) / "share" / "clever"));
}

}  // namespace
}  // namespace clever
