#pragma once
/// The dominant plane of a cloud (the table a scene's objects stand on) by seeded RANSAC, refined
/// by a least-squares fit to its inliers: removing it leaves the foreground, the situation in which
/// the paper says ICP works well.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "clever/core/rng.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

/// n . p = d, |n| = 1, in the cloud's frame; n points to the side of the viewpoint given, if any.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  [[nodiscard]] double SignedDistance(const Eigen::Vector3d& p) const { return n.dot(p) - d; }
};

struct PlaneSegmentationParams {
  /// A point within this distance of the plane is an inlier (about 2-3 sigma of the range noise).
  double distance_threshold_m = 0.012;
  int iterations = 200;
  /// n is turned to face this point (e.g. the scanner, so a table's normal points up).
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  /// Only planes whose normal lies within max_axis_angle_rad of this axis (either sign) are
  /// hypotheses; the default angle (pi / 2) admits every plane. At 0 the hypotheses are the planes
  /// normal to the axis through one sampled point each (a level table: axis z): only their height
  /// is searched, so a cup's wall facing the scanner, nearly planar over a few centimetres and
  /// holding more points than the table around the cup, is never the plane found, and neither is
  /// a plane through the table and the wall's foot. The refit may then tilt the plane.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double max_axis_angle_rad = 1.5707963267948966;

  /// clever::InputError naming the field and its bounds.
  void Validate() const;
};

struct PlaneSegmentation {
  bool found = false;  ///< false when the cloud has fewer than 3 points or no plane was sampled
  Plane plane;
  std::vector<std::size_t> inliers;   ///< indices into the cloud, ascending
  std::vector<std::size_t> outliers;  ///< the rest, ascending
};

/// The plane of least MSAC cost (each point's squared distance, capped at the threshold's square)
/// among `params.iterations` random triples drawn from `rng`
/// (those whose plane leans further from `axis` than allowed are not counted), then refitted twice
/// (PCA) to the points within half the threshold; the inliers are those within the threshold of
/// the refit.
PlaneSegmentation SegmentPlane(const PointCloud& cloud, const PlaneSegmentationParams& params,
                               Rng& rng);

}  // namespace clever::perception
