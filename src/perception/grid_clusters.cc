#include "clever/perception/grid_clusters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "clever/core/error.h"

namespace clever::perception {

void GridClusterParams::Validate() const {
  if (!(std::isfinite(cell_m) && cell_m > 0.0))
    throw InputError("grid clusters: cell_m = " + std::to_string(cell_m) + " (expected > 0)");
}

std::vector<std::vector<std::size_t>> GridClusters(const PointCloud& cloud,
                                                   const GridClusterParams& params) {
  params.Validate();
  using Cell = std::array<std::int64_t, 3>;
  std::map<Cell, std::vector<std::size_t>> cells;
  const auto& pts = cloud.points();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Cell c = {static_cast<std::int64_t>(std::floor(pts[i].x() / params.cell_m)),
                    static_cast<std::int64_t>(std::floor(pts[i].y() / params.cell_m)),
                    static_cast<std::int64_t>(std::floor(pts[i].z() / params.cell_m))};
    cells[c].push_back(i);
  }
  std::map<Cell, int> label;
  std::vector<std::vector<std::size_t>> clusters;
  for (const auto& [start, unused] : cells) {
    if (label.count(start) != 0) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    std::vector<Cell> stack = {start};
    label[start] = id;
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      const auto& members = cells.at(c);
      clusters.back().insert(clusters.back().end(), members.begin(), members.end());
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const Cell n = {c[0] + dx, c[1] + dy, c[2] + dz};
            if (cells.count(n) == 0 || label.count(n) != 0) continue;
            label[n] = id;
            stack.push_back(n);
          }
        }
      }
    }
  }
  std::vector<std::vector<std::size_t>> kept;
  for (auto& c : clusters) {
    if (c.size() < params.min_points) continue;
    std::sort(c.begin(), c.end());
    kept.push_back(std::move(c));
  }
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return kept;
}

}  // namespace clever::perception
