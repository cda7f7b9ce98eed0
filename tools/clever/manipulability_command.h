#pragma once
// `clever manipulability`: the arm's manipulability over the platform's x-y plane at the tool
// height and orientation of the home posture, and the proposed preferred point (section 4.3,
// equation 9).
#include <CLI/CLI.hpp>
#include <string>

namespace clever::cli {

struct ManipulabilityOptions {
  std::string model;  ///< default: models/clever.xml of the source tree
  double step_m = 0.05;
  double x_min_m = 0.2;
  double x_max_m = 1.4;
  double y_max_m = 0.8;
  /// Smallest x proposed: v_lin_max / v_rot_max of the platform (0.3 / 0.6), so a sideways motion
  /// of the preferred point at the platform's speed limit stays within its turn limit (det Φ = x).
  double proposal_x_min_m = 0.5;
  double margin_m = 0.15;  ///< every cell within this distance of the proposal must be reachable
  bool planar =
      true;  ///< manipulability of the planar task (x, y, yaw), as in the zigzag experiment
  std::string out = "manipulability";
};

CLI::App* AddManipulabilityCommand(CLI::App* app, ManipulabilityOptions* options);
int RunManipulability(const ManipulabilityOptions& options);

}  // namespace clever::cli
