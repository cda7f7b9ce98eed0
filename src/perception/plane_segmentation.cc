#include "clever/perception/plane_segmentation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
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
  } else if (!(axis.allFinite() && axis.norm() > 1e-9)) {
    msg << "plane segmentation: axis is not a finite, non-zero vector";
  } else if (!(max_axis_angle_rad >= 0.0 && max_axis_angle_rad <= 1.5707963267948966)) {
    msg << "plane segmentation: max_axis_angle_rad = " << max_axis_angle_rad
        << " (expected in [0, pi/2])";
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
  // MSAC's cost (Torr and Zisserman): each point costs its squared distance, at most the
  // threshold's square. Counting inliers alone favours a plane shifted or tilted to take in the
  // foot of an object's wall at the cost of a worse fit to the table.
  const double t2 = params.distance_threshold_m * params.distance_threshold_m;
  auto cost = [&](const Plane& plane) {
    double c = 0.0;
    for (const auto& q : p) c += std::min(t2, plane.SignedDistance(q) * plane.SignedDistance(q));
    return c;
  };
  const Eigen::Vector3d axis = params.axis.normalized();
  // |cos| of the largest angle allowed; at pi/2 every plane passes (cos rounds to 6e-17 > 0).
  const double min_abs_cos =
      params.max_axis_angle_rad >= 1.5707963267948966 ? 0.0 : std::cos(params.max_axis_angle_rad);
  double best_cost = std::numeric_limits<double>::infinity();
  Plane best;
  for (int it = 0; it < params.iterations; ++it) {
    const std::size_t i = rng.NextU64() % n;
    Plane plane;
    if (params.max_axis_angle_rad == 0.0) {
      plane.n = axis;  // normal fixed: one point gives the plane
    } else {
      const std::size_t j = rng.NextU64() % n;
      const std::size_t k = rng.NextU64() % n;
      const Eigen::Vector3d normal = (p[j] - p[i]).cross(p[k] - p[i]);
      if (!(normal.norm() > 1e-12)) continue;  // repeated or collinear samples
      plane.n = normal.normalized();
      if (std::abs(plane.n.dot(axis)) < min_abs_cos) continue;  // leans too far from the axis
    }
    plane.d = plane.n.dot(p[i]);
    const double c = cost(plane);
    if (c < best_cost) {
      best_cost = c;
      best = plane;
    }
  }
  std::size_t best_count = 0;
  if (std::isfinite(best_cost)) {
    for (const auto& q : p)
      best_count += std::abs(best.SignedDistance(q)) <= params.distance_threshold_m;
  }
  if (best_count < 3) return out;
  // Refit by PCA, twice, to the points within half the threshold: the core of the plane. With the
  // whole band an object's foot inside it (a cup's wall starting at the table) tilts the fit.
  const double core_m = 0.5 * params.distance_threshold_m;
  Plane fit = best;
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::size_t m = 0;
    for (const auto& q : p) {
      if (std::abs(fit.SignedDistance(q)) <= core_m) {
        mean += q;
        ++m;
      }
    }
    if (m < 3) break;  // keep the last plane
    mean /= static_cast<double>(m);
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& q : p) {
      if (std::abs(fit.SignedDistance(q)) <= core_m) C += (q - mean) * (q - mean).transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
    fit.n = eig.eigenvectors().col(0).normalized();
    fit.d = fit.n.dot(mean);
  }
  out.plane = fit;
  if (out.plane.n.dot(params.viewpoint) - out.plane.d < 0.0) {
    out.plane.n = -out.plane.n;
    out.plane.d = -out.plane.d;
  }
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
