#pragma once
// The scanner's position for a scan file, from its sidecar (SCAN.json beside SCAN.ply, see
// perception/scan_info.h) when there is one: normals are turned to face it.
#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "clever/perception/scan_info.h"

namespace clever::cli {

/// The sidecar's scanner position at the first line; without a sidecar, 10 m above the origin.
inline Eigen::Vector3d ScanViewpoint(const std::string& scan_path) {
  const std::string sidecar = std::filesystem::path(scan_path).replace_extension(".json").string();
  if (!std::filesystem::exists(sidecar)) return Eigen::Vector3d(0.0, 0.0, 10.0);
  return perception::ReadScanInfo(sidecar).X_W_scanner_first.p;
}

/// The sidecar's scanner positions at the first and the last line, averaged (the rays' origin to
/// within half the scanner's travel during the sweep); without a sidecar, 10 m above the origin.
inline Eigen::Vector3d ScanViewpointMid(const std::string& scan_path) {
  const std::string sidecar = std::filesystem::path(scan_path).replace_extension(".json").string();
  if (!std::filesystem::exists(sidecar)) return Eigen::Vector3d(0.0, 0.0, 10.0);
  const perception::ScanInfo info = perception::ReadScanInfo(sidecar);
  return 0.5 * (info.X_W_scanner_first.p + info.X_W_scanner_last.p);
}

}  // namespace clever::cli
