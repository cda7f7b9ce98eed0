#include "clever/skills/replay.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "clever/core/error.h"

namespace clever::skills {

const char* ToString(ReplayPhase phase) {
  switch (phase) {
    case ReplayPhase::kIdle:
      return "idle";
    case ReplayPhase::kToScanPose:
      return "to_scan_pose";
    case ReplayPhase::kScanning:
      return "scanning";
    case ReplayPhase::kToStart:
      return "to_start";
    case ReplayPhase::kFollowing:
      return "following";
    case ReplayPhase::kDone:
      return "done";
    case ReplayPhase::kFailed:
      return "failed";
    case ReplayPhase::kDriving:
      return "driving";
  }
  return "unknown";
}

const char* ToString(ReplayFailure failure) {
  switch (failure) {
    case ReplayFailure::kNone:
      return "none";
    case ReplayFailure::kNotRecognised:
      return "not_recognised";
    case ReplayFailure::kUnreachable:
      return "unreachable";
    case ReplayFailure::kNoScan:
      return "no_scan";
  }
  return "unknown";
}

void ReplayParams::Validate() const {
  auto require = [](bool ok, const char* field, const char* expected) {
    if (!ok) throw InputError(std::string("replay: ") + field + " (expected " + expected + ")");
  };
  require(std::isfinite(control_period_s) && control_period_s > 0.0, "control_period_s", "> 0");
  require(scan_offset_rad.allFinite(), "scan_offset_rad", "finite");
  require(std::isfinite(joint_speed_radps) && joint_speed_radps > 0.0, "joint_speed_radps", "> 0");
  require(std::isfinite(reach_tolerance_rad) && reach_tolerance_rad > 0.0, "reach_tolerance_rad",
          "> 0");
  require(std::isfinite(max_tracking_error_m) && max_tracking_error_m > 0.0, "max_tracking_error_m",
          "> 0");
  require(std::isfinite(max_wait_s) && max_wait_s > 0.0, "max_wait_s", "> 0");
  require(!object_frame.empty() && object_frame != kWorldFrame, "object_frame",
          "a name other than W");
  require(X_WO_guess.p.allFinite() && X_WO_guess.R.allFinite(), "X_WO_guess", "finite");
  require(std::isfinite(platform_speed_mps) && platform_speed_mps > 0.0, "platform_speed_mps",
          "> 0");
  require(std::isfinite(platform_gain_per_s) && platform_gain_per_s > 0.0, "platform_gain_per_s",
          "> 0");
  require(std::isfinite(platform_tolerance_m) && platform_tolerance_m > 0.0, "platform_tolerance_m",
          "> 0");
  require(std::isfinite(min_drive_m) && std::isfinite(max_drive_m) && min_drive_m <= 0.0 &&
              max_drive_m >= 0.0,
          "min_drive_m, max_drive_m", "min <= 0 <= max");
  require(std::isfinite(max_turn_deg) && max_turn_deg >= 0.0 && max_turn_deg < 90.0, "max_turn_deg",
          ">= 0 and < 90");
  require(std::isfinite(turn_step_deg) && turn_step_deg > 0.0, "turn_step_deg", "> 0");
  require(std::isfinite(platform_turn_speed_radps) && platform_turn_speed_radps > 0.0,
          "platform_turn_speed_radps", "> 0");
  require(std::isfinite(platform_turn_tolerance_rad) && platform_turn_tolerance_rad > 0.0,
          "platform_turn_tolerance_rad", "> 0");
  require(std::isfinite(finger_clearance_m) && finger_clearance_m >= 0.0, "finger_clearance_m",
          ">= 0");
  require(std::isfinite(finger_offset_m) && finger_offset_m >= 0.0, "finger_offset_m", ">= 0");
  require(
      std::isfinite(grasp_yaw_step_deg) && grasp_yaw_step_deg > 0.0 && grasp_yaw_step_deg <= 90.0,
      "grasp_yaw_step_deg", "> 0 and <= 90");
  require(std::isfinite(max_feature_turn_deg) && max_feature_turn_deg >= 0.0 &&
              max_feature_turn_deg <= 90.0,
          "max_feature_turn_deg", "0 to 90");
  localiser.Validate();
}

Replay::Replay(const ReplayParams& params, TaughtMotion motion, control::SerialChain chain,
               perception::PointCloud model_O)
    : params_(params),
      motion_(std::move(motion)),
      chain_(std::move(chain)),
      model_O_(std::move(model_O)),
      localiser_(params.localiser) {
  params_.Validate();
  if (motion_.empty()) throw InputError("replay: the taught motion has no waypoints");
  for (const std::string& f : motion_.frames()) {
    if (f != kWorldFrame && f != params_.object_frame) {
      throw InputError("replay: the taught motion names the frame '" + f +
                       "', which is neither W nor the object's '" + params_.object_frame + "'");
    }
  }
  if (chain_.num_joints() != 7) throw InputError("replay: the arm chain must have 7 joints");
  if ((params_.move_platform || params_.grasp_about_axis) &&
      (!motion_.taught_platform_pose() ||
       motion_.taught_frame_poses().count(params_.object_frame) == 0)) {
    throw InputError(
        "replay: move_platform and grasp_about_axis need the motion's taught platform pose and "
        "the pose of '" +
        params_.object_frame + "' when taught");
  }
}

Replay::PlatformMove Replay::MoveFor(double t_s) const {
  const auto& w = motion_.waypoints();
  std::string frame = w.front().frame;
  for (const auto& x : w) {
    if (x.t_s > t_s + 1e-9) break;
    frame = x.frame;
  }
  return frame == kWorldFrame ? PlatformMove{} : object_move_;
}

Pose2 Replay::MovedPose(const Pose2& p_W, const PlatformMove& move) {
  Pose2 p = p_W;
  p.phi_rad = p_W.phi_rad + move.turn_rad;
  p.x_m += move.drive_m * std::cos(p.phi_rad);
  p.y_m += move.drive_m * std::sin(p.phi_rad);
  return p;
}

double Replay::PlacementMismatch(const std::vector<Eigen::Vector3d>& taught_J,
                                 const std::vector<Eigen::Vector3d>& now_J) {
  if (taught_J.size() != now_J.size()) {
    throw InputError("replay: PlacementMismatch needs as many points now as taught");
  }
  // The turn about z that fits best (least squares over the horizontal parts), then the worst
  // point's distance.
  double cross = 0.0;
  double dot = 0.0;
  for (std::size_t i = 0; i < taught_J.size(); ++i) {
    cross += taught_J[i].x() * now_J[i].y() - taught_J[i].y() * now_J[i].x();
    dot += taught_J[i].x() * now_J[i].x() + taught_J[i].y() * now_J[i].y();
  }
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(std::atan2(cross, dot), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double worst = 0.0;
  for (std::size_t i = 0; i < taught_J.size(); ++i)
    worst = std::max(worst, (now_J[i] - turn * taught_J[i]).norm());
  return worst;
}

double Replay::GraspYaw(double yaw_found_rad, double yaw_arm_rad, double max_feature_turn_rad) {
  // The feature's turn from its taught place in the grasp, folded over half a turn (the jaws
  // are symmetric): within the bound the arm's heading is kept, beyond it the heading is turned
  // back toward the object's until the feature is at the bound.
  const double e = WrapAngle(yaw_found_rad - yaw_arm_rad);
  const double folded = std::abs(e) <= 0.5 * kPi ? e : WrapAngle(e - std::copysign(kPi, e));
  if (std::abs(folded) <= max_feature_turn_rad) return WrapAngle(yaw_arm_rad);
  return WrapAngle(yaw_arm_rad + std::copysign(std::abs(folded) - max_feature_turn_rad, folded));
}

double Replay::ClearGraspYaw(double yaw_found_rad, double yaw_arm_rad, double max_feature_turn_rad,
                             double step_rad, const std::function<bool(double)>& clear) {
  const double nearest = GraspYaw(yaw_found_rad, yaw_arm_rad, max_feature_turn_rad);
  if (clear(nearest)) return nearest;
  auto within_bound = [&](double yaw) {
    const double e = WrapAngle(yaw_found_rad - yaw);
    const double folded = std::abs(e) <= 0.5 * kPi ? e : WrapAngle(e - std::copysign(kPi, e));
    return std::abs(folded) <= max_feature_turn_rad + 1e-9;
  };
  const int steps = static_cast<int>(std::ceil(kPi / step_rad));
  for (int k = 1; k <= steps; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const double yaw = WrapAngle(yaw_arm_rad + sign * k * step_rad);
      if (within_bound(yaw) && clear(yaw)) return yaw;
    }
  }
  return nearest;
}

namespace {
double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// The object's frame turned by `turn_rad` about the vertical through axis_W.
Transform TurnedAbout(const Transform& X_WO, const Eigen::Vector3d& axis_W, double turn_rad) {
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Transform X;
  X.R = turn * X_WO.R;
  X.p = axis_W + turn * (X_WO.p - axis_W);
  return X;
}
}  // namespace

Transform Replay::PlatformPose(const Pose2& p_W) {
  Transform X;
  X.p = Eigen::Vector3d(p_W.x_m, p_W.y_m, 0.0);
  X.R = Eigen::AngleAxisd(p_W.phi_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

void Replay::Start(const ReplayArm& q_start) {
  q_start_ = q_start;
  q_scan_ = q_start + params_.scan_offset_rad;
  goal_ = q_start;
  phase_ = ReplayPhase::kToScanPose;
}

ReplayArm Replay::StepTowards(const ReplayArm& from, const ReplayArm& to) const {
  // A straight line in joint space, the joint with the farthest to go at joint_speed_radps.
  const double max_step = params_.joint_speed_radps * params_.control_period_s;
  const ReplayArm d = to - from;
  const double largest = d.cwiseAbs().maxCoeff();
  if (largest <= max_step) return to;
  return from + d * (max_step / largest);
}

void Replay::Fail(ReplayFailure why, double t_s) {
  failure_ = why;
  phase_ = ReplayPhase::kFailed;
  done_s_ = t_s;
}

control::DlsIk::Result Replay::Solve(const Transform& X_WT, const Pose2& p_W,
                                     const ReplayArm& q_from, double max_step_rad) const {
  control::DlsIk::Params ikp;
  ikp.max_joint_step_rad = max_step_rad;
  ikp.q_pref_rad = Eigen::VectorXd(q_start_);
  ikp.elbow_joint = 3;
  const control::DlsIk ik(chain_, ikp);
  const Transform X_PT = PlatformPose(p_W).inverse() * X_WT;
  return ik.Solve(X_PT, Eigen::VectorXd(q_from));
}

/// What OnScan's choices need: the taught poses, where the object is now, the grasp.
struct Replay::ScanGeometry {
  Pose2 p_W;  ///< odometry at the scan
  Eigen::Vector3d j1_P;
  Pose2 p_taught;
  Transform X_WP_taught;
  Transform X_WO_taught;
  Eigen::Vector3d p_PO_taught;
  Eigen::Vector3d p_PO_now;
  // The grasp: the tool's place in the object's frame when the jaws closed (the object's axis
  // for grasp_about_axis), and the jaws' opening just before.
  Eigen::Vector3d axis_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_W = Eigen::Vector3d::Zero();
  Transform X_OT_grasp;
  double open_m = 0.0;
  double yaw_found = 0.0;
  double feature_bound = 0.0;
  // The object's part of the motion: its tool points in O, and relative to the first joint in P
  // when taught.
  std::vector<Eigen::Vector3d> points_O;
  std::vector<Eigen::Vector3d> taught_J;
};

void Replay::OnScan(const perception::PointCloud& cloud_P, const Eigen::Vector3d& viewpoint_P,
                    const Pose2& p_W) {
  if (phase_ != ReplayPhase::kScanning) return;
  const Transform X_WP = PlatformPose(p_W);
  const perception::PointCloud cloud_W = cloud_P.Transformed(X_WP, kWorldFrame);
  localisation_ = localiser_.Localise(model_O_, cloud_W, X_WP * viewpoint_P, params_.X_WO_guess);
  if (!localisation_->recognised()) {
    Fail(ReplayFailure::kNotRecognised, -1.0);
    return;
  }
  X_WO_ = localisation_->X_SO();
  p_start_W_ = p_W;
  p_start_known_ = true;
  leg_turn_rad_ = 0.0;
  object_move_ = PlatformMove{};
  placement_mismatch_m_ = -1.0;
  X_WO_motion_ = X_WO_;
  grasp_turn_rad_ = 0.0;
  if (params_.move_platform || params_.grasp_about_axis) {
    const ScanGeometry g = Geometry(p_W);
    if (params_.move_platform) object_move_ = ChooseMove(g);
    if (params_.grasp_about_axis) PlaceGrasp(g, cloud_W);
    placement_mismatch_m_ = Mismatch(g, object_move_, X_WO_motion_);
  }
  phase_ = ReplayPhase::kToStart;
}

Replay::ScanGeometry Replay::Geometry(const Pose2& p_W) const {
  ScanGeometry g;
  g.p_W = p_W;
  g.j1_P = chain_.FirstJointOrigin();
  g.p_taught = *motion_.taught_platform_pose();
  g.X_WP_taught = PlatformPose(g.p_taught);
  g.X_WO_taught = motion_.taught_frame_poses().at(params_.object_frame);
  g.p_PO_taught = g.X_WP_taught.inverse() * g.X_WO_taught.p;
  g.p_PO_now = PlatformPose(p_W).inverse() * X_WO_.p;
  double opening = -1.0;
  for (const TaughtWaypoint& w : motion_.waypoints()) {
    if (w.frame == params_.object_frame && opening >= 0.0 && w.gripper_opening_m < opening) {
      g.axis_O = w.X_FT.p;
      g.X_OT_grasp = w.X_FT;
      g.open_m = opening;
      break;
    }
    opening = w.gripper_opening_m;
  }
  g.axis_W = X_WO_ * Eigen::Vector3d(g.axis_O.x(), g.axis_O.y(), 0.0);
  g.yaw_found = YawOf(X_WO_.R);
  g.feature_bound = params_.max_feature_turn_deg * kPi / 180.0;
  for (const TaughtWaypoint& w : motion_.waypoints()) {
    if (w.frame != params_.object_frame) continue;
    g.points_O.push_back(w.X_FT.p);
    g.taught_J.push_back(g.X_WP_taught.inverse() * (g.X_WO_taught * w.X_FT.p) - g.j1_P);
  }
  return g;
}

Eigen::Vector3d Replay::ObjectAfter(const ScanGeometry& g, const PlatformMove& move) {
  // Turned at P, then driven along x.
  Eigen::Vector3d p = g.p_PO_now;
  if (move.turn_rad != 0.0) {
    p = Eigen::AngleAxisd(-move.turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * p;
  }
  p.x() -= move.drive_m;
  return p;
}

double Replay::YawArmAfter(const ScanGeometry& g, const PlatformMove& move) {
  // The object's taught heading relative to the platform, turned by how much farther round the
  // arm's first joint it stands after the move; the arm turns at its first joint, the rest as
  // taught.
  const Eigen::Vector3d p_PO_there = ObjectAfter(g, move);
  const double bearing_taught =
      std::atan2(g.p_PO_taught.y() - g.j1_P.y(), g.p_PO_taught.x() - g.j1_P.x());
  const double bearing_there = std::atan2(p_PO_there.y() - g.j1_P.y(), p_PO_there.x() - g.j1_P.x());
  return g.p_W.phi_rad + move.turn_rad + (YawOf(g.X_WO_taught.R) - g.p_taught.phi_rad) +
         (bearing_there - bearing_taught);
}

double Replay::Mismatch(const ScanGeometry& g, const PlatformMove& move, const Transform& X_WO_m) {
  const Transform X_PW_m = PlatformPose(MovedPose(g.p_W, move)).inverse();
  std::vector<Eigen::Vector3d> now_J;
  now_J.reserve(g.points_O.size());
  for (const Eigen::Vector3d& p : g.points_O) now_J.push_back(X_PW_m * (X_WO_m * p) - g.j1_P);
  return PlacementMismatch(g.taught_J, now_J);
}

Replay::PlatformMove Replay::MoveForTurn(const ScanGeometry& g, double turn_rad,
                                         bool* bounded) const {
  // The object at the distance from the first joint (in x, y of P) it was taught at: the drive
  // along the heading that puts it there with its sideways offset as it is then. The bounds are
  // on the first joint's advance along the start's heading.
  PlatformMove m;
  m.turn_rad = turn_rad;
  if (bounded != nullptr) *bounded = false;
  const double r_taught = (g.p_PO_taught - g.j1_P).head<2>().norm();
  const Eigen::Vector3d p = ObjectAfter(g, m);
  const double y_rel = p.y() - g.j1_P.y();
  if (std::abs(y_rel) >= r_taught) {
    if (bounded != nullptr) *bounded = true;
    return m;
  }
  const double x_rel = std::sqrt(r_taught * r_taught - y_rel * y_rel);
  const double d = p.x() - g.j1_P.x() - x_rel;
  double lo = params_.min_drive_m;
  double hi = params_.max_drive_m;
  if (turn_rad != 0.0) {
    // advance(d) = cos(turn) (j1.x + d) - sin(turn) j1.y - j1.x
    const double c = std::cos(turn_rad);
    const double sn = std::sin(turn_rad);
    lo = (g.j1_P.x() + params_.min_drive_m + sn * g.j1_P.y()) / c - g.j1_P.x();
    hi = (g.j1_P.x() + params_.max_drive_m + sn * g.j1_P.y()) / c - g.j1_P.x();
  }
  m.drive_m = std::clamp(d, lo, hi);
  if (bounded != nullptr) *bounded = d < lo || d > hi;
  if (std::abs(m.drive_m) < 0.01) m.drive_m = 0.0;  // within the arm's reach
  return m;
}

Replay::PlatformMove Replay::ChooseMove(const ScanGeometry& g) const {
  bool bounded = false;
  PlatformMove best_move = MoveForTurn(g, 0.0, &bounded);
  if (!bounded || params_.max_turn_deg <= 0.0) return best_move;
  // The turns tried from the smallest out, each way: the first of the least mismatch wins (the
  // grasp turned as PlaceGrasp turns it, without the clearance check).
  auto mismatch_for = [&](const PlatformMove& m) {
    Transform X_WO_m = X_WO_;
    if (params_.grasp_about_axis) {
      const double yaw = GraspYaw(g.yaw_found, YawArmAfter(g, m), g.feature_bound);
      X_WO_m = TurnedAbout(X_WO_, g.axis_W, WrapAngle(yaw - g.yaw_found));
    }
    return Mismatch(g, m, X_WO_m);
  };
  const double step = params_.turn_step_deg * kPi / 180.0;
  const int steps =
      static_cast<int>(std::floor(params_.max_turn_deg / params_.turn_step_deg + 1e-9));
  double best = mismatch_for(best_move);
  for (int k = 1; k <= steps; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const PlatformMove m = MoveForTurn(g, sign * k * step, nullptr);
      const double e = mismatch_for(m);
      if (e < best) {
        best = e;
        best_move = m;
      }
    }
  }
  return best_move;
}

void Replay::PlaceGrasp(const ScanGeometry& g, const perception::PointCloud& cloud_W) {
  const double yaw_arm = YawArmAfter(g, object_move_);
  std::vector<Eigen::Vector3d> obstacles_W;
  if (params_.finger_clearance_m > 0.0) {
    // The object's body: within its model's median distance from the axis (its wall), and 1 cm.
    std::vector<double> r_model;
    r_model.reserve(model_O_.size());
    for (const Eigen::Vector3d& p : model_O_.points())
      r_model.push_back((p - g.axis_O).head<2>().norm());
    const std::size_t half = r_model.size() / 2;
    std::nth_element(r_model.begin(), r_model.begin() + static_cast<std::ptrdiff_t>(half),
                     r_model.end());
    const double r_body = r_model[half] + 0.01;
    const double reach = 0.05 + g.open_m + params_.finger_offset_m + params_.finger_clearance_m +
                         g.X_OT_grasp.p.head<2>().norm();
    for (const Eigen::Vector3d& p : cloud_W.points()) {
      const double above = p.z() - X_WO_.p.z();
      const double r = (p - g.axis_W).head<2>().norm();
      if (above > 0.01 && above < 0.3 && r > r_body && r < reach) obstacles_W.push_back(p);
    }
  }
  // The scan points within the clearance of the two open fingers at the grasp, the part placed
  // at `yaw`.
  auto obstacle_points = [&](double yaw) {
    const Transform X_WT =
        TurnedAbout(X_WO_, g.axis_W, WrapAngle(yaw - g.yaw_found)) * g.X_OT_grasp;
    Eigen::Vector3d jaw_W = X_WT.R.col(1);  // the jaws close along the tool's y
    jaw_W.z() = 0.0;
    if (jaw_W.norm() < 1e-6) return 0;
    jaw_W.normalize();
    int n = 0;
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d finger_W = X_WT.p + side * (g.open_m + params_.finger_offset_m) * jaw_W;
      for (const Eigen::Vector3d& p : obstacles_W)
        if ((p - finger_W).head<2>().norm() <= params_.finger_clearance_m) ++n;
    }
    return n;
  };
  double yaw = GraspYaw(g.yaw_found, yaw_arm, g.feature_bound);
  grasp_obstacle_points_ = 0;
  if (params_.finger_clearance_m > 0.0) {
    grasp_obstacle_points_ = obstacle_points(yaw);
    yaw = ClearGraspYaw(g.yaw_found, yaw_arm, g.feature_bound,
                        params_.grasp_yaw_step_deg * kPi / 180.0,
                        [&](double y) { return obstacle_points(y) == 0; });
  }
  grasp_turn_rad_ = WrapAngle(yaw - g.yaw_found);
  X_WO_motion_ = TurnedAbout(X_WO_, g.axis_W, grasp_turn_rad_);
}

double Replay::AlongLeg(const Pose2& p_W) const {
  const double heading = p_start_W_.phi_rad + leg_turn_rad_;
  return (p_W.x_m - p_start_W_.x_m) * std::cos(heading) +
         (p_W.y_m - p_start_W_.y_m) * std::sin(heading);
}

Replay::PlatformCommand Replay::DriveTowards(const Pose2& p_W, const PlatformMove& target) {
  PlatformCommand c;
  auto speed = [&](double to_go_m) {
    return std::clamp(params_.platform_gain_per_s * to_go_m, -params_.platform_speed_mps,
                      params_.platform_speed_mps);
  };
  auto turn_rate = [&](double to_go_rad) {
    return std::clamp(params_.platform_gain_per_s * to_go_rad, -params_.platform_turn_speed_radps,
                      params_.platform_turn_speed_radps);
  };
  if (target.turn_rad != leg_turn_rad_) {
    // Another heading: back to where the platform stood along this one, then turn in place.
    const double along = AlongLeg(p_W);
    if (std::abs(along) > params_.platform_tolerance_m) {
      c.v_lin_mps = speed(-along);
      return c;
    }
    const double heading_error = WrapAngle(p_start_W_.phi_rad + target.turn_rad - p_W.phi_rad);
    if (std::abs(heading_error) > params_.platform_turn_tolerance_rad) {
      c.v_rot_radps = turn_rate(heading_error);
      return c;
    }
    leg_turn_rad_ = target.turn_rad;
  }
  const double to_go = target.drive_m - AlongLeg(p_W);
  if (std::abs(to_go) <= params_.platform_tolerance_m) {
    c.there = true;
    return c;
  }
  c.v_lin_mps = speed(to_go);
  return c;
}

Replay::Output Replay::Step(const Input& in) {
  Output out;
  if (done_s_ < 0.0 && finished()) done_s_ = in.t_s;  // a failure decided outside Step
  switch (phase_) {
    case ReplayPhase::kIdle:
    case ReplayPhase::kDone:
    case ReplayPhase::kFailed:
      break;
    case ReplayPhase::kToScanPose:
      goal_ = StepTowards(goal_, q_scan_);
      if ((in.q - q_scan_).cwiseAbs().maxCoeff() <= params_.reach_tolerance_rad) {
        phase_ = ReplayPhase::kScanning;
        out.request_scan = !scan_requested_;
        scan_requested_ = true;
      }
      break;
    case ReplayPhase::kScanning:
      break;  // OnScan moves on
    case ReplayPhase::kDriving: {
      const PlatformCommand c =
          DriveTowards(in.p_W, MoveFor(follow_t_s_ + params_.control_period_s));
      if (c.there) {
        phase_ = ReplayPhase::kFollowing;
        break;
      }
      out.v_lin_mps = c.v_lin_mps;
      out.v_rot_radps = c.v_rot_radps;
      break;
    }
    case ReplayPhase::kToStart: {
      if (params_.move_platform && p_start_known_) {
        // A motion that begins in the object's frame: the platform goes there first.
        const PlatformCommand c = DriveTowards(in.p_W, MoveFor(0.0));
        if (!c.there) {
          out.v_lin_mps = c.v_lin_mps;
          out.v_rot_radps = c.v_rot_radps;
          break;
        }
      }
      const FramePoses frames{{params_.object_frame, X_WO_motion_}};
      const WorldWaypoint first = motion_.At(0.0, frames);
      const double max_step = params_.joint_speed_radps * params_.control_period_s;
      const auto r = Solve(first.X_WT, in.p_W, goal_, max_step);
      goal_ = ReplayArm(r.q);
      const bool there = r.position_error_m <= params_.max_tracking_error_m &&
                         (in.q - goal_).cwiseAbs().maxCoeff() <= params_.reach_tolerance_rad;
      if (r.clamped_to_reach) {
        out.tracking_error_m = r.position_error_m;
        Fail(ReplayFailure::kUnreachable, in.t_s);
        break;
      }
      if (there) {
        phase_ = ReplayPhase::kFollowing;
        follow_start_s_ = in.t_s;
        follow_t_s_ = 0.0;
        last_opening_m_ = first.gripper_opening_m;
        out.gripper_command_m = first.gripper_opening_m;
      }
      break;
    }
    case ReplayPhase::kFollowing: {
      // The motion's clock advances one period when the arm's goal reached the next point of the
      // path; where it could not (a jump between frames: the object-relative part placed where
      // the object is now, the W part where it was), the clock waits while the IK catches up.
      const FramePoses frames{{params_.object_frame, X_WO_motion_}};
      const double t_next = std::min(follow_t_s_ + params_.control_period_s, motion_.duration_s());
      if (params_.move_platform && p_start_known_) {
        const PlatformMove next = MoveFor(t_next);
        if (next.turn_rad != leg_turn_rad_ ||
            std::abs(next.drive_m - AlongLeg(in.p_W)) > 2.0 * params_.platform_tolerance_m) {
          phase_ = ReplayPhase::kDriving;  // the arm held, the clock waiting
          break;
        }
      }
      const WorldWaypoint w = motion_.At(t_next, frames);
      const auto r = Solve(w.X_WT, in.p_W, in.q_goal_prev,
                           params_.joint_speed_radps * params_.control_period_s);
      goal_ = ReplayArm(r.q);
      out.tracking_error_m = r.position_error_m;
      if (r.position_error_m <= params_.max_tracking_error_m) {
        follow_t_s_ = t_next;
        wait_s_ = 0.0;
        if (w.gripper_opening_m != last_opening_m_) {
          out.gripper_command_m = w.gripper_opening_m;
          last_opening_m_ = w.gripper_opening_m;
        }
      } else {
        wait_s_ += params_.control_period_s;
        waited_s_ += params_.control_period_s;
        max_tracking_error_m_ = std::max(max_tracking_error_m_, r.position_error_m);
        if (r.clamped_to_reach || wait_s_ > params_.max_wait_s) {
          Fail(ReplayFailure::kUnreachable, in.t_s);
          break;
        }
      }
      if (follow_t_s_ >= motion_.duration_s()) {
        phase_ = ReplayPhase::kDone;
        done_s_ = in.t_s;
      }
      break;
    }
  }
  out.q_goal = goal_;
  return out;
}

}  // namespace clever::skills
