#include "model_from_scan_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "clever/core/error.h"
#include "clever/perception/cloud_file.h"
#include "clever/perception/crop_box.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/scan_info.h"
#include "clever/perception/table_removal.h"
#include "clever/perception/voxel_grid.h"
#include "scan_viewpoint.h"

namespace clever::cli {

Command AddModelFromScanCommand(CLI::App* app) {
  auto o = std::make_shared<ModelFromScanOptions>();
  auto* cmd = app->add_subcommand(
      "model-from-scan",
      "cut an object model out of a scan (crop box, optionally the table plane removed); frame "
      "O: the scan's axes, origin at the box's bottom centre");
  cmd->add_option("SCAN", o->scan, "scan cloud (.ply or .pcd)")->required();
  cmd->add_option("--crop", o->crop, "box xmin,ymin,zmin,xmax,ymax,zmax in the scan's frame, m")
      ->required();
  cmd->add_flag("--remove-plane", o->remove_plane,
                "remove the dominant horizontal plane inside the box (the table)");
  cmd->add_option("--plane-threshold", o->plane_threshold_m,
                  "RANSAC inlier distance, m (default 0.012)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--voxel", o->voxel_m, "voxel-grid down-sampling leaf, m (default none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "seed of RANSAC (default 1)");
  cmd->add_option("--out", o->out, "model file (.ply or .pcd)")->required();
  return {cmd, [o] { return RunModelFromScan(*o); }};
}

int RunModelFromScan(const ModelFromScanOptions& o) {
  const perception::CropBox box = perception::CropBox::Parse(o.crop, "--crop");
  const perception::PointCloud scan = perception::ReadCloudFile(o.scan);
  perception::PointCloud cut = perception::Crop(scan, box);
  const std::size_t in_box = cut.size();
  const Eigen::Vector3d viewpoint = ScanViewpoint(o.scan);
  std::size_t table_points = 0;
  if (o.remove_plane && !cut.empty()) {
    perception::TableRemovalParams tp;
    tp.plane.distance_threshold_m = o.plane_threshold_m;
    tp.plane.viewpoint = viewpoint;
    Rng rng(o.seed, "ransac");
    perception::TableRemoval t = perception::RemoveTablePlane(cut, tp, rng);
    if (!t.removed) std::cout << "  no horizontal plane in the box: nothing removed\n";
    table_points = t.table_points;
    cut = std::move(t.foreground);
  }
  if (o.voxel_m > 0.0) cut = perception::VoxelDownsample(cut, o.voxel_m);
  perception::NormalEstimationParams np;
  np.viewpoint = viewpoint;
  if (cut.size() < static_cast<std::size_t>(np.k)) {
    throw InputError("--crop " + o.crop + ": " + std::to_string(cut.size()) + " points of " +
                     o.scan + " left in the box (expected at least " + std::to_string(np.k) +
                     " for a model)");
  }
  const perception::KdTree tree(cut);
  cut.SetNormals(perception::EstimateNormals(cut, tree, np));
  Transform X_WO;  // the scan's frame (W) to the model's
  X_WO.p = Eigen::Vector3d(0.5 * (box.min_B_m.x() + box.max_B_m.x()),
                           0.5 * (box.min_B_m.y() + box.max_B_m.y()), box.min_B_m.z());
  const perception::PointCloud model_O = cut.Transformed(X_WO.inverse(), "O");
  const auto parent = std::filesystem::path(o.out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  perception::WriteCloudFile(o.out, model_O);
  std::cout << "model from " << o.scan << ": " << in_box << " points in the box";
  if (o.remove_plane) std::cout << ", " << table_points << " on the table plane removed";
  std::cout << ", " << model_O.size() << " in the model\n  frame O: origin (" << X_WO.p.x() << ", "
            << X_WO.p.y() << ", " << X_WO.p.z() << ") in " << scan.frame() << ", axes of "
            << scan.frame() << "\n  wrote " << o.out << "\n";
  return 0;
}

}  // namespace clever::cli
