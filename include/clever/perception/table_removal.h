#pragma once
/// The table's plane taken out of a cloud (the paper's foreground): seeded RANSAC
/// (plane_segmentation.h) over level planes only (normal z, one sampled point each: only the
/// table's height is searched), refitted to its inliers, removed when the refit stays within
/// max_tilt_rad of level and holds enough of the cloud. Over every plane, a cup's wall facing the
/// scanner held more points than the table around it in a cut of the factory hall's scan, and
/// was found instead (the table then stayed in the model); among planes within 20 degrees of
/// level, one through the table and the wall's foot was (tests/perception/table_removal_test.cc).
#include "clever/core/rng.h"
#include "clever/perception/plane_segmentation.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct TableRemovalParams {
  PlaneSegmentationParams plane;
  /// The plane's normal within this angle of the cloud frame's z axis (frame W or P: z up). A
  /// table stands level in W to well within a degree, and the platform pitches less than a
  /// milliradian on its wheels and casters: 5 degrees leaves room for a sloping floor.
  double max_tilt_rad = 5.0 * kPi / 180.0;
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
