#pragma once
/// A kd-tree over a cloud (nanoflann, single precision), built once per scene and reused by every
/// alignment against it. It keeps its own copy of the points (and normals, when the cloud has them)
/// so the cloud may go away; indices are those of the cloud it was built from.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "clever/perception/point_cloud.h"

namespace clever::perception {

class KdTree {
 public:
  struct Params {
    /// Points per leaf: smaller is a deeper tree and fewer distance evaluations per query.
    int leaf_max_size = 10;
    /// When > 0, each point's this many nearest neighbours (itself included) are listed at build
    /// time, for NearestWithinNear (exact searches that start from a nearby point). 0: none.
    int neighbour_list_size = 0;
  };

  /// Throws clever::InputError on an empty cloud or a leaf size below 1.
  explicit KdTree(const PointCloud& cloud);
  KdTree(const PointCloud& cloud, const Params& params);
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  /// The nearest point to `q` strictly closer than sqrt(max_dist2_m2): true and its index and
  /// squared distance, or false when there is none. No allocation. With `eps` > 0 the search is
  /// approximate (nanoflann): the point returned is at most (1 + eps) times farther, in squared
  /// distance, than the nearest, and may be missed when the nearest is that close to the bound.
  [[nodiscard]] bool NearestWithin(const Eigen::Vector3f& q, float max_dist2_m2,
                                   std::uint32_t* index, float* dist2_m2, float eps = 0.0f) const;
  /// NearestWithin, exact, starting from a point `hint` of the cloud near q (e.g. q's match in the
  /// last ICP iteration): when the neighbour lists are built and the ball of radius
  /// sqrt(max_dist2_m2) about q lies inside the ball about `hint` that its list covers (twice
  /// the radius less than the distance to its farthest listed neighbour), only the list is
  /// searched, for every closer point is in it; otherwise the tree is. No allocation.
  [[nodiscard]] bool NearestWithinNear(const Eigen::Vector3f& q, float max_dist2_m2,
                                       std::uint32_t hint, std::uint32_t* index,
                                       float* dist2_m2) const;
  /// The k nearest points (fewer when the cloud is smaller), closest first. `indices` and
  /// `dist2_m2` are resized to the count found.
  void Nearest(const Eigen::Vector3f& q, int k, std::vector<std::uint32_t>* indices,
               std::vector<float>* dist2_m2) const;

  /// Attaches normals (one per point, as from EstimateNormals) for point-to-plane ICP;
  /// clever::InputError on a size mismatch.
  void SetNormals(const std::vector<Eigen::Vector3d>& normals);

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] const std::string& frame() const;
  [[nodiscard]] bool has_normals() const;
  [[nodiscard]] Eigen::Map<const Eigen::Vector3f> point(std::uint32_t i) const;
  /// Only when has_normals().
  [[nodiscard]] Eigen::Map<const Eigen::Vector3f> normal(std::uint32_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clever::perception
