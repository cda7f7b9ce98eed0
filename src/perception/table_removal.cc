#include "clever/perception/table_removal.h"

#include <cmath>

namespace clever::perception {

TableRemoval RemoveTablePlane(const PointCloud& cloud, const TableRemovalParams& params, Rng& rng) {
  TableRemoval out;
  out.foreground = cloud;
  // Only level hypotheses (one point each, normal z): the plane of most points may be an
  // object's face, or lean through the table and the foot of one.
  PlaneSegmentationParams level_only = params.plane;
  level_only.axis = Eigen::Vector3d::UnitZ();
  level_only.max_axis_angle_rad = 0.0;
  const PlaneSegmentation seg = SegmentPlane(cloud, level_only, rng);
  if (!seg.found) return out;
  const bool level = std::abs(seg.plane.n.z()) >= std::cos(params.max_tilt_rad);
  const bool big = static_cast<double>(seg.inliers.size()) >=
                   params.min_inlier_fraction * static_cast<double>(cloud.size());
  if (!level || !big) return out;
  out.removed = true;
  out.plane = seg.plane;
  out.table_points = seg.inliers.size();
  out.foreground = cloud.Select(seg.outliers);
  return out;
}

}  // namespace clever::perception
