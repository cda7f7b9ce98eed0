#include "kappa_map_command.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "clever/control/intention.h"
#include "clever/core/data_root.h"
#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/runner/trajectory_log.h"

namespace clever::cli {

CLI::App* AddKappaMapCommand(CLI::App* app, KappaMapOptions* o) {
  auto* cmd = app->add_subcommand(
      "kappa-map",
      "draw the force/torque symbols (Figure 7): kappa of equation 15 over the (F_y, M_z) plane");
  cmd->add_option("--rho", o->rho_per_N2m, "smoothness rho, 1/(N^2 m) (default 1)");
  cmd->add_option("--epsilon", o->epsilon_N2m, "threshold epsilon, N^2 m (default -50)");
  cmd->add_option("--fy-max", o->fy_max_N, "F_y range +-, N (default 60)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mz-max", o->mz_max_Nm, "M_z range +-, N m (default 10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--n", o->n, "grid points per axis (default 241)")->check(CLI::Range(3, 2001));
  cmd->add_option("--out", o->out,
                  "output prefix: writes PREFIX.csv and PREFIX.png (default kappa_map)");
  return cmd;
}

int RunKappaMap(const KappaMapOptions& o) {
  control::Intention::Params p;
  p.rho_per_N2m = o.rho_per_N2m;
  p.epsilon_N2m = o.epsilon_N2m;
  const control::Intention intention(p);  // validates: a bad rho is bad input
  std::string csv = "F_y_N,M_z_Nm,kappa\n";
  for (int i = 0; i < o.n; ++i) {
    const double fy = -o.fy_max_N + 2.0 * o.fy_max_N * i / (o.n - 1);
    for (int j = 0; j < o.n; ++j) {
      const double mz = -o.mz_max_Nm + 2.0 * o.mz_max_Nm * j / (o.n - 1);
      runner::AppendNumber(csv, fy);
      csv += ',';
      runner::AppendNumber(csv, mz);
      csv += ',';
      runner::AppendNumber(csv, intention.Kappa(fy, mz));
      csv += '\n';
    }
  }
  const std::string csv_path = o.out + ".csv";
  const auto parent = std::filesystem::path(csv_path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  WriteFileAtomically(csv_path, csv);
  const std::string plot = (DataRoot() / "tools" / "plot-kappa").string();
  const std::string cmd = "'" + plot + "' '" + csv_path + "' --rho " +
                          std::to_string(o.rho_per_N2m) + " --epsilon " +
                          std::to_string(o.epsilon_N2m) + " --out '" + o.out + ".png'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "error: tools/plot-kappa failed (exit " << rc << ")\n";
    return 1;
  }
  std::cout << "kappa map: " << csv_path << ", " << o.out << ".png\n";
  return 0;
}

}  // namespace clever::cli
