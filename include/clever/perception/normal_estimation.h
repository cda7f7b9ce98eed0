#pragma once
/// Surface normals by principal component analysis of each point's k nearest neighbours: the
/// normal is the direction of least spread, turned to face the viewpoint (the scanner), for
/// point-to-plane ICP.
#include <Eigen/Core>
#include <vector>

#include "clever/perception/kd_tree.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct NormalEstimationParams {
  /// Neighbours per point, the point itself included: wider than the range noise, narrower than
  /// the curvature of the surface.
  int k = 20;
  /// Normals point to this side (same frame as the cloud).
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();

  /// clever::InputError when k < 3.
  void Validate() const;
};

/// One unit normal per point of `cloud`, which `tree` must have been built from (same size;
/// clever::InputError otherwise). Points with degenerate neighbourhoods (all neighbours on a line)
/// get the normal of their best-fitting plane all the same.
std::vector<Eigen::Vector3d> EstimateNormals(const PointCloud& cloud, const KdTree& tree,
                                             const NormalEstimationParams& params);

}  // namespace clever::perception
