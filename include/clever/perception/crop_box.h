#pragma once
/// A box to cut part of a cloud out, as the paper makes an object model: the object scanned in
/// place and the points inside a box around it kept. The box is axis-aligned in its own frame B,
/// placed in the cloud's frame F by X_FB (identity: a box aligned with F).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "clever/core/types.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct CropBox {
  Eigen::Vector3d min_B_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_B_m = Eigen::Vector3d::Zero();
  /// The box frame B in the cloud's frame F: p_F = X_FB * p_B.
  Transform X_FB;

  /// clever::InputError unless min < max on every axis and all finite.
  void Validate() const;
  /// Inside or on the boundary; `p_F` in the cloud's frame.
  [[nodiscard]] bool Contains(const Eigen::Vector3d& p_F) const;
  /// "xmin,ymin,zmin,xmax,ymax,zmax" (metres, the cloud's frame); clever::InputError naming
  /// `what` (e.g. "--crop") and the expected form.
  static CropBox Parse(const std::string& text, const std::string& what);
};

/// Indices (ascending) of the points of `cloud` inside `box` (validated).
std::vector<std::size_t> CropIndices(const PointCloud& cloud, const CropBox& box);
/// The points (and normals) inside `box`, same frame.
PointCloud Crop(const PointCloud& cloud, const CropBox& box);

}  // namespace clever::perception
