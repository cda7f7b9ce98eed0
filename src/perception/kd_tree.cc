#include "clever/perception/kd_tree.h"

#include <algorithm>
#include <limits>
#include <nanoflann.hpp>
#include <utility>

#include "clever/core/error.h"

namespace clever::perception {
namespace {

// nanoflann's dataset interface over packed xyz floats.
struct PackedPoints {
  std::vector<float> xyz;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return xyz.size() / 3; }
  [[nodiscard]] float kdtree_get_pt(std::uint32_t i, std::size_t d) const { return xyz[3 * i + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box& /*bb*/) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PackedPoints>,
                                                 PackedPoints, 3, std::uint32_t>;

// One nearest neighbour within a bound: the bound prunes the search from the start.
class NearestWithinSet {
 public:
  explicit NearestWithinSet(float bound) : worst_(bound) {}
  [[nodiscard]] std::size_t size() const { return found_ ? 1 : 0; }
  [[nodiscard]] bool full() const { return true; }
  bool addPoint(float dist, std::uint32_t index) {
    if (dist < worst_) {
      worst_ = dist;
      index_ = index;
      found_ = true;
    }
    return true;
  }
  [[nodiscard]] float worstDist() const { return worst_; }
  [[nodiscard]] bool found() const { return found_; }
  [[nodiscard]] std::uint32_t index() const { return index_; }

 private:
  float worst_;
  std::uint32_t index_ = 0;
  bool found_ = false;
};

std::vector<float> Pack(const std::vector<Eigen::Vector3d>& v) {
  std::vector<float> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) {
    out.push_back(static_cast<float>(p.x()));
    out.push_back(static_cast<float>(p.y()));
    out.push_back(static_cast<float>(p.z()));
  }
  return out;
}

}  // namespace

// `points` and `normals` are in the cloud's order (for point() and normal()); the tree searches
// `tree_points`, the same points permuted into the tree's leaf order, so that a leaf's points are
// contiguous in memory and nanoflann's index indirection is the identity (`tree_to_cloud` maps a
// tree position back to the cloud's index). Exact: the tree's partition is unchanged.
struct KdTree::Impl {
  std::string frame;
  std::vector<float> points;
  std::vector<float> normals;
  PackedPoints tree_points;
  std::vector<std::uint32_t> tree_to_cloud;
  std::unique_ptr<Tree> tree;
  // Neighbour lists: point i's list is neighbours[i * list_size, (i + 1) * list_size) (cloud
  // indices, closest first); every point strictly closer to i than sqrt(list_radius2[i]) is in it.
  std::size_t list_size = 0;
  std::vector<std::uint32_t> neighbours;
  std::vector<float> list_radius2;
};

KdTree::KdTree(const PointCloud& cloud) : KdTree(cloud, Params{}) {}

KdTree::KdTree(const PointCloud& cloud, const Params& params) : impl_(std::make_unique<Impl>()) {
  if (cloud.empty()) throw InputError("kd-tree: the cloud (frame " + cloud.frame() + ") is empty");
  if (cloud.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("kd-tree: more than 2^32 points");
  }
  if (params.neighbour_list_size < 0) {
    throw InputError("kd-tree: neighbour_list_size " + std::to_string(params.neighbour_list_size) +
                     " (expected at least 0)");
  }
  if (params.leaf_max_size < 1) {
    throw InputError("kd-tree: leaf_max_size " + std::to_string(params.leaf_max_size) +
                     " (expected at least 1)");
  }
  impl_->frame = cloud.frame();
  impl_->points = Pack(cloud.points());
  if (cloud.has_normals()) impl_->normals = Pack(cloud.normals());
  impl_->tree_points.xyz = impl_->points;
  impl_->tree = std::make_unique<Tree>(
      3, impl_->tree_points,
      nanoflann::KDTreeSingleIndexAdaptorParams(static_cast<std::size_t>(params.leaf_max_size)));
  // Permute the tree's copy into leaf order (nodes hold ranges of vAcc, which stay valid).
  std::vector<std::uint32_t>& order = impl_->tree->vAcc;
  impl_->tree_to_cloud.assign(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t d = 0; d < 3; ++d) {
      impl_->tree_points.xyz[3 * i + d] = impl_->points[3 * std::size_t{order[i]} + d];
    }
    order[i] = static_cast<std::uint32_t>(i);
  }
  if (params.neighbour_list_size > 0 && cloud.size() > 1) {
    const std::size_t k =
        std::min(static_cast<std::size_t>(params.neighbour_list_size), cloud.size());
    impl_->list_size = k;
    impl_->neighbours.resize(k * cloud.size());
    impl_->list_radius2.resize(cloud.size());
    std::vector<std::uint32_t> idx;
    std::vector<float> d2;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      Nearest(point(static_cast<std::uint32_t>(i)), static_cast<int>(k), &idx, &d2);
      std::copy(idx.begin(), idx.end(),
                impl_->neighbours.begin() + static_cast<std::ptrdiff_t>(i * k));
      // With the whole cloud listed nothing is left out: an infinite radius.
      impl_->list_radius2[i] =
          k == cloud.size() ? std::numeric_limits<float>::infinity() : d2.back();
    }
  }
}

KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

bool KdTree::NearestWithin(const Eigen::Vector3f& q, float max_dist2_m2, std::uint32_t* index,
                           float* dist2_m2, float eps) const {
  NearestWithinSet result(max_dist2_m2);
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams(0, eps, false));
  if (!result.found()) return false;
  *index = impl_->tree_to_cloud[result.index()];
  *dist2_m2 = result.worstDist();
  return true;
}

bool KdTree::NearestWithinNear(const Eigen::Vector3f& q, float max_dist2_m2, std::uint32_t hint,
                               std::uint32_t* index, float* dist2_m2) const {
  const Impl& im = *impl_;
  // Every p with |p - q| < r has |p - hint| < |q - hint| + r; with |q - hint| <= r (the caller's
  // bound covers the hint) that is < 2 r. The list holds all points closer than its radius, so
  // 4 r^2 below the list's squared radius (with a margin for round-off) makes the list enough.
  if (im.list_size == 0 || hint >= im.list_radius2.size() ||
      !(4.0f * max_dist2_m2 * (1.0f + 1e-4f) < im.list_radius2[hint]) ||
      (point(hint) - q).squaredNorm() > max_dist2_m2) {
    return NearestWithin(q, max_dist2_m2, index, dist2_m2);
  }
  float best = max_dist2_m2;
  bool found = false;
  const std::uint32_t* list = im.neighbours.data() + std::size_t{hint} * im.list_size;
  for (std::size_t k = 0; k < im.list_size; ++k) {
    const float* p = im.points.data() + 3 * std::size_t{list[k]};
    const float dx = p[0] - q.x();
    const float dy = p[1] - q.y();
    const float dz = p[2] - q.z();
    const float d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best) {
      best = d2;
      *index = list[k];
      found = true;
    }
  }
  if (found) *dist2_m2 = best;
  return found;
}

void KdTree::Nearest(const Eigen::Vector3f& q, int k, std::vector<std::uint32_t>* indices,
                     std::vector<float>* dist2_m2) const {
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(k, 0)), size());
  indices->resize(n);
  dist2_m2->resize(n);
  if (n == 0) return;
  nanoflann::KNNResultSet<float, std::uint32_t> result(n);
  result.init(indices->data(), dist2_m2->data());
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
  for (std::uint32_t& i : *indices) i = impl_->tree_to_cloud[i];
}

void KdTree::SetNormals(const std::vector<Eigen::Vector3d>& normals) {
  if (normals.size() != size()) {
    throw InputError("kd-tree: " + std::to_string(normals.size()) + " normals for " +
                     std::to_string(size()) + " points");
  }
  impl_->normals = Pack(normals);
}

std::size_t KdTree::size() const { return impl_->tree_to_cloud.size(); }
const std::string& KdTree::frame() const { return impl_->frame; }
bool KdTree::has_normals() const { return !impl_->normals.empty(); }

Eigen::Map<const Eigen::Vector3f> KdTree::point(std::uint32_t i) const {
  return Eigen::Map<const Eigen::Vector3f>(impl_->points.data() + 3 * std::size_t{i});
}

Eigen::Map<const Eigen::Vector3f> KdTree::normal(std::uint32_t i) const {
  return Eigen::Map<const Eigen::Vector3f>(impl_->normals.data() + 3 * std::size_t{i});
}

}  // namespace clever::perception
