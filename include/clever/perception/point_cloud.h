#pragma once
/// A point cloud: points in one named frame, with optional unit normals. The frame name follows
/// ../shared/PAPER_NOTES.md ("W" world, "P" platform, "O" an object's model frame); a scan from the
/// sim layer's laser (std::vector<Eigen::Vector3d> in W or P) becomes a cloud with
/// `PointCloud(frame, points)`.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "clever/core/types.h"

namespace clever::perception {

class PointCloud {
 public:
  PointCloud() = default;
  /// Throws clever::InputError when a point is not finite or the frame name is empty.
  PointCloud(std::string frame, std::vector<Eigen::Vector3d> points);
  /// `normals` empty or one per point, each of unit length (within 1e-6); else clever::InputError.
  PointCloud(std::string frame, std::vector<Eigen::Vector3d> points,
             std::vector<Eigen::Vector3d> normals);

  [[nodiscard]] const std::string& frame() const { return frame_; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& points() const { return points_; }
  [[nodiscard]] const std::vector<Eigen::Vector3d>& normals() const { return normals_; }
  [[nodiscard]] std::size_t size() const { return points_.size(); }
  [[nodiscard]] bool empty() const { return points_.empty(); }
  [[nodiscard]] bool has_normals() const { return !normals_.empty(); }

  /// Replaces the normals (one per point, unit length); clever::InputError otherwise.
  void SetNormals(std::vector<Eigen::Vector3d> normals);
  /// Appends another cloud of the same frame (clever::InputError otherwise). Normals are kept only
  /// when both clouds have them, or this one is empty.
  void Append(const PointCloud& other);

  /// The cloud expressed in frame A: `X_AF` maps this cloud's frame F to A; normals are rotated.
  [[nodiscard]] PointCloud Transformed(const Transform& X_AF, const std::string& frame_A) const;
  /// The points with the given indices, in order (indices checked).
  [[nodiscard]] PointCloud Select(const std::vector<std::size_t>& indices) const;

 private:
  std::string frame_ = "W";
  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3d> normals_;
};

}  // namespace clever::perception
