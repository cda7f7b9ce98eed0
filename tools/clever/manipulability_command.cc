#include "manipulability_command.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "clever/build_info.h"
#include "clever/control/manipulability_map.h"
#include "clever/runner/trajectory_log.h"
#include "clever/sim/arm_chain.h"
#include "clever/sim/clever_sim.h"

namespace clever::cli {

CLI::App* AddManipulabilityCommand(CLI::App* app, ManipulabilityOptions* o) {
  auto* cmd = app->add_subcommand("manipulability",
                                  "map the arm's manipulability over the platform's x-y plane at "
                                  "the home tool height and propose the "
                                  "preferred point r_pref (equation 9)");
  cmd->add_option("--model", o->model, "robot model (default models/clever.xml)");
  cmd->add_option("--step", o->step_m, "grid step, m (default 0.05)")
      ->check(CLI::Range(0.005, 0.5));
  cmd->add_option("--x-min", o->x_min_m,
                  "grid from x, m, in P (default 0.2); also the smallest x proposed");
  cmd->add_option("--x-max", o->x_max_m, "grid to x, m (default 1.4)");
  cmd->add_option("--y-max", o->y_max_m, "grid over y in [-y-max, y-max], m (default 0.8)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag(
      "--full,!--planar", o->planar,
      "manipulability of the full 6-D task instead of the planar one (x, y, yaw; default)");
  cmd->add_option("--out", o->out,
                  "output prefix: PREFIX.csv and PREFIX.png (default manipulability)");
  return cmd;
}

int RunManipulability(const ManipulabilityOptions& o) {
  const std::string model =
      o.model.empty() ? std::string(CLEVER_SOURCE_ROOT) + "/models/clever.xml" : o.model;
  sim::CleverSim sim(model, 0.0);
  const control::SerialChain chain = sim::BuildArmChain(sim);
  const sim::ArmVector q_home = sim.HomeArmQ();
  const Transform X_P_tool = chain.ForwardKinematics(Eigen::VectorXd(q_home));
  control::ManipulabilityMap::Params p;
  p.x_min_m = o.x_min_m;
  p.x_max_m = o.x_max_m;
  p.y_min_m = -o.y_max_m;
  p.y_max_m = o.y_max_m;
  p.step_m = o.step_m;
  p.z_m = X_P_tool.p.z();
  p.A_tool_P = X_P_tool.R;
  p.ik.q_pref_rad = Eigen::VectorXd(q_home);
  if (o.planar) {
    // Planar task: x, y and rotation about z; z and the tilt are held by the arm but do not count.
    p.ik.task_weights << 1, 1, 0, 0, 0, 1;
  }
  const control::ManipulabilityMap mapper(chain, p);
  const auto map = mapper.Compute(Eigen::VectorXd(q_home));
  const auto best = control::ManipulabilityMap::ProposePreferredPoint(map, o.x_min_m);
  std::string csv = "x_m,y_m,reachable,manipulability\n";
  for (const auto& c : map.cells) {
    runner::AppendNumber(csv, c.x_m);
    csv += ',';
    runner::AppendNumber(csv, c.y_m);
    csv += c.reachable ? ",1," : ",0,";
    runner::AppendNumber(csv, c.manipulability);
    csv += '\n';
  }
  const std::string csv_path = o.out + ".csv";
  const auto parent = std::filesystem::path(csv_path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  runner::WriteFileAtomically(csv_path, csv);
  std::cout << "manipulability map of " << model << " at tool height " << p.z_m << " m ("
            << (o.planar ? "planar task" : "full task") << "): " << csv_path << "\n";
  std::cout << "home tool position in P: (" << X_P_tool.p.x() << ", " << X_P_tool.p.y() << ")\n";
  std::string proposal;
  if (best) {
    std::cout << "proposed preferred point r_pref_P_m: [" << best->x_m << ", " << best->y_m
              << "] (manipulability " << best->manipulability << ")\n";
    proposal = " --propose " + std::to_string(best->x_m) + "," + std::to_string(best->y_m);
  } else {
    std::cout << "no reachable cell with x >= " << o.x_min_m << " m\n";
  }
  const std::string cmd = "'" + std::string(CLEVER_SOURCE_ROOT) + "/tools/plot-manipulability' '" +
                          csv_path + "' --home " + std::to_string(X_P_tool.p.x()) + "," +
                          std::to_string(X_P_tool.p.y()) + proposal + " --out '" + o.out + ".png'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "error: tools/plot-manipulability failed\n";
    return 1;
  }
  std::cout << "plot: " << o.out << ".png\n";
  return 0;
}

}  // namespace clever::cli
