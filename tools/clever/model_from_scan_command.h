#pragma once
// `clever model-from-scan SCAN.ply --crop xmin,ymin,zmin,xmax,ymax,zmax [--remove-plane]
// --out MODEL.ply`: an object model the paper's way, cut out of a scan of the object in place.
// The model's frame O has the axes of the scan's frame and its origin at the crop box's bottom
// centre ((xmin + xmax)/2, (ymin + ymax)/2, zmin); its points carry PCA normals.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "command.h"

namespace clever::cli {

struct ModelFromScanOptions {
  std::string scan;
  std::string crop;
  bool remove_plane = false;
  double plane_threshold_m = 0.012;
  double voxel_m = 0.0;    // 0: no down-sampling
  std::uint64_t seed = 1;  // of RANSAC
  std::string out;
};

/// Adds the subcommand with options of its own.
Command AddModelFromScanCommand(CLI::App* app);
int RunModelFromScan(const ModelFromScanOptions& options);

}  // namespace clever::cli
