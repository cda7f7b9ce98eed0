#pragma once
/// The table's plane taken out of a cloud (the paper's foreground): the dominant plane by seeded
/// RANSAC (plane_segmentation.h), removed only when it is nearly horizontal, so that in a small
/// cloud without a table a cup's wall is not taken for one.
#include "clever/core/rng.h"
#include "clever/perception/plane_segmentation.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct TableRemovalParams {
  PlaneSegmentationParams plane;
  /// The plane's normal within this angle of the cloud frame's z axis (frame W or P: z up).
  double max_tilt_rad = 20.0 * kPi / 180.0;
  /// ... and holding at least this fraction of the points.
  double min_inlier_fraction = 0.05;
};

struct TableRemoval {
  bool removed = false;
  Plane plane;  ///< when removed
  std::size_t table_points = 0;
  PointCloud foreground;  ///< the cloud without the plane's inliers (all of it when not removed)
};

TableRemoval RemoveTablePlane(const PointCloud& cloud, const TableRemovalParams& params, Rng& rng);

}  // namespace clever::perception
