#pragma once
/// A taught arm movement stored relative to what it was taught against (the paper's section 5):
/// each waypoint is the TCP pose X_FT in a named frame F, either the world (W) or an object the
/// robot located by ICP (the cup to grasp, the container to place it in), with the gripper's
/// commanded opening. Replayed where the objects stand now, every waypoint moves with its frame:
///     X_WT_now = X_WF_now X_FT,   X_FT = X_WF_taught^-1 X_WT_taught
/// so the grasp follows the cup and the placement the container, while the crude moves taught in
/// W stay where they were. MuJoCo-free; the teaching and replay skills record and read it.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "clever/core/types.h"

namespace clever::skills {

/// The frame name of the world; every other name is an object's.
inline constexpr char kWorldFrame[] = "W";

struct TaughtWaypoint {
  double t_s = 0.0;                ///< since the start of the taught motion, non-decreasing
  std::string frame;               ///< F: kWorldFrame or an object's name
  Transform X_FT;                  ///< the TCP's pose in F
  double gripper_opening_m = 0.0;  ///< commanded per-finger opening, >= 0
  std::string phase;  ///< what the worker was doing: approach, grasp, lift, transfer, place ...
  /// Taught by a crude move of the GUI (the robot drove, guidance off), not by leading the arm.
  bool by_gui = false;
};

/// A waypoint placed in the world: where the TCP goes now.
struct WorldWaypoint {
  double t_s = 0.0;
  Transform X_WT;
  double gripper_opening_m = 0.0;
  std::string phase;
};

/// The poses now of the frames a motion names (kWorldFrame need not be given).
using FramePoses = std::map<std::string, Transform>;

class TaughtMotion {
 public:
  /// The waypoint of a TCP pose X_WT taught against frame F at X_WF: X_FT = X_WF^-1 X_WT.
  static TaughtWaypoint Relative(double t_s, const std::string& frame, const Transform& X_WF,
                                 const Transform& X_WT, double gripper_opening_m,
                                 const std::string& phase);

  /// Appends a waypoint; clever::InputError naming the waypoint's index and what is wrong: time
  /// before the last waypoint's or not finite, an empty frame name, a rotation that is not one
  /// (|R^T R - I| > 1e-6 or det < 0), a negative or non-finite opening.
  void Append(const TaughtWaypoint& waypoint);

  [[nodiscard]] const std::vector<TaughtWaypoint>& waypoints() const { return waypoints_; }
  [[nodiscard]] bool empty() const { return waypoints_.empty(); }
  [[nodiscard]] double duration_s() const;
  /// The frames the waypoints name, each once, in order of first use.
  [[nodiscard]] std::vector<std::string> frames() const;

  /// Every waypoint in W for the frames' poses now; clever::InputError naming a frame the motion
  /// uses that `X_WF_now` lacks.
  [[nodiscard]] std::vector<WorldWaypoint> InWorld(const FramePoses& X_WF_now) const;

  /// Where the frames and the platform stood when the motion was taught (optional: a replay that
  /// moves the platform brings each object to where it stood relative to the platform then).
  void SetTaughtFramePose(const std::string& frame, const Transform& X_WF);
  void SetTaughtPlatformPose(const Pose2& p_W);
  [[nodiscard]] const FramePoses& taught_frame_poses() const { return taught_frames_; }
  [[nodiscard]] const std::optional<Pose2>& taught_platform_pose() const {
    return taught_platform_;
  }

  /// The TCP pose at t_s (clamped to the motion's span) for the frames' poses now: between two
  /// waypoints, both placed in W, the position linearly and the orientation by slerp; the gripper
  /// opening is the earlier waypoint's (a command holds until the next).
  [[nodiscard]] WorldWaypoint At(double t_s, const FramePoses& X_WF_now) const;

 private:
  [[nodiscard]] Transform PlaceInWorld(const TaughtWaypoint& w, const FramePoses& X_WF_now) const;

  std::vector<TaughtWaypoint> waypoints_;
  FramePoses taught_frames_;
  std::optional<Pose2> taught_platform_;
};

}  // namespace clever::skills
