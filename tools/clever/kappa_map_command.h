#pragma once
// `clever kappa-map`: the force/torque "symbols" of the paper's Figure 7, drawn from the
// implemented kappa.
#include <CLI/CLI.hpp>
#include <string>

namespace clever::cli {

struct KappaMapOptions {
  double rho_per_N2m = 1.0;
  double epsilon_N2m = -50.0;
  double fy_max_N = 60.0;
  double mz_max_Nm = 10.0;
  int n = 241;
  std::string out = "kappa_map";
};

CLI::App* AddKappaMapCommand(CLI::App* app, KappaMapOptions* options);
/// Writes OUT.csv (F_y, M_z, kappa on an n x n grid) and draws OUT.png with tools/plot-kappa.
/// Returns the exit code.
int RunKappaMap(const KappaMapOptions& options);

}  // namespace clever::cli
