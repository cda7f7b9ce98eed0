#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(KappaMap, WritesTheGridAndThePictureOfTheForceTorqueSymbols) {
  const fs::path dir = fs::temp_directory_path() / ("clever_kappa_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string prefix = (dir / "k").string();
  // A 5 x 5 grid over F_y, M_z in [-10, 10] x [-5, 5]: the corner (10, -5) has F_y M_z = -50 =
  // epsilon.
  const std::string cmd = std::string(CLEVER_EXE) +
                          " kappa-map --fy-max 10 --mz-max 5 --n 5 --out " + prefix +
                          " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_GT(fs::file_size(prefix + ".png"), 1000u);
  std::ifstream in(prefix + ".csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "F_y_N,M_z_Nm,kappa");
  int rows = 0;
  bool found_threshold = false;
  while (std::getline(in, line)) {
    ++rows;
    double fy = 0, mz = 0, k = 0;
    char c1 = 0, c2 = 0;
    std::istringstream(line) >> fy >> c1 >> mz >> c2 >> k;
    // Equation 15 at the threshold: kappa = -atan(0)/pi + 1/2 = 0.5 exactly.
    if (fy == 10 && mz == -5) {
      found_threshold = true;
      EXPECT_DOUBLE_EQ(k, 0.5);
    }
    // Force and moment of the same sign: kappa near 0 (tool guidance).
    if (fy == 10 && mz == 5) {
      EXPECT_LT(k, 0.01);
    }
  }
  EXPECT_EQ(rows, 25);
  EXPECT_TRUE(found_threshold);
  fs::remove_all(dir);
}

}  // namespace
