#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;

TEST(KappaMap, WritesTheGridAndThePictureOfTheForceTorqueSymbols) {
  const fs::path dir = ::clever::test::SuiteTempDir("clever_kappa_");
  const std::string prefix = (dir / "k").string();
  // A 5 x 5 grid over F_y, M_z in [-10, 10] x [-5, 5]: the corner (10, -5) has F_y M_z = -50 =
  // epsilon.
  const auto r =
      ::clever::test::RunClever("kappa-map --fy-max 10 --mz-max 5 --n 5 --out " + prefix);
  ASSERT_EQ(r.exit_code, 0) << r.output;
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
