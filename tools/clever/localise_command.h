#pragma once
// `clever localise MODEL.ply SCAN.ply --guess x,y,z,yaw [--threshold MSE]`: recognition and
// localisation as in the paper's section 5. The scan is cut to a cube around the guess (beyond
// ICP's reach nothing counts), its table plane removed, normals estimated; point-to-plane ICP from
// the guess; the MSE after convergence decides recognition. Prints the fitted pose X_SO (model
// frame O in the scan's frame S), MSE, inlier fraction and "recognised: yes|no".
// Exit 0 recognised, 1 not recognised, 2 bad input.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "command.h"

namespace clever::cli {

struct LocaliseOptions {
  std::string model;
  std::string scan;
  std::string guess;
  double threshold_m2 = 0.0;          // 0: perception::RecognitionParams' default
  double surface_threshold_m2 = 0.0;  // 0: perception::RecognitionParams' default
  double min_inliers = 0.0;           // 0: the default
  double roi_half_size_m = 0.25;      // of the cube around the guess
  std::uint64_t seed = 1;             // of RANSAC
  std::string metric = "point-to-plane";
  int max_iterations = 60;
  bool six_dof = false;          // default: upright (x, y, z, yaw), the object stands on the table
  double search_radius_m = 0.0;  // > 0: ICP from each object cluster within this of the guess
  int yaw_hypotheses = 1;        // headings per starting position
  bool visible_only = false;     // align the model's side facing the scanner only
  bool keep_height = false;      // the guess's height kept (x, y, yaw fitted)
  double free_space = -1.0;      // >= 0: free space on, hypotheses within this of the fewest
  double above_model = -1.0;     // >= 0: the above-model check on, at most this fraction above
  bool list_hypotheses = false;  // print every ICP run of the search
};

/// Adds the subcommand with options of its own.
Command AddLocaliseCommand(CLI::App* app);
int RunLocalise(const LocaliseOptions& options);

}  // namespace clever::cli
