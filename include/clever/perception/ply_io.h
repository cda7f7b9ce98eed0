#pragma once
/// PLY files of point clouds (x, y, z and optionally nx, ny, nz per vertex), as CloudCompare, PCL
/// and Open3D read and write them. The cloud's frame is kept in a comment ("comment frame W").
/// Reading is strict: errors (clever::InputError) name the file and what was expected.
#include <cstddef>
#include <string>

#include "clever/perception/point_cloud.h"

namespace clever::perception {

enum class PlyEncoding { kBinaryLittleEndian, kAscii };
enum class PlyScalar { kFloat32, kFloat64 };

struct PlyWriteOptions {
  PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian;
  /// float32 is what PCL's point types hold; float64 round-trips doubles exactly.
  PlyScalar scalar = PlyScalar::kFloat32;
};

/// Writes under `path + ".tmp"`, renamed onto `path` when complete.
void WritePly(const std::string& path, const PointCloud& cloud,
              const PlyWriteOptions& options = {});

struct PlyReadOptions {
  std::size_t max_bytes = std::size_t{1} << 30;  ///< larger files are refused
  /// Frame of the cloud when the file has no "comment frame" line.
  std::string default_frame = "W";
};

/// Reads ASCII or binary_little_endian PLY with a vertex element holding x, y, z (any scalar
/// type) and optionally nx, ny, nz; other properties and elements are skipped. Regular files only.
PointCloud ReadPly(const std::string& path, const PlyReadOptions& options = {});

}  // namespace clever::perception
