#pragma once
// `clever scan SCENE_OR_SCENARIO --out DIR`: a 3D scan of the scene by the head's laser scanner
// swept by the tilt joint (sim/head_sweep.h), the robot at its home pose or the scenario's initial
// pose; writes DIR/scan.ply (and scan.pcd), points in W, and DIR/scan.json
// (perception/scan_info.h).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "command.h"

namespace clever::cli {

struct ScanOptions {
  std::string input;  // a model (.xml) or a scenario (.yaml)
  std::string out;
  std::uint64_t seed = 1;  // of the scanner noise; a scenario's seed unless --seed is given
  double resolution_deg = 0.5;
  double tilt_step_deg = 0.25;
  double field_deg = 0.0;  // 0: 180, or 100 below 0.5 deg resolution (the LMS 200's modes)
  double tilt_start_deg = 0.20 * 180.0 / 3.14159265358979323846;
  double tilt_end_deg = 0.55 * 180.0 / 3.14159265358979323846;
  std::string base;  // "x,y,yaw_deg"; empty: the scenario's initial pose or the origin
};

/// Adds the subcommand with options of its own.
Command AddScanCommand(CLI::App* app);
/// Returns the exit code (0); clever::InputError for bad input.
int RunScan(const ScanOptions& options, bool seed_given);

}  // namespace clever::cli
