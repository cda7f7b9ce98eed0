#pragma once
/// Synthetic surfaces for tests, benchmarks and scenarios without a simulator: points sampled
/// uniformly by area, with outward normals, and a scanner's view of them (points facing the
/// scanner, range noise along the ray; occlusion is not modelled).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "clever/core/rng.h"
#include "clever/core/types.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

/// A cup: an open cylinder (outer wall) with a handle, a half torus in the x-z plane on +x.
/// Frame O: origin at the centre of the bottom, z up the axis.
struct CupShape {
  double radius_m = 0.04;
  double height_m = 0.10;
  double handle_radius_m = 0.025;     ///< of the half torus's centre line, about (radius, 0, h/2)
  double handle_thickness_m = 0.006;  ///< radius of its tube
};

/// A box standing on its bottom face (not sampled). Frame O: origin at the centre of the bottom.
struct BoxShape {
  Eigen::Vector3d size_m = Eigen::Vector3d(0.08, 0.08, 0.10);
};

double SurfaceArea(const CupShape& cup);
double SurfaceArea(const BoxShape& box);

/// `n` points on the cup's wall and handle, in frame "O", with outward normals.
PointCloud SampleSurface(const CupShape& cup, std::size_t n, Rng& rng);
/// `n` points on the box's four sides and top, in frame "O", with outward normals.
PointCloud SampleSurface(const BoxShape& box, std::size_t n, Rng& rng);
/// `n` points on the rectangle [-sx/2, sx/2] x [-sy/2, sy/2] in z = 0 of `frame`, normal +z.
PointCloud SampleRectangle(double size_x_m, double size_y_m, std::size_t n, Rng& rng,
                           const std::string& frame);

/// The points of `surface` (with normals) that face a scanner at `p_scanner` (same frame), each
/// moved along its ray by a normal range error of `range_sigma_m`. The result has no normals.
PointCloud ScanView(const PointCloud& surface, const Eigen::Vector3d& p_scanner,
                    double range_sigma_m, Rng& rng);

/// A table top with objects on it, seen by a scanner: the paper's Figure 11 scene.
struct TableScene {
  PointCloud scene_W;           ///< the scan, frame "W"
  std::vector<Transform> X_WO;  ///< each object's true pose
  Eigen::Vector3d p_scanner_W = Eigen::Vector3d::Zero();
};

struct TableSceneParams {
  double table_height_m = 0.75;
  double table_size_x_m = 1.0;
  double table_size_y_m = 0.6;
  /// Surface points per square metre before the view is taken.
  double density_per_m2 = 9.0e4;
  /// SICK LMS200 data sheet: statistical error 5 mm (1 sigma) up to 8 m in mm mode.
  double range_sigma_m = 0.005;
  Eigen::Vector3d p_scanner_W = Eigen::Vector3d(0.0, -0.9, 1.45);
};

/// Cups of `cup` shape standing on the table centred at the origin of W, at the planar poses
/// `on_table` (x, y on the table top, yaw about z).
TableScene MakeTableScene(const TableSceneParams& params, const CupShape& cup,
                          const std::vector<Pose2>& on_table, Rng& rng);

/// The model the paper's way: the cup at `X_WO` scanned from `p_scanner_W`, cut out above
/// `min_height_m` (clear of the table it stands on), expressed in O, with `n` points kept at
/// random.
PointCloud ScanModel(const CupShape& cup, const Transform& X_WO, const Eigen::Vector3d& p_scanner_W,
                     double range_sigma_m, double min_height_m, std::size_t n, Rng& rng);

}  // namespace clever::perception
