// `clever settle`: every shipped keyframe is its model's rest state, so settling it again moves
// nothing; and bad input exits 2 naming what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"

namespace {

using ::clever::test::RunClever;

std::string Model(const std::string& rel) {
  return std::string(::clever::test::kSourceDir) + "/models/" + rel;
}

std::vector<double> Numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  double x = 0.0;
  while (in >> x) v.push_back(x);
  return v;
}

// The first qpos="..." of `text` (in the model file: the `home` keyframe's).
std::vector<double> Qpos(const std::string& text) {
  const std::regex re("qpos=\"([^\"]+)\"");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return {};
  return Numbers(m[1]);
}

struct Scene {
  const char* file;
  const char* payload;
};

class SettleCli : public ::testing::TestWithParam<Scene> {};

TEST_P(SettleCli, TheShippedKeyframeIsAlreadyAtRest) {
  const Scene& s = GetParam();
  std::string args = "settle " + Model(s.file);
  if (*s.payload != '\0') args += std::string(" --payload ") + s.payload;
  const auto r = RunClever(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<double> settled = Qpos(r.output);
  const std::vector<double> key = Qpos(::clever::test::ReadFile(Model(s.file)));
  ASSERT_EQ(settled.size(), key.size()) << r.output;
  double worst = 0.0;
  for (std::size_t i = 0; i < key.size(); ++i) {
    // Not the platform's x, y (Reset places the platform) nor the wheels' angles (they roll
    // freely: they carry no state that matters).
    if (i == 0 || i == 1 || i == 7 || i == 8) continue;
    worst = std::max(worst, std::abs(settled[i] - key[i]));
  }
  std::printf("%s: keyframe moved by at most %.2e when settled for 3 s\n", s.file, worst);
  // The keyframes are printed to 1e-10; settling from one moves it by round-off and the
  // contacts' last creep, measured at most 4.4e-8 (m or rad; 0 without a payload). A keyframe
  // not at rest moves by 1e-5 and more (the platform sinks 0.16 mm on the sprung casters).
  EXPECT_LT(worst, 1e-6) << s.file;
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenes, SettleCli,
    ::testing::Values(Scene{"clever.xml", ""}, Scene{"scenes/factory_hall.xml", ""},
                      Scene{"scenes/grasp_workpiece.xml", ""},
                      Scene{"scenes/payload_1kg.xml", "payload_1kg"},
                      Scene{"scenes/payload_5kg.xml", "payload_5kg"},
                      Scene{"scenes/payload_10kg.xml", "payload_10kg"},
                      Scene{"scenes/handover_cylinder_0_5kg.xml", "handover_cylinder"}));

TEST(SettleCliInput, AnUnknownPayloadBodyOrAMissingModelExitsTwo) {
  const auto body = RunClever("settle " + Model("clever.xml") + " --payload nothing");
  EXPECT_EQ(body.exit_code, 2) << body.output;
  EXPECT_NE(body.output.find("--payload nothing: no such body"), std::string::npos) << body.output;
  const auto missing = RunClever("settle " + Model("none.xml"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.xml"), std::string::npos) << missing.output;
}

}  // namespace
