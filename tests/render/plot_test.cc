// tools/plot on a small synthetic run: the figures appear, and bad input exits with status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "command.h"

namespace clever::render {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const char* kColumns[] = {"t",
                          "base_x",
                          "base_y",
                          "base_yaw",
                          "base_true_x",
                          "base_true_y",
                          "base_true_yaw",
                          "tcp_x",
                          "tcp_y",
                          "tcp_z",
                          "tcp_yaw",
                          "tcp_goal_x",
                          "tcp_goal_y",
                          "tcp_goal_z",
                          "pref_x",
                          "pref_y",
                          "q1",
                          "q2",
                          "q3",
                          "q4",
                          "q5",
                          "q6",
                          "q7",
                          "q1_goal",
                          "q2_goal",
                          "q3_goal",
                          "q4_goal",
                          "q5_goal",
                          "q6_goal",
                          "q7_goal",
                          "ft_fx",
                          "ft_fy",
                          "ft_fz",
                          "ft_tx",
                          "ft_ty",
                          "ft_tz",
                          "user_fx",
                          "user_fy",
                          "user_fz",
                          "user_mx",
                          "user_my",
                          "user_mz",
                          "op_fx",
                          "op_fy",
                          "op_fz",
                          "op_mx",
                          "op_my",
                          "op_mz",
                          "v_lin",
                          "v_rot",
                          "kappa",
                          "gripper_width",
                          "tone_hz",
                          "mode"};

// A platform driving a quarter circle of radius 2 m in 10 s, the tool 0.85 m ahead of it, 0.1 m to
// the left.
void WriteRun(const std::string& dir, const std::string& skip_column = "") {
  fs::create_directories(dir);
  std::ofstream out(dir + "/trajectory.csv");
  bool first = true;
  for (const char* c : kColumns) {
    if (c == skip_column) continue;
    out << (first ? "" : ",") << c;
    first = false;
  }
  out << "\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i, a = 0.5 * 3.14159265 * t / 10.0;
    const double x = 2.0 * std::sin(a), y = 2.0 - 2.0 * std::cos(a), yaw = a;
    first = true;
    for (const char* c : kColumns) {
      const std::string n = c;
      if (n == skip_column) continue;
      double v = 0.01 * i;
      if (n == "t") v = t;
      if (n == "base_x" || n == "base_true_x") v = x;
      if (n == "base_y" || n == "base_true_y") v = y;
      if (n == "base_yaw" || n == "base_true_yaw") v = yaw;
      if (n == "tcp_x") v = x + 0.85 * std::cos(yaw) - 0.1 * std::sin(yaw);
      if (n == "tcp_y") v = y + 0.85 * std::sin(yaw) + 0.1 * std::cos(yaw);
      out << (first ? "" : ",");
      if (n == "mode")
        out << "shunting";
      else
        out << v;
      first = false;
    }
    out << "\n";
  }
}

int RunPlot(const std::string& args) {
  // Run through its shebang: the script finds a python3 with matplotlib itself.
  const std::string cmd =
      "'" + std::string(CLEVER_SOURCE_DIR) + "/tools/plot' " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool NonEmptyFile(const std::string& path) { return fs::exists(path) && fs::file_size(path) > 0; }

TEST(PlotTool, ARunGivesTheXyWrenchAndKappaFiguresInEachFormat) {
  TempDir dir("clever_plot");
  const std::string run = dir.File("run");
  WriteRun(run);
  const std::string prefix = dir.File("out/fig");
  ASSERT_EQ(RunPlot("'" + run + "' --out '" + prefix + "' --format png,svg --platform-offset 0.1"),
            0);
  for (const char* name : {"xy", "wrench", "kappa"}) {
    EXPECT_TRUE(NonEmptyFile(prefix + "_" + name + ".png")) << name;
    EXPECT_TRUE(NonEmptyFile(prefix + "_" + name + ".svg")) << name;
  }
}

TEST(PlotTool, TheDefaultPrefixIsInsideTheRunDirectory) {
  TempDir dir("clever_plot_default");
  const std::string run = dir.File("run");
  WriteRun(run);
  ASSERT_EQ(RunPlot("'" + run + "'"), 0);
  EXPECT_TRUE(NonEmptyFile(run + "/plot_xy.png"));
}

TEST(PlotTool, TheTitlesNameTheScenarioNotTheOutputDirectory) {
  TempDir dir("clever_plot_title");
  const std::string run = dir.File("rv_demo2");
  WriteRun(run);
  std::ofstream(run + "/summary.json") << "{\"scenario\": \"demo_push\"}\n";
  ASSERT_EQ(RunPlot("'" + run + "' --format svg"), 0);
  for (const char* name : {"xy", "wrench", "kappa"}) {
    std::ifstream in(run + "/plot_" + name + ".svg");
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(svg.find("demo_push"), std::string::npos) << name;
    EXPECT_EQ(svg.find("rv_demo2"), std::string::npos) << name;
  }
}

TEST(PlotTool, HelpShowsTheWholeDescription) {
  const std::string out =
      testing::RunCommand("'" + std::string(CLEVER_SOURCE_DIR) + "/tools/plot' --help 2>&1");
  EXPECT_NE(out.find("Needs only numpy and matplotlib"), std::string::npos) << out;
}

TEST(PlotTool, TwoRunsCanBeComparedSideBySide) {
  TempDir dir("clever_plot_compare");
  WriteRun(dir.File("a"));
  WriteRun(dir.File("b"));
  const std::string prefix = dir.File("cmp");
  ASSERT_EQ(RunPlot("--compare '" + dir.File("a") + "' '" + dir.File("b") +
                    "' --labels classic,shunting --out '" + prefix + "'"),
            0);
  EXPECT_TRUE(NonEmptyFile(prefix + "_compare_xy.png"));
}

TEST(PlotTool, AMissingDirectoryFileOrColumnExitsWithStatusTwo) {
  TempDir dir("clever_plot_errors");
  EXPECT_EQ(RunPlot("'" + dir.File("no_such_run") + "'"), 2);
  fs::create_directories(dir.File("empty_run"));
  EXPECT_EQ(RunPlot("'" + dir.File("empty_run") + "'"), 2);
  WriteRun(dir.File("no_kappa"), "kappa");
  EXPECT_EQ(RunPlot("'" + dir.File("no_kappa") + "'"), 2);
}

}  // namespace
}  // namespace clever::render
