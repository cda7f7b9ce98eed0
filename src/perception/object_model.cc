#include "clever/perception/object_model.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/table_removal.h"
#include "clever/perception/voxel_grid.h"

namespace clever::perception {

void ObjectModelParams::Validate() const {
  box.Validate();
  if (!(std::isfinite(plane_threshold_m) && plane_threshold_m > 0.0))
    throw InputError("object model: plane_threshold_m = " + std::to_string(plane_threshold_m) +
                     " (expected > 0)");
  if (!(std::isfinite(table_slab_m) && table_slab_m > 0.0))
    throw InputError("object model: table_slab_m = " + std::to_string(table_slab_m) +
                     " (expected > 0)");
  if (!(std::isfinite(voxel_m) && voxel_m >= 0.0))
    throw InputError("object model: voxel_m = " + std::to_string(voxel_m) + " (expected >= 0)");
}

ObjectModel MakeObjectModel(const PointCloud& scan, const Eigen::Vector3d& viewpoint_F,
                            const ObjectModelParams& params) {
  params.Validate();
  ObjectModel out;
  PointCloud cut = Crop(scan, params.box);
  out.points_in_box = cut.size();
  if (params.remove_plane && !cut.empty()) {
    // The slab over the box's floor (heights in the box's frame), where the table's plane is.
    const Transform X_BF = params.box.X_FB.inverse();
    const double slab_top_m = params.box.min_B_m.z() + params.table_slab_m;
    std::vector<std::size_t> low;
    std::vector<std::size_t> high;
    for (std::size_t i = 0; i < cut.size(); ++i)
      ((X_BF * cut.points()[i]).z() < slab_top_m ? low : high).push_back(i);
    TableRemovalParams tp;
    tp.plane.distance_threshold_m = params.plane_threshold_m;
    tp.plane.viewpoint = viewpoint_F;
    Rng rng(params.seed, "ransac");
    TableRemoval t = RemoveTablePlane(cut.Select(low), tp, rng);
    out.table_removed = t.removed;
    out.table_points = t.table_points;
    PointCloud kept = std::move(t.foreground);
    kept.Append(cut.Select(high));
    cut = std::move(kept);
  }
  if (params.voxel_m > 0.0) cut = VoxelDownsample(cut, params.voxel_m);
  NormalEstimationParams np;
  np.viewpoint = viewpoint_F;
  if (cut.size() < static_cast<std::size_t>(np.k)) {
    throw InputError("object model: " + std::to_string(cut.size()) +
                     " scan points left in the crop box (expected at least " +
                     std::to_string(np.k) + " for a model)");
  }
  const KdTree tree(cut);
  cut.SetNormals(EstimateNormals(cut, tree, np));
  const CropBox& b = params.box;
  out.X_FO.p = b.X_FB * Eigen::Vector3d(0.5 * (b.min_B_m.x() + b.max_B_m.x()),
                                        0.5 * (b.min_B_m.y() + b.max_B_m.y()), b.min_B_m.z());
  out.X_FO.R = b.X_FB.R;
  out.model_O = cut.Transformed(out.X_FO.inverse(), "O");
  return out;
}

}  // namespace clever::perception
