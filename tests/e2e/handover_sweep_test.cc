// A bounded subset of the randomised hand-over sweeps (issue 15): each shipped
// sweeps/handover_*.sweep.yaml with its 350 samples cut to 6 (latin hypercube over the same
// ranges, the same seed), run by `clever sweep`. The property of every hand-over: no premature
// release, no drop the robot caused, and every release within 1 s of sustained full support. The
// full 1,050 are a benchmark (docs/skills.md gives the command and the figures).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;

const std::string kSource = ::clever::test::kSourceDir;

class HandoverSweep : public ::clever::test::TempDirTest,
                      public ::testing::WithParamInterface<const char*> {
 protected:
  HandoverSweep() : TempDirTest("clever_handover_sweep_") {}
};

/// results.csv as rows of name -> text.
std::vector<std::map<std::string, std::string>> ReadRows(const fs::path& csv) {
  std::istringstream in(ReadFile(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream h(line);
    for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::map<std::string, std::string> row;
    std::string c;
    for (std::size_t i = 0; i < names.size() && std::getline(r, c, ','); ++i) row[names[i]] = c;
    rows.push_back(row);
  }
  return rows;
}

TEST_P(HandoverSweep, NoHandOverReleasesEarlyOrDropsAndEachReleaseComesWithinOneSecond) {
  const std::string name = GetParam();
  std::string spec = ReadFile(kSource + "/sweeps/" + name + ".sweep.yaml");
  ASSERT_FALSE(spec.empty());
  spec = std::regex_replace(spec, std::regex("samples: 350"), "samples: 6");
  spec = std::regex_replace(spec, std::regex("base: \\.\\./"), "base: " + kSource + "/");
  const std::string file = Out("subset.sweep.yaml");
  std::ofstream(file) << spec;
  const auto r = RunClever("sweep " + file + " --jobs 2 --out " + Out("sweep"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(RunClever("sweep collect " + Out("sweep")).exit_code, 0);
  const auto rows = ReadRows(fs::path(Out("sweep")) / "results.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& row : rows) {
    const std::string& v = row.at("variant");
    EXPECT_EQ(row.at("complete"), "true") << v;
    EXPECT_EQ(std::stod(row.at("handover_premature_release")), 0.0) << v;
    EXPECT_EQ(std::stod(row.at("handover_drop_by_robot")), 0.0) << v;
    // A release inside a run of sustained full support comes within 1 s of its start.
    EXPECT_LT(std::stod(row.at("handover_release_delay_s")), 1.0) << v;
    // Sustained full support that the skill could still act on is released within 1 s.
    EXPECT_LT(std::stod(row.at("handover_full_unreleased_max_s")), 1.0) << v;
  }
}

INSTANTIATE_TEST_SUITE_P(Sweeps, HandoverSweep,
                         ::testing::Values("handover_1kg", "handover_5kg", "handover_10kg"));

}  // namespace
