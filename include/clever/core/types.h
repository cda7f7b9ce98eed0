#pragma once
/// Plain value types shared by every layer. Frames follow ../shared/PAPER_NOTES.md:
/// W world (z up), P platform (origin midway between the drive wheels on the floor, x forward, z
/// up), S force/torque sensor site, TCP tool centre point.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace clever {

/// Planar pose of the platform in W: `W p = (p_x, p_y, p_phi)`.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double phi_rad = 0.0;
};

/// A force and a moment. The frame and the reference point are named by the variable, e.g.
/// `F_user_P`.
struct Wrench {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
};

/// Rigid transform: rotation and translation, e.g. `X_WP` maps P coordinates to W.
struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator*(const Eigen::Vector3d& v) const { return R * v + p; }
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }
  [[nodiscard]] Transform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_mps2 = 9.81;

/// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a_rad) {
  // An angle already in range is its own remainder (exact: the quotient rounds to 0, a tie at pi
  // to the even 0), so it is returned as it is, without the costly remainder call.
  if (a_rad > -kPi && a_rad <= kPi) return a_rad;
  double w = std::remainder(a_rad, 2.0 * kPi);
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

/// The yaw of a tool orientation R_W (e.g. the TCP's, x the approach axis): the twist of R_W about
/// the world's z axis (swing-twist decomposition, 2 atan2(q_z, q_w) of its quaternion). For a tool
/// held level it is the heading of its approach axis, unchanged by a roll about that axis; for a
/// tool pointing down it is the turn about the vertical, roll included; for small tilts it differs
/// from the approach axis's heading only to second order (pitch x roll). Defined for every
/// orientation but the upside-down ones (a half turn about a horizontal axis).
inline double ToolYaw_rad(const Eigen::Matrix3d& R_W) {
  const Eigen::Quaterniond q(R_W);
  return WrapAngle(2.0 * std::atan2(q.z(), q.w()));
}

/// The platform pose as a 3D transform X_WP (P on the floor, rotated about z).
inline Transform PlatformTransform(const Pose2& p_W) {
  Transform X;
  X.R = Eigen::AngleAxisd(p_W.phi_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.p = Eigen::Vector3d(p_W.x_m, p_W.y_m, 0.0);
  return X;
}

}  // namespace clever
