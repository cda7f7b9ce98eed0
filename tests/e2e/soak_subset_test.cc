// A bounded subset of the soak (issue 18): sweeps/soak_faults.sweep.yaml with its 1,000 random
// variants cut to 16 (the same ranges, the same seed), run by `clever sweep`. The property of every
// variant: it ends with a summary (no crash), every metric in it is a finite number (no NaN), and a
// run that did not complete says why. The full 1,000 are a benchmark (docs/robustness.md, "Soak").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_util.h"

namespace clever::test {
namespace {

class SoakSubset : public TempDirTest {
 protected:
  SoakSubset() : TempDirTest("clever_soak_") {}
};

TEST_F(SoakSubset, EveryVariantEndsWithASummaryOfFiniteNumbersAndEveryFailureSaysWhy) {
  std::string spec = ReadFile(std::string(kSourceDir) + "/sweeps/soak_faults.sweep.yaml");
  ASSERT_FALSE(spec.empty());
  spec = std::regex_replace(spec, std::regex("samples: 1000"), "samples: 16");
  spec = std::regex_replace(spec, std::regex("base: \\.\\./"),
                            "base: " + std::string(kSourceDir) + "/");
  const std::string file = Out("subset.sweep.yaml");
  std::ofstream(file) << spec;
  const CommandResult r = RunClever("sweep " + file + " --jobs 2 --out " + Out("sweep"));
  // 0: every variant passed; 1: some did not (a crossed envelope fails a run): both are results.
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;
  int variants = 0;
  for (const auto& entry : fs::directory_iterator(Out("sweep"))) {
    if (!entry.is_directory()) continue;
    ++variants;
    const std::string name = entry.path().filename().string();
    std::ifstream in(entry.path() / "summary.json");
    ASSERT_TRUE(in.good()) << name << ": no summary";
    const nlohmann::json s = nlohmann::json::parse(in);
    if (!s["complete"].get<bool>()) {
      EXPECT_FALSE(s["failure"].get<std::string>().empty()) << name;
      EXPECT_TRUE(fs::exists(entry.path() / "trajectory.partial.csv")) << name;
    }
    // "physics became unstable" would be a NaN or a blow-up: none in the soak.
    EXPECT_EQ(s["failure"].get<std::string>().find("unstable"), std::string::npos) << name;
    for (const auto& [key, value] : s["metrics"].items()) {
      ASSERT_TRUE(value.is_number()) << name << ": " << key << " = " << value;
      EXPECT_TRUE(std::isfinite(value.get<double>())) << name << ": " << key;
    }
  }
  EXPECT_EQ(variants, 16);
}

}  // namespace
}  // namespace clever::test
