#include "model_from_scan_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "clever/core/error.h"
#include "clever/perception/cloud_file.h"
#include "clever/perception/crop_box.h"
#include "clever/perception/object_model.h"
#include "clever/perception/scan_info.h"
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
  perception::ObjectModelParams mp;
  mp.box = box;
  mp.remove_plane = o.remove_plane;
  mp.plane_threshold_m = o.plane_threshold_m;
  mp.voxel_m = o.voxel_m;
  mp.seed = o.seed;
  perception::ObjectModel made;
  try {
    made = perception::MakeObjectModel(scan, ScanViewpoint(o.scan), mp);
  } catch (const InputError& e) {
    throw InputError("--crop " + o.crop + " in " + o.scan + ": " + e.what());
  }
  if (o.remove_plane && made.points_in_box > 0 && !made.table_removed)
    std::cout << "  no horizontal plane in the box: nothing removed\n";
  const std::size_t in_box = made.points_in_box;
  const std::size_t table_points = made.table_points;
  const Transform& X_WO = made.X_FO;
  const perception::PointCloud& model_O = made.model_O;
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
