#include "clever/perception/normal_estimation.h"

#include <Eigen/Eigenvalues>
#include <cstdint>

#include "clever/core/error.h"

namespace clever::perception {

void NormalEstimationParams::Validate() const {
  if (k < 3) throw InputError("normal estimation: k = " + std::to_string(k) + " (expected >= 3)");
  if (!viewpoint.allFinite()) throw InputError("normal estimation: viewpoint is not finite");
}

std::vector<Eigen::Vector3d> EstimateNormals(const PointCloud& cloud, const KdTree& tree,
                                             const NormalEstimationParams& params) {
  params.Validate();
  if (tree.size() != cloud.size() || tree.frame() != cloud.frame()) {
    throw InputError("normal estimation: the kd-tree (" + std::to_string(tree.size()) +
                     " points, frame " + tree.frame() + ") was not built from this cloud (" +
                     std::to_string(cloud.size()) + " points, frame " + cloud.frame() + ")");
  }
  std::vector<Eigen::Vector3d> normals(cloud.size());
  std::vector<std::uint32_t> idx;
  std::vector<float> d2;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points()[i];
    tree.Nearest(p.cast<float>(), params.k, &idx, &d2);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::uint32_t j : idx) mean += cloud.points()[j];
    mean /= static_cast<double>(idx.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (std::uint32_t j : idx) {
      const Eigen::Vector3d d = cloud.points()[j] - mean;
      C += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
    Eigen::Vector3d n = eig.eigenvectors().col(0);  // smallest eigenvalue first
    if (!(n.norm() > 0.0) || !n.allFinite()) n = Eigen::Vector3d::UnitZ();
    n.normalize();
    if (n.dot(params.viewpoint - p) < 0.0) n = -n;
    normals[i] = n;
  }
  return normals;
}

}  // namespace clever::perception
