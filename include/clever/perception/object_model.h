#pragma once
/// An object model made the paper's way (section 5): the object scanned in place, the relevant
/// part of the cloud cut out with a crop box, the table plane under it removed, optionally thinned
/// on a voxel grid, normals facing the scanner. The model's frame O has the axes of the scan's
/// frame (W: z up) and its origin at the crop box's centre in x and y and at its floor in z, so a
/// box drawn from the table top up around a cup puts O on the table under the cup.
/// MuJoCo-free: a cloud in, a cloud out.
#include <cstddef>
#include <cstdint>

#include "clever/core/types.h"
#include "clever/perception/crop_box.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct ObjectModelParams {
  CropBox box;                       ///< in the scan's frame (X_FB identity: axes of that frame)
  bool remove_plane = true;          ///< remove the table's level plane inside the box
  double plane_threshold_m = 0.012;  ///< RANSAC inlier distance of the table plane
  /// The table's plane is looked for among the points within this of the box's floor only (the
  /// box drawn from the table top up): higher up, a level face of the object itself (a cup's top)
  /// can hold more points than the table's sliver inside the box, and was removed in its place.
  double table_slab_m = 0.03;
  double voxel_m = 0.0;    ///< > 0: thin the model on a grid of this cell
  std::uint64_t seed = 1;  ///< RANSAC's
  /// clever::InputError naming the field.
  void Validate() const;
};

struct ObjectModel {
  PointCloud model_O;  ///< the cut, in O, with normals
  Transform X_FO;      ///< O in the scan's frame
  std::size_t points_in_box = 0;
  std::size_t table_points = 0;  ///< removed as the table's plane
  bool table_removed = false;
};

/// The model cut out of `scan` (frame F). `viewpoint_F` is the scanner's position (normals face
/// it). clever::InputError when fewer points than a normal estimate needs are left in the box.
ObjectModel MakeObjectModel(const PointCloud& scan, const Eigen::Vector3d& viewpoint_F,
                            const ObjectModelParams& params);

}  // namespace clever::perception
