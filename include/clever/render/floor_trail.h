#pragma once
/// A path drawn on the floor, kept with as few points as its look allows.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace clever::render {

/// Points of a path, simplified as they arrive: a point is dropped when the kept polyline passes
/// within `tolerance_m` of it (so a straight stretch is two points, a curve keeps a point every
/// few centimetres). Points closer than `min_spacing_m` to the last one are skipped unchecked, so
/// the path lies within about min_spacing_m + tolerance_m of the polyline. Each kept point costs a
/// draw call per frame (about 3.6 us under llvmpipe; 3,000 trail segments took 10 ms a frame before
/// simplification, measured in docs/rendering.md), so the trail's cost follows its shape, not the
/// run's length.
class FloorTrail {
 public:
  struct Params {
    double min_spacing_m = 0.01;    ///< closer to the last point than this: skipped
    double tolerance_m = 0.002;     ///< largest distance of a dropped point from the polyline
    std::size_t max_run = 400;      ///< at most this many dropped points between two kept ones
    std::size_t max_points = 1500;  ///< beyond it, every other point is dropped (the ends stay)
  };

  FloorTrail() = default;
  explicit FloorTrail(const Params& params) : params_(params) {}

  void Append(const Eigen::Vector3d& p_W);
  /// The kept points, the last one the latest appended.
  [[nodiscard]] const std::vector<Eigen::Vector3d>& points_W() const { return points_W_; }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  std::vector<Eigen::Vector3d> points_W_;
  /// Points appended since the last kept corner (points_W_[size - 2]); the tip points_W_.back()
  /// moves with the latest of them while they all stay within tolerance of the segment.
  std::vector<Eigen::Vector3d> run_W_;
};

}  // namespace clever::render
