#pragma once
/// A cloud file by its extension: .ply (ply_io.h) or .pcd (pcd_io.h); anything else is a
/// clever::InputError naming the file and the two expected extensions.
#include <string>

#include "clever/perception/point_cloud.h"

namespace clever::perception {

PointCloud ReadCloudFile(const std::string& path);
/// PLY binary float32, or PCD binary.
void WriteCloudFile(const std::string& path, const PointCloud& cloud);

}  // namespace clever::perception
