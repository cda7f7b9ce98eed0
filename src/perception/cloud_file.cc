#include "clever/perception/cloud_file.h"

#include <filesystem>

#include "clever/core/error.h"
#include "clever/perception/pcd_io.h"
#include "clever/perception/ply_io.h"

namespace clever::perception {
namespace {

std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".ply" && ext != ".pcd") {
    throw InputError(path + ": extension '" + ext + "' (expected .ply or .pcd)");
  }
  return ext;
}

}  // namespace

PointCloud ReadCloudFile(const std::string& path) {
  return Extension(path) == ".ply" ? ReadPly(path) : ReadPcd(path);
}

void WriteCloudFile(const std::string& path, const PointCloud& cloud) {
  if (Extension(path) == ".ply") {
    WritePly(path, cloud);
  } else {
    WritePcd(path, cloud);
  }
}

}  // namespace clever::perception
