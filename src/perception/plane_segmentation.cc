#include "clever/perception/plane_segmentation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "clever/core/error.h"

namespace clever::perception {

void PlaneSegmentationParams::Validate() const {
  std::ostringstream msg;
  if (!(std::isfinite(distance_threshold_m) && distance_threshold_m > 0.0)) {
    msg << "plane segmentation: distance_threshold_m = " << distance_threshold_m
        << " (expected > 0)";
  } else if (iterations < 1) {
    msg << "plane segmentation: iterations = " << iterations << " (expected >= 1)";
  } else if (!viewpoint.allFinite()) {
    msg << "plane segmentation: viewpoint is not finite";
  }
  if (!msg.str().empty()) throw InputError(msg.str());
}

PlaneSegmentation SegmentPlane(const PointCloud& cloud, const PlaneSegmentationParams& params,
                               Rng& rng) {
  params.Validate();
  PlaneSegmentation out;
  const auto& p = cloud.points();
  const std::size_t n = p.size();
  if (n < 3) return out;
  auto count_inliers = [&](const Plane& plane) {
    std::size_t c = 0;
    for (const auto& q : p) c += std::abs(plane.SignedDistance(q)) <= params.distance_threshold_m;
    return c;
  };
  std::size_t best_count = 0;
  Plane best;
  for (int it = 0; it < params.iterations; ++it) {
    const std::size_t i = rng.NextU64() % n;
    const std::size_t j = rng.NextU64() % n;
    const std::size_t k = rng.NextU64() % n;
    const Eigen::Vector3d normal = (p[j] - p[i]).cross(p[k] - p[i]);
    if (!(normal.norm() > 1e-12)) continue;  // repeated or collinear samples
    Plane plane;
    plane.n = normal.normalized();
    plane.d = plane.n.dot(p[i]);
    const std::size_t c = count_inliers(plane);
    if (c > best_count) {
      best_count = c;
      best = plane;
    }
  }
  if (best_count < 3) return out;
  // Refit to the inliers by PCA.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t m = 0;
  for (const auto& q : p) {
    if (std::abs(best.SignedDistance(q)) <= params.distance_threshold_m) {
      mean += q;
      ++m;
    }
  }
  mean /= static_cast<double>(m);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& q : p) {
    if (std::abs(best.SignedDistance(q)) <= params.distance_threshold_m) {
      C += (q - mean) * (q - mean).transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  out.plane.n = eig.eigenvectors().col(0).normalized();
  if (out.plane.n.dot(params.viewpoint - mean) < 0.0) out.plane.n = -out.plane.n;
  out.plane.d = out.plane.n.dot(mean);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(out.plane.SignedDistance(p[i])) <= params.distance_threshold_m) {
      out.inliers.push_back(i);
    } else {
      out.outliers.push_back(i);
    }
  }
  out.found = true;
  return out;
}

}  // namespace clever::perception
