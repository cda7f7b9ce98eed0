#pragma once
// The paper's Figure 11 situation for the tests: three cups on a table scanned with 5 mm range
// noise (SICK LMS200, 1 sigma), about 30,000 points; the foreground left when the table plane is
// removed (RANSAC, 12 mm); a 2,000-point model of the middle cup cut from a scan of it above the
// same 12 mm; both with PCA normals (k = 20), ready for point-to-plane ICP.
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "clever/core/rng.h"
#include "clever/perception/icp.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/plane_segmentation.h"
#include "clever/perception/synthetic_shapes.h"

namespace clever::perception::testing {

constexpr double kDeg = kPi / 180.0;

struct CupScene {
  TableScene table;
  PointCloud foreground_W;       // table.scene_W without the table plane, with normals
  std::unique_ptr<KdTree> tree;  // over foreground_W
  PointCloud model_O;            // with normals
};

// The cup scaled by `k` in every dimension (1.5: the larger cup recognition must reject).
inline CupShape ScaledCup(double k) {
  CupShape cup;
  cup.radius_m *= k;
  cup.height_m *= k;
  cup.handle_radius_m *= k;
  cup.handle_thickness_m *= k;
  return cup;
}

inline std::vector<Pose2> ThreeCupsOnTable() {
  return {{-0.25, 0.05, -1.0}, {0.0, 0.0, -1.2}, {0.25, -0.05, -1.6}};
}

inline void AttachNormals(PointCloud* cloud, const Eigen::Vector3d& viewpoint) {
  const KdTree tree(*cloud);
  NormalEstimationParams np;
  np.k = 20;
  np.viewpoint = viewpoint;
  cloud->SetNormals(EstimateNormals(*cloud, tree, np));
}

inline CupScene MakeCupScene(std::uint64_t seed, const CupShape& scene_cup = CupShape{}) {
  Rng rng(seed, "cup_scene");
  TableSceneParams params;
  params.density_per_m2 = 4.75e4;  // about 30,000 points in view
  CupScene s;
  s.table = MakeTableScene(params, scene_cup, ThreeCupsOnTable(), rng);
  PlaneSegmentationParams pp;
  pp.viewpoint = params.p_scanner_W;
  Rng ransac(seed, "ransac");
  s.foreground_W = s.table.scene_W.Select(SegmentPlane(s.table.scene_W, pp, ransac).outliers);
  AttachNormals(&s.foreground_W, params.p_scanner_W);
  s.tree = std::make_unique<KdTree>(s.foreground_W);
  const Transform& X_WO = s.table.X_WO[1];
  s.model_O = ScanModel(CupShape{}, X_WO, params.p_scanner_W, params.range_sigma_m,
                        pp.distance_threshold_m, 2000, rng);
  AttachNormals(&s.model_O, X_WO.inverse() * params.p_scanner_W);
  return s;
}

// Starts `dist_m` off X_true along eight directions and `angle_rad` about eight axes (rotation
// about the object's origin).
inline std::vector<Transform> OffsetStarts(const Transform& X_true, double dist_m,
                                           double angle_rad) {
  const Eigen::Vector3d dirs[8] = {{1, 0, 0}, {0, 1, 0},  {-1, 0, 0}, {0, -1, 0},
                                   {1, 1, 0}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, -1}};
  const Eigen::Vector3d axes[8] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},  {0, 1, 0},
                                   {1, 1, 1}, {0, 1, 1},  {1, 0, -1}, {-1, 1, 0}};
  std::vector<Transform> out;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_rad, axes[i].normalized()).toRotationMatrix();
    out.push_back({R * X_true.R, X_true.p + dist_m * dirs[i].normalized()});
  }
  return out;
}

inline IcpParams PointToPlaneParams() {
  IcpParams p;
  p.metric = IcpMetric::kPointToPlane;
  p.max_iterations = 30;
  return p;
}

}  // namespace clever::perception::testing
