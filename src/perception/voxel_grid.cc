#include "clever/perception/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>
#include <vector>

#include "clever/core/error.h"

namespace clever::perception {

PointCloud VoxelDownsample(const PointCloud& cloud, double leaf_m) {
  if (!(leaf_m > 0.0) || !std::isfinite(leaf_m)) {
    std::ostringstream msg;
    msg << "voxel grid: leaf " << leaf_m << " m (expected > 0)";
    throw InputError(msg.str());
  }
  if (cloud.empty()) return cloud;
  Eigen::Vector3d lo = cloud.points()[0];
  Eigen::Vector3d hi = lo;
  for (const Eigen::Vector3d& p : cloud.points()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d lo_cell = (lo / leaf_m).array().floor().matrix();
  constexpr double kMaxCells = 1 << 20;  // 20 bits per axis in a 64-bit key
  for (int d = 0; d < 3; ++d) {
    if (std::floor(hi[d] / leaf_m) - lo_cell[d] >= kMaxCells) {
      std::ostringstream msg;
      msg << "voxel grid: the cloud spans " << hi[d] - lo[d] << " m on axis "
          << "xyz"[d] << ", more than 2^20 voxels of " << leaf_m << " m (expected a larger leaf)";
      throw InputError(msg.str());
    }
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d c = (cloud.points()[i] / leaf_m).array().floor().matrix() - lo_cell;
    const auto key = static_cast<std::uint64_t>(c.x()) << 40 |
                     static_cast<std::uint64_t>(c.y()) << 20 | static_cast<std::uint64_t>(c.z());
    keyed[i] = {key, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
  for (std::size_t a = 0; a < keyed.size();) {
    std::size_t b = a;
    Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum_n = Eigen::Vector3d::Zero();
    for (; b < keyed.size() && keyed[b].first == keyed[a].first; ++b) {
      sum_p += cloud.points()[keyed[b].second];
      if (cloud.has_normals()) sum_n += cloud.normals()[keyed[b].second];
    }
    points.push_back(sum_p / static_cast<double>(b - a));
    if (cloud.has_normals()) {
      normals.push_back(sum_n.norm() > 1e-9 ? sum_n.normalized()
                                            : cloud.normals()[keyed[a].second]);
    }
    a = b;
  }
  return PointCloud(cloud.frame(), std::move(points), std::move(normals));
}

}  // namespace clever::perception
