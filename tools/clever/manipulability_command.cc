#include "manipulability_command.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "clever/control/manipulability_map.h"
#include "clever/core/data_root.h"
#include "clever/core/file_io.h"
#include "clever/core/number_format.h"
#include "clever/runner/trajectory_log.h"
#include "clever/sim/arm_chain.h"
#include "clever/sim/clever_sim.h"

namespace clever::cli {

CLI::App* AddManipulabilityCommand(CLI::App* app, ManipulabilityOptions* o) {
  auto* cmd = app->add_subcommand("manipulability",
                                  "map the arm's manipulability over the platform's x-y plane at "
                                  "the home tool height and orientation and propose the "
                                  "preferred point r_pref (equation 9)");
  cmd->add_option("--model", o->model, "robot model (default models/clever.xml)");
  cmd->add_option("--step", o->step_m, "grid step, m (default 0.05)")
      ->check(CLI::Range(0.005, 0.5));
  cmd->add_option("--x-min", o->x_min_m, "grid from x, m, in P (default 0.2)");
  cmd->add_option("--x-max", o->x_max_m, "grid to x, m (default 1.4)");
  cmd->add_option("--y-max", o->y_max_m, "grid over y in [-y-max, y-max], m (default 0.8)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--propose-x-min", o->proposal_x_min_m,
                  "smallest x proposed, m (default 0.5 = v_lin_max / v_rot_max: keeps r_pref "
                  "away from the wheel axis, det Phi = r_pref_x)");
  cmd->add_option("--margin", o->margin_m,
                  "the proposal's margin, m: every cell within it must be reachable; the score "
                  "is the smallest manipulability within it (default 0.15)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag(
      "--full,!--planar", o->planar,
      "manipulability of the full 6-D task instead of the planar one (x, y, yaw; default)");
  cmd->add_option("--out", o->out,
                  "output prefix: PREFIX.csv and PREFIX.png (default manipulability)");
  return cmd;
}

int RunManipulability(const ManipulabilityOptions& o) {
  const std::string model =
      o.model.empty() ? (DataRoot() / "models" / "clever.xml").string() : o.model;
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
  // The IK holds the whole tool pose (the height and orientation of home), as the guidance's IK
  // does; the planar task counts only the rows x, y and rotation about z.
  if (o.planar) p.manipulability_rows = std::array<bool, 6>{true, true, false, false, false, true};
  const control::ManipulabilityMap mapper(chain, p);
  const auto map = mapper.Compute(Eigen::VectorXd(q_home));
  control::ManipulabilityMap::ProposalParams pp;
  pp.x_min_m = o.proposal_x_min_m;
  pp.margin_radius_m = o.margin_m;
  const auto best = control::ManipulabilityMap::ProposePreferredPoint(map, pp);
  pp.on_axis_only = true;
  const auto best_on_axis = control::ManipulabilityMap::ProposePreferredPoint(map, pp);

  std::string csv = "x_m,y_m,reachable,manipulability\n";
  int reachable = 0;
  for (const auto& c : map.cells) {
    runner::AppendNumber(csv, c.x_m);
    csv += ',';
    runner::AppendNumber(csv, c.y_m);
    csv += c.reachable ? ",1," : ",0,";
    runner::AppendNumber(csv, c.manipulability);
    csv += '\n';
    reachable += c.reachable ? 1 : 0;
  }
  const std::string csv_path = o.out + ".csv";
  const auto parent = std::filesystem::path(csv_path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  WriteFileAtomically(csv_path, csv);
  std::cout << "manipulability map of " << model << " at tool height " << FormatQuantity(p.z_m, "m")
            << " (" << (o.planar ? "planar task" : "full task") << "): " << csv_path << "\n";
  std::cout << "reachable cells: " << reachable << " of " << map.cells.size() << "\n";
  // The cell nearest the home TCP (the scenarios' r_pref_P_m is the home TCP, [0.85, 0]).
  const int hx = static_cast<int>(std::lround((X_P_tool.p.x() - p.x_min_m) / p.step_m));
  const int hy = static_cast<int>(std::lround((X_P_tool.p.y() - p.y_min_m) / p.step_m));
  std::cout << "home tool position in P: (" << FormatNumber(X_P_tool.p.x()) << ", "
            << FormatNumber(X_P_tool.p.y()) << ") m";
  if (hx >= 0 && hy >= 0 && hx < map.nx && hy < map.ny) {
    std::cout << ", manipulability at (" << FormatNumber(map.at(hx, hy).x_m) << ", "
              << FormatNumber(map.at(hx, hy).y_m)
              << ") m: " << FormatNumber(map.at(hx, hy).manipulability);
  }
  std::cout << "\n";
  std::string proposal;
  auto report = [&](const char* what, const auto& point, const char* flag) {
    if (!point) {
      std::cout << what << ": none (no cell with x >= " << FormatQuantity(o.proposal_x_min_m, "m")
                << " has every cell within " << FormatQuantity(o.margin_m, "m") << " reachable)\n";
      return;
    }
    std::cout << what << " r_pref_P_m: [" << FormatNumber(point->cell.x_m) << ", "
              << FormatNumber(point->cell.y_m) << "] m (manipulability "
              << FormatNumber(point->cell.manipulability) << ", smallest within "
              << FormatQuantity(o.margin_m, "m") << ": "
              << FormatNumber(point->margin_manipulability) << ")\n";
    proposal += std::string(" ") + flag + " " + std::to_string(point->cell.x_m) + "," +
                std::to_string(point->cell.y_m);
  };
  report("proposed preferred point", best, "--propose");
  report("best on the platform's axis (y = 0)", best_on_axis, "--axis");
  proposal += " --margin " + std::to_string(o.margin_m);
  const std::string cmd = "'" + (DataRoot() / "tools" / "plot-manipulability").string() + "' '" +
                          csv_path + "' --home " + std::to_string(X_P_tool.p.x()) + "," +
                          std::to_string(X_P_tool.p.y()) + proposal + " --x-min " +
                          std::to_string(o.proposal_x_min_m) + " --out '" + o.out + ".png'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "error: tools/plot-manipulability failed\n";
    return 1;
  }
  std::cout << "plot: " << o.out << ".png\n";
  return 0;
}

}  // namespace clever::cli
