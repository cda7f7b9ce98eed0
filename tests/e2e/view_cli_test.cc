// `clever view` without a display: it says so and exits 2 at once (never waits for a window),
// whether or not this build has the viewer.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "cli_util.h"

namespace clever::test {
namespace {

TEST(ViewCli, WithoutADisplayItSaysSoAndExits2) {
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = Shell("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(CLEVER_EXE) +
                                " view " + std::string(kSourceDir) + "/scenarios/demo_push.yaml");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: clever view: "), std::string::npos) << r.output;
  EXPECT_LT(s, 20.0);
}

TEST(ViewCli, ADisplayThatDoesNotAnswerIsNamedAndExits2) {
  // A display number no X server listens on.
  const CommandResult r = Shell("env -u WAYLAND_DISPLAY DISPLAY=:987 " + std::string(CLEVER_EXE) +
                                " view " + std::string(kSourceDir) + "/scenarios/demo_push.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: clever view: "), std::string::npos) << r.output;
}

}  // namespace
}  // namespace clever::test
