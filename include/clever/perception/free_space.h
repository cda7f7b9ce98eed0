#pragma once
/// Free space seen by a scan: a laser's ray that returned from a surface passed through everything
/// between the scanner and that surface. A pose hypothesis that puts an object's points there (in
/// front of what the scanner saw, along its rays) contradicts the scan, whatever the points'
/// normals: a solid object would have stopped the rays. This tells apart hypotheses that fit the
/// same visible surface equally well but put a small feature (a cup's handle) where the scan saw
/// through, which the fit's mean square errors cannot. MuJoCo-free: clouds in, counts out.
///
/// The rays are those of one scanner position (the scan's viewpoint): each scan point is a ray
/// from it, of the point's range along the point's direction.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "clever/core/types.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct FreeSpaceParams {
  /// A ray passes by a point when their directions from the viewpoint differ by at most this
  /// (the head's LMS 200 class laser: 0.25 degrees between beams, 0.1 degree between lines) ...
  double cone_deg = 0.5;
  /// ... and a point lies in seen free space when every ray passing by it returned from farther
  /// than the point by more than this (range noise, the scanner's motion during the sweep).
  double margin_m = 0.02;
  /// Rays looked at per point: its nearest directions (those outside the cone left out).
  int rays_per_point = 8;
  /// clever::InputError naming the field.
  void Validate() const;
};

struct FreeSpaceScore {
  std::size_t checked = 0;    ///< points with a ray passing by them
  std::size_t violating = 0;  ///< ... of which every such ray went through to beyond them
  /// violating / checked (0 when none was checked).
  [[nodiscard]] double fraction() const {
    return checked == 0 ? 0.0 : static_cast<double>(violating) / static_cast<double>(checked);
  }
};

class FreeSpace {
 public:
  /// The rays of `scan_S` from `viewpoint_S`. clever::InputError for bad params or an empty scan.
  FreeSpace(const PointCloud& scan_S, const Eigen::Vector3d& viewpoint_S,
            const FreeSpaceParams& params);
  ~FreeSpace();
  FreeSpace(FreeSpace&&) noexcept;
  FreeSpace& operator=(FreeSpace&&) noexcept;
  FreeSpace(const FreeSpace&) = delete;
  FreeSpace& operator=(const FreeSpace&) = delete;

  /// How many of the points of `model_O`, placed at X_SO, lie in the scan's free space.
  [[nodiscard]] FreeSpaceScore Score(const PointCloud& model_O, const Transform& X_SO) const;

 private:
  FreeSpaceParams params_;
  Eigen::Vector3d viewpoint_S_;
  std::vector<double> range_m_;  ///< of each ray (scan point), by index
  std::unique_ptr<KdTree> directions_;
};

}  // namespace clever::perception
