#pragma once
/// The JSON sidecar kept beside a saved scan (scan.ply + scan.json): where the scanner and the
/// platform were, the scanner's settings, the seed and the times, and the true poses of the
/// scene's free bodies (the simulator knows them; a localisation is checked against them).
/// Transforms are written as {"p_m": [x, y, z], "quat_wxyz": [w, x, y, z]}. Reading is strict:
/// every key required, unknown keys and wrong types are errors (clever::InputError naming the
/// file and the key).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "clever/core/types.h"

namespace clever::perception {

struct ScanInfo {
  static constexpr const char* kFormat = "clever-scan-1";
  std::string cloud_file;  ///< the cloud, relative to the sidecar's directory
  std::string frame = "W";
  std::uint64_t points = 0;
  std::string scene;            ///< the model file scanned
  std::uint64_t seed = 0;       ///< of the scanner's noise
  std::string written_utc;      ///< wall-clock time of writing, ISO 8601
  double t_first_line_s = 0.0;  ///< simulation time of the first and last line
  double t_last_line_s = 0.0;
  Transform X_W_scanner_first;  ///< scanner site pose at the first and the last line
  Transform X_W_scanner_last;
  Transform X_WP;                                ///< platform (body base) pose at the first line
  Pose2 platform_pose_W;                         ///< the same as x, y, yaw
  std::map<std::string, double> scanner;         ///< settings: name (with unit) -> value
  std::map<std::string, Transform> X_W_objects;  ///< body name -> true pose at the last line
  /// Optional (scans of a run): when each line was taken, and how many of the cloud's points it
  /// gave, in the cloud's order (the cloud is the lines' points one line after the other). Both
  /// empty, or of one length with counts summing to `points`.
  std::vector<double> line_t_s;
  std::vector<std::uint64_t> line_points;
};

/// Written under `path + ".tmp"`, renamed onto `path` when complete.
void WriteScanInfo(const std::string& path, const ScanInfo& info);
ScanInfo ReadScanInfo(const std::string& path);

}  // namespace clever::perception
