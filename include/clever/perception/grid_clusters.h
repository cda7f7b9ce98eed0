#pragma once
/// Objects apart from each other in a foreground cloud (the table removed): the points binned on a
/// cubic grid, the occupied cells joined with their 26 neighbours into connected components. Two
/// objects farther apart than one cell (plus the points' spread within it) fall into separate
/// clusters; a cell size above the scan's point spacing keeps one object in one. Deterministic:
/// the clusters are ordered by their lowest point index, their indices ascending.
#include <cstddef>
#include <vector>

#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct GridClusterParams {
  double cell_m = 0.02;
  std::size_t min_points = 20;  ///< smaller components are dropped (stray returns)
  /// clever::InputError naming the field.
  void Validate() const;
};

/// The clusters of `cloud`, each as the indices of its points.
std::vector<std::vector<std::size_t>> GridClusters(const PointCloud& cloud,
                                                   const GridClusterParams& params);

}  // namespace clever::perception
