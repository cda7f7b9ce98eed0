#include "clever/perception/free_space.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "clever/core/error.h"

namespace clever::perception {

void FreeSpaceParams::Validate() const {
  if (!(std::isfinite(cone_deg) && cone_deg > 0.0 && cone_deg <= 10.0))
    throw InputError("free space: cone_deg = " + std::to_string(cone_deg) +
                     " (expected > 0 and <= 10)");
  if (!(std::isfinite(margin_m) && margin_m >= 0.0))
    throw InputError("free space: margin_m = " + std::to_string(margin_m) + " (expected >= 0)");
  if (rays_per_point < 1 || rays_per_point > 100)
    throw InputError("free space: rays_per_point = " + std::to_string(rays_per_point) +
                     " (expected 1 to 100)");
}

FreeSpace::FreeSpace(const PointCloud& scan_S, const Eigen::Vector3d& viewpoint_S,
                     const FreeSpaceParams& params)
    : params_(params), viewpoint_S_(viewpoint_S) {
  params_.Validate();
  if (!viewpoint_S.allFinite()) throw InputError("free space: the viewpoint is not finite");
  std::vector<Eigen::Vector3d> directions;
  directions.reserve(scan_S.size());
  range_m_.reserve(scan_S.size());
  for (const Eigen::Vector3d& p : scan_S.points()) {
    const Eigen::Vector3d d = p - viewpoint_S;
    const double r = d.norm();
    if (r < 1e-6) continue;  // a return at the scanner says nothing about a direction
    directions.push_back(d / r);
    range_m_.push_back(r);
  }
  if (directions.empty()) throw InputError("free space: the scan has no rays");
  directions_ = std::make_unique<KdTree>(PointCloud(scan_S.frame(), std::move(directions)));
}

FreeSpace::~FreeSpace() = default;
FreeSpace::FreeSpace(FreeSpace&&) noexcept = default;
FreeSpace& FreeSpace::operator=(FreeSpace&&) noexcept = default;

FreeSpaceScore FreeSpace::Score(const PointCloud& model_O, const Transform& X_SO) const {
  FreeSpaceScore score;
  // Directions are unit vectors: the chord between two of them is 2 sin(angle / 2).
  const double chord = 2.0 * std::sin(0.5 * params_.cone_deg * kPi / 180.0);
  const auto max_chord2 = static_cast<float>(chord * chord);
  std::vector<std::uint32_t> idx;
  std::vector<float> d2;
  for (const Eigen::Vector3d& p_O : model_O.points()) {
    const Eigen::Vector3d d = X_SO * p_O - viewpoint_S_;
    const double r = d.norm();
    if (r < 1e-6) continue;
    directions_->Nearest((d / r).cast<float>(), params_.rays_per_point, &idx, &d2);
    double nearest_return_m = std::numeric_limits<double>::infinity();
    bool passed_by = false;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (d2[k] > max_chord2) break;  // closest first
      passed_by = true;
      nearest_return_m = std::min(nearest_return_m, range_m_[idx[k]]);
    }
    if (!passed_by) continue;
    ++score.checked;
    if (nearest_return_m > r + params_.margin_m) ++score.violating;
  }
  return score;
}

}  // namespace clever::perception
