#pragma once
/// PCD v0.7 files of point clouds (PCL's format): fields x y z and optionally normal_x normal_y
/// normal_z, DATA ascii or binary (little-endian). The cloud's frame is kept in a comment line
/// ("# frame W"), which PCL skips. Reading is strict: the header lines in the order of the PCD
/// v0.7 specification (VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA),
/// WIDTH x HEIGHT == POINTS, every point finite; other fields are skipped; binary_compressed is
/// refused. Errors (clever::InputError) name the file and what was expected.
#include <cstddef>
#include <string>

#include "clever/perception/point_cloud.h"

namespace clever::perception {

enum class PcdEncoding { kBinary, kAscii };

struct PcdWriteOptions {
  PcdEncoding encoding = PcdEncoding::kBinary;
};

/// float32 fields (PCL's PointXYZ / PointNormal); written under `path + ".tmp"`, renamed onto
/// `path` when complete.
void WritePcd(const std::string& path, const PointCloud& cloud,
              const PcdWriteOptions& options = {});

struct PcdReadOptions {
  std::size_t max_bytes = std::size_t{1} << 30;  ///< larger files are refused
  /// Frame of the cloud when the file has no "# frame" comment.
  std::string default_frame = "W";
};

/// Reads an ASCII or binary PCD v0.7 (v0.6 files, which lack VIEWPOINT, are accepted too).
PointCloud ReadPcd(const std::string& path, const PcdReadOptions& options = {});

}  // namespace clever::perception
