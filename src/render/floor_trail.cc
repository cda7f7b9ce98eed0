#include "clever/render/floor_trail.h"

#include <algorithm>
#include <utility>

namespace clever::render {
namespace {

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 < 1e-18) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace

void FloorTrail::Append(const Eigen::Vector3d& p_W) {
  if (!points_W_.empty() && (points_W_.back() - p_W).norm() < params_.min_spacing_m) return;
  if (points_W_.size() < 2) {
    points_W_.push_back(p_W);
    run_W_.assign(1, p_W);
    return;
  }
  const Eigen::Vector3d& corner = points_W_[points_W_.size() - 2];
  bool straight = run_W_.size() < params_.max_run;
  for (std::size_t i = 0; straight && i < run_W_.size(); ++i) {
    straight = DistanceToSegment(run_W_[i], corner, p_W) <= params_.tolerance_m;
  }
  if (straight) {
    points_W_.back() = p_W;  // the tip moves on; the dropped points stay within tolerance
    run_W_.push_back(p_W);
    return;
  }
  points_W_.push_back(p_W);  // the old tip becomes a corner
  run_W_.assign(1, p_W);
  if (points_W_.size() > params_.max_points) {
    std::vector<Eigen::Vector3d> thin;
    thin.reserve(points_W_.size() / 2 + 2);
    for (std::size_t i = 0; i + 1 < points_W_.size(); i += 2) thin.push_back(points_W_[i]);
    thin.push_back(points_W_.back());
    points_W_ = std::move(thin);
  }
}

}  // namespace clever::render
