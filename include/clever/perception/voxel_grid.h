#pragma once
/// Voxel-grid down-sampling: the points falling in one cube of side `leaf_m` (cubes aligned with
/// the cloud's frame, one corner at its origin) are replaced by their centroid; normals, when the
/// cloud has them, by their normalised mean (a voxel whose normals cancel keeps its first point's).
/// The output is ordered by voxel (x slowest, then y, then z), so it does not depend on the input
/// order beyond round-off. Evens out a scan's density, which falls with range.
#include "clever/perception/point_cloud.h"

namespace clever::perception {

/// clever::InputError when leaf_m is not > 0 or the cloud spans more than 2^20 voxels on an axis.
PointCloud VoxelDownsample(const PointCloud& cloud, double leaf_m);

}  // namespace clever::perception
