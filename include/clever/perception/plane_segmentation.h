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

  /// clever::InputError naming the field and its bounds.
  void Validate() const;
};

struct PlaneSegmentation {
  bool found = false;  ///< false when the cloud has fewer than 3 points or no plane was sampled
  Plane plane;
  std::vector<std::size_t> inliers;   ///< indices into the cloud, ascending
  std::vector<std::size_t> outliers;  ///< the rest, ascending
};

/// The plane with the most inliers among `params.iterations` random triples drawn from `rng`,
/// then refitted (PCA) to its inliers, whose set is recomputed from the refit.
PlaneSegmentation SegmentPlane(const PointCloud& cloud, const PlaneSegmentationParams& params,
                               Rng& rng);

}  // namespace clever::perception
