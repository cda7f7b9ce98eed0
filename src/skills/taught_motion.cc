#include "clever/skills/taught_motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "clever/core/error.h"

namespace clever::skills {
namespace {

[[noreturn]] void Reject(std::size_t index, const std::string& what) {
  std::ostringstream msg;
  msg << "taught motion: waypoint " << index << ": " << what;
  throw InputError(msg.str());
}

}  // namespace

TaughtWaypoint TaughtMotion::Relative(double t_s, const std::string& frame, const Transform& X_WF,
                                      const Transform& X_WT, double gripper_opening_m,
                                      const std::string& phase) {
  TaughtWaypoint w;
  w.t_s = t_s;
  w.frame = frame;
  w.X_FT = X_WF.inverse() * X_WT;
  w.gripper_opening_m = gripper_opening_m;
  w.phase = phase;
  return w;
}

void TaughtMotion::Append(const TaughtWaypoint& w) {
  const std::size_t i = waypoints_.size();
  if (!std::isfinite(w.t_s)) Reject(i, "t_s is not finite");
  if (!waypoints_.empty() && w.t_s < waypoints_.back().t_s) {
    std::ostringstream what;
    what << "t_s = " << w.t_s << " s is before the previous waypoint's " << waypoints_.back().t_s
         << " s (expected non-decreasing times)";
    Reject(i, what.str());
  }
  if (w.frame.empty()) Reject(i, "no frame (expected W or an object's name)");
  if (!w.X_FT.R.allFinite() || !w.X_FT.p.allFinite()) Reject(i, "X_FT is not finite");
  const double orthonormality =
      (w.X_FT.R.transpose() * w.X_FT.R - Eigen::Matrix3d::Identity()).norm();
  if (orthonormality > 1e-6 || w.X_FT.R.determinant() < 0.0) {
    Reject(i, "X_FT's rotation is not a rotation (expected R^T R = I, det R = 1)");
  }
  if (!(std::isfinite(w.gripper_opening_m) && w.gripper_opening_m >= 0.0)) {
    Reject(i, "gripper_opening_m is negative or not finite");
  }
  waypoints_.push_back(w);
}

double TaughtMotion::duration_s() const {
  return waypoints_.empty() ? 0.0 : waypoints_.back().t_s - waypoints_.front().t_s;
}

std::vector<std::string> TaughtMotion::frames() const {
  std::vector<std::string> out;
  for (const TaughtWaypoint& w : waypoints_) {
    if (std::find(out.begin(), out.end(), w.frame) == out.end()) out.push_back(w.frame);
  }
  return out;
}

Transform TaughtMotion::PlaceInWorld(const TaughtWaypoint& w, const FramePoses& X_WF_now) const {
  if (w.frame == kWorldFrame) return w.X_FT;
  const auto it = X_WF_now.find(w.frame);
  if (it == X_WF_now.end()) {
    throw InputError("taught motion: no pose given for frame '" + w.frame +
                     "' (the motion's waypoints are taught against it)");
  }
  return it->second * w.X_FT;
}

std::vector<WorldWaypoint> TaughtMotion::InWorld(const FramePoses& X_WF_now) const {
  std::vector<WorldWaypoint> out;
  out.reserve(waypoints_.size());
  for (const TaughtWaypoint& w : waypoints_) {
    out.push_back({w.t_s, PlaceInWorld(w, X_WF_now), w.gripper_opening_m, w.phase});
  }
  return out;
}

WorldWaypoint TaughtMotion::At(double t_s, const FramePoses& X_WF_now) const {
  if (waypoints_.empty()) throw InputError("taught motion: no waypoints");
  const auto later = std::upper_bound(waypoints_.begin(), waypoints_.end(), t_s,
                                      [](double t, const TaughtWaypoint& w) { return t < w.t_s; });
  if (later == waypoints_.begin()) {
    const TaughtWaypoint& w = waypoints_.front();
    return {t_s, PlaceInWorld(w, X_WF_now), w.gripper_opening_m, w.phase};
  }
  const TaughtWaypoint& a = *(later - 1);
  if (later == waypoints_.end())
    return {t_s, PlaceInWorld(a, X_WF_now), a.gripper_opening_m, a.phase};
  const TaughtWaypoint& b = *later;
  const Transform X_WA = PlaceInWorld(a, X_WF_now);
  const Transform X_WB = PlaceInWorld(b, X_WF_now);
  const double s = (t_s - a.t_s) / (b.t_s - a.t_s);  // b.t_s > a.t_s: upper_bound's strict order
  WorldWaypoint out;
  out.t_s = t_s;
  out.X_WT.p = (1.0 - s) * X_WA.p + s * X_WB.p;
  out.X_WT.R = Eigen::Quaterniond(X_WA.R)
                   .slerp(s, Eigen::Quaterniond(X_WB.R))
                   .normalized()
                   .toRotationMatrix();
  out.gripper_opening_m = a.gripper_opening_m;
  out.phase = a.phase;
  return out;
}

void TaughtMotion::SetTaughtFramePose(const std::string& frame, const Transform& X_WF) {
  taught_frames_[frame] = X_WF;
}

void TaughtMotion::SetTaughtPlatformPose(const Pose2& p_W) { taught_platform_ = p_W; }

}  // namespace clever::skills
