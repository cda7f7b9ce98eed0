#include "clever/perception/point_cloud.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "clever/core/error.h"

namespace clever::perception {
namespace {

void CheckPoints(const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream msg;
      msg << "point cloud: point " << i << " is not finite (" << points[i].transpose() << ")";
      throw InputError(msg.str());
    }
  }
}

void CheckNormals(const std::vector<Eigen::Vector3d>& normals, std::size_t n_points) {
  if (normals.empty()) return;
  if (normals.size() != n_points) {
    throw InputError("point cloud: " + std::to_string(normals.size()) + " normals for " +
                     std::to_string(n_points) + " points (expected one per point or none)");
  }
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (!normals[i].allFinite() || std::abs(normals[i].norm() - 1.0) > 1e-6) {
      std::ostringstream msg;
      msg << "point cloud: normal " << i << " is not a unit vector (" << normals[i].transpose()
          << ")";
      throw InputError(msg.str());
    }
  }
}

}  // namespace

PointCloud::PointCloud(std::string frame, std::vector<Eigen::Vector3d> points)
    : PointCloud(std::move(frame), std::move(points), {}) {}

PointCloud::PointCloud(std::string frame, std::vector<Eigen::Vector3d> points,
                       std::vector<Eigen::Vector3d> normals)
    : frame_(std::move(frame)), points_(std::move(points)), normals_(std::move(normals)) {
  if (frame_.empty()) throw InputError("point cloud: the frame name is empty");
  CheckPoints(points_);
  CheckNormals(normals_, points_.size());
}

void PointCloud::SetNormals(std::vector<Eigen::Vector3d> normals) {
  CheckNormals(normals, points_.size());
  normals_ = std::move(normals);
}

void PointCloud::Append(const PointCloud& other) {
  if (other.frame_ != frame_ && !points_.empty()) {
    throw InputError("point cloud: cannot append a cloud in frame '" + other.frame_ +
                     "' to one in frame '" + frame_ + "'");
  }
  const bool keep_normals = (has_normals() || points_.empty()) && other.has_normals();
  if (points_.empty()) frame_ = other.frame_;
  points_.insert(points_.end(), other.points_.begin(), other.points_.end());
  if (keep_normals) {
    normals_.insert(normals_.end(), other.normals_.begin(), other.normals_.end());
  } else {
    normals_.clear();
  }
}

PointCloud PointCloud::Transformed(const Transform& X_AF, const std::string& frame_A) const {
  PointCloud out;
  out.frame_ = frame_A;
  out.points_.reserve(points_.size());
  for (const auto& p_F : points_) out.points_.push_back(X_AF * p_F);
  out.normals_.reserve(normals_.size());
  for (const auto& n_F : normals_) out.normals_.push_back((X_AF.R * n_F).normalized());
  return out;
}

PointCloud PointCloud::Select(const std::vector<std::size_t>& indices) const {
  PointCloud out;
  out.frame_ = frame_;
  out.points_.reserve(indices.size());
  for (std::size_t i : indices) {
    if (i >= points_.size()) {
      throw InputError("point cloud: index " + std::to_string(i) + " out of range (size " +
                       std::to_string(points_.size()) + ")");
    }
    out.points_.push_back(points_[i]);
    if (has_normals()) out.normals_.push_back(normals_[i]);
  }
  return out;
}

}  // namespace clever::perception
