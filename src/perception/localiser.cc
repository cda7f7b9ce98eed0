#include "clever/perception/localiser.h"

#include <cmath>
#include <string>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/crop_box.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/table_removal.h"

namespace clever::perception {

void LocaliserParams::Validate() const {
  if (!(std::isfinite(roi_half_size_m) && roi_half_size_m > 0.0))
    throw InputError("localiser: roi_half_size_m = " + std::to_string(roi_half_size_m) +
                     " (expected > 0)");
  icp.Validate();
  recognition.Validate();
}

Localiser::Localiser(const LocaliserParams& params) : params_(params) { params_.Validate(); }

Localisation Localiser::Localise(const PointCloud& model_O, const PointCloud& scan,
                                 const Eigen::Vector3d& viewpoint_S,
                                 const Transform& X_SO_guess) const {
  Localisation out;
  out.recognition.icp.X_SM = X_SO_guess;
  if (model_O.size() < 10) {
    throw InputError("localiser: the model has " + std::to_string(model_O.size()) +
                     " points (expected at least 10)");
  }
  // The region of interest: a cube about the guess, axes of the scan's frame.
  CropBox roi;
  roi.min_B_m = X_SO_guess.p - Eigen::Vector3d::Constant(params_.roi_half_size_m);
  roi.max_B_m = X_SO_guess.p + Eigen::Vector3d::Constant(params_.roi_half_size_m);
  const PointCloud near = Crop(scan, roi);
  out.points_near = near.size();
  TableRemovalParams tp;
  tp.plane.viewpoint = viewpoint_S;
  Rng rng(params_.seed, "ransac");
  TableRemoval table = RemoveTablePlane(near, tp, rng);
  out.table_removed = table.removed;
  PointCloud scene = std::move(table.foreground);
  out.points_scene = scene.size();
  NormalEstimationParams np;
  np.viewpoint = viewpoint_S;
  if (scene.size() < static_cast<std::size_t>(np.k)) return out;  // nothing to align to
  {
    const KdTree normals_tree(scene);
    scene.SetNormals(EstimateNormals(scene, normals_tree, np));
  }
  const KdTree tree(scene);
  Icp icp(params_.icp);
  out.recognition = Recognise(icp.Align(tree, model_O, X_SO_guess), params_.recognition);
  return out;
}

}  // namespace clever::perception
