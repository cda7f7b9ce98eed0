#pragma once
/// Replay of a taught motion where the object stands now (paper section 5). A tick-driven state
/// machine, MuJoCo-free: readings (encoders, odometry) and a scan cloud in, joint goals for the
/// 4 Hz arm bridge and jaw commands out.
///
///   to scan pose  the arm moves (joint space, joint_speed_radps) to the posture that keeps it out
///                 of the head scanner's view
///   scanning      the caller takes a head scan (Output::request_scan once) and hands it over
///                 (OnScan): the object model is localised by ICP from the guess (Localiser);
///                 recognised: X_WO = X_WP(odometry) X_PO; not: failed, not recognised
///   to start      the arm goes to the first waypoint placed where the object is, through the IK
///                 (each period at most joint_speed_radps per joint), until it is there; with
///                 move_platform and a motion that begins in the object's frame, the platform
///                 moves first (as in driving)
///   following     every control period the next point of the motion (TaughtMotion::At, the object
///                 frame at X_WO, W where it was) through the IK from the bridge's goal, each joint
///                 at most joint_speed_radps; the motion's clock advances only when the IK came
///                 within max_tracking_error_m of that point, else it waits (where the path jumps
///                 between the object's frame and W); waiting longer than max_wait_s, or a point
///                 out of reach: failed, unreachable. The jaw command whenever a waypoint changes
///                 it
///   driving       (move_platform) before a part of the motion in another frame, the platform
///                 moves to where that part needs it (the object's part: the object at its taught
///                 distance from the arm's first joint, the platform turned in place first when
///                 the drive's bounds keep it farther; W's: back to the start, then turned back),
///                 the arm held, the motion's clock waiting
///   done          the motion's end held; failed: the arm held where it is, jaws as they were
/// The tool poses are taken in P through the odometry.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "clever/control/dls_ik.h"
#include "clever/control/serial_chain.h"
#include "clever/core/types.h"
#include "clever/perception/localiser.h"
#include "clever/perception/point_cloud.h"
#include "clever/skills/taught_motion.h"

namespace clever::skills {

using ReplayArm = Eigen::Matrix<double, 7, 1>;

enum class ReplayPhase {
  kIdle,
  kToScanPose,
  kScanning,
  kToStart,
  kFollowing,
  kDone,
  kFailed,
  kDriving,
};
enum class ReplayFailure { kNone, kNotRecognised, kUnreachable, kNoScan };

const char* ToString(ReplayPhase phase);
const char* ToString(ReplayFailure failure);

struct ReplayParams {
  double control_period_s = 0.25;
  ReplayArm scan_offset_rad = ReplayArm::Zero();  ///< from the posture at the start
  double joint_speed_radps = 0.4;
  double reach_tolerance_rad = 0.005;  ///< a joint-space target counts as reached within this
  /// The motion's clock advances a period only when the IK came within this of the path's next
  /// point; else it waits while the arm catches up ...
  double max_tracking_error_m = 0.002;
  /// ... at most this long at a time: then failed, unreachable (so is a target out of reach).
  double max_wait_s = 5.0;
  /// The motion's object frame (the one it names besides W) and where the robot expects it.
  std::string object_frame = "cup";
  Transform X_WO_guess;
  perception::LocaliserParams localiser;
  /// Out of the arm's reach from where it stands: the platform drives straight along its heading
  /// (before the object's part of the motion) so that the object comes to the distance from the
  /// arm's first joint at which it was taught, and back to where it stood for the W part. Needs
  /// the motion's taught poses (TaughtMotion::taught_frame_poses, taught_platform_pose).
  bool move_platform = false;
  double platform_speed_mps = 0.15;     ///< at most
  double platform_gain_per_s = 1.0;     ///< speed per metre to go
  double platform_tolerance_m = 0.003;  ///< there when this close
  /// The drive's bounds: how far the arm's first joint may come along the heading at the start
  /// (toward the table and back), whichever way the platform turned; P's own drive when it does
  /// not turn.
  double min_drive_m = -0.15;
  double max_drive_m = 0.5;
  /// When the bounds keep the object farther from (or nearer to) the arm than taught, the
  /// platform first turns in place, by at most this much either way (0: it never turns), to the
  /// heading (in steps of turn_step_deg) from which the drive leaves the object's part of the
  /// motion nearest to what the arm did when taught: the largest distance, over the part's
  /// waypoints, between where the tool is to go and where it went when taught, both relative to
  /// the arm's first joint, the taught path turned about that joint's axis to fit best
  /// (PlacementMismatch). The turn is made where the platform stood, and undone there.
  double max_turn_deg = 0.0;
  double turn_step_deg = 0.5;
  double platform_turn_speed_radps = 0.2;      ///< at most
  double platform_turn_tolerance_rad = 0.003;  ///< there when this close (the gain as above)
  /// An object that is a body of revolution but for one feature the jaws must keep clear of (a
  /// cup and its handle) can be grasped from any side but the feature's. With this set the
  /// object's part of the motion is turned about the object's axis (the taught grasp's centre:
  /// where the tool stood when the jaws closed) so that it meets the arm as it was taught (the
  /// object's heading relative to the line from the arm's first joint as then), but no further
  /// than leaves the feature within max_feature_turn_deg of where it was in the taught grasp or of
  /// the opposite side (the jaws are symmetric). Without it the part is placed as the object
  /// was found.
  bool grasp_about_axis = false;
  double max_feature_turn_deg = 30.0;
  /// ... and the jaws kept clear of what else the scan saw there: of those headings, the nearest
  /// to the arm's at which no scan point above the object's floor (other than the object's own
  /// body, within its model's radius of the axis) lies within finger_clearance_m of where either
  /// open finger comes down at the grasp (finger_offset_m beyond the jaws' opening from the tool).
  /// 0: no such check.
  double finger_clearance_m = 0.0;
  double finger_offset_m = 0.006;   ///< half a finger's thickness (the PG 70's: 12 mm)
  double grasp_yaw_step_deg = 5.0;  ///< the headings tried, this far apart
  /// clever::InputError naming the field.
  void Validate() const;
};

class Replay {
 public:
  struct Input {
    double t_s = 0.0;
    ReplayArm q = ReplayArm::Zero();            ///< encoders
    ReplayArm q_goal_prev = ReplayArm::Zero();  ///< the bridge's goal
    Pose2 p_W;                                  ///< odometry
  };
  struct Output {
    ReplayArm q_goal = ReplayArm::Zero();
    double gripper_command_m = -1.0;  ///< < 0: no new command
    bool request_scan = false;        ///< take a head scan now and hand it to OnScan
    double tracking_error_m = 0.0;    ///< the IK's position residual this period (following)
    double v_lin_mps = 0.0;           ///< the platform's speed along its heading
    double v_rot_radps = 0.0;         ///< the platform's turn rate
  };

  /// `chain` is the arm in P; `model_O` the object's model cloud. clever::InputError for bad
  /// params, an empty motion or one that names a frame other than W and `object_frame`.
  Replay(const ReplayParams& params, TaughtMotion motion, control::SerialChain chain,
         perception::PointCloud model_O);

  /// Begins with the arm at `q_start` (its goal too).
  void Start(const ReplayArm& q_start);
  [[nodiscard]] Output Step(const Input& in);
  /// The scan asked for: points and the scanner's position in P of the scan, and the odometry
  /// pose then.
  void OnScan(const perception::PointCloud& cloud_P, const Eigen::Vector3d& viewpoint_P,
              const Pose2& p_W);

  [[nodiscard]] ReplayPhase phase() const { return phase_; }
  [[nodiscard]] ReplayFailure failure() const { return failure_; }
  [[nodiscard]] bool finished() const {
    return phase_ == ReplayPhase::kDone || phase_ == ReplayPhase::kFailed;
  }
  [[nodiscard]] bool has_arm() const { return phase_ != ReplayPhase::kIdle; }
  /// After the scan: the localisation (and X_WO when recognised).
  [[nodiscard]] const std::optional<perception::Localisation>& localisation() const {
    return localisation_;
  }
  [[nodiscard]] const Transform& X_WO() const { return X_WO_; }
  /// Where the object's part of the motion is placed: X_WO, turned about the object's axis with
  /// grasp_about_axis (by grasp_turn_rad()).
  [[nodiscard]] const Transform& X_WO_motion() const { return X_WO_motion_; }
  [[nodiscard]] double grasp_turn_rad() const { return grasp_turn_rad_; }
  /// The turn of grasp_about_axis: the heading (W) at which the object's part of the motion is
  /// placed, from the object's heading found (yaw_found_rad), the heading that would meet the arm
  /// as taught (yaw_arm_rad) and the bound on the feature's turn (folded over half a turn).
  [[nodiscard]] static double GraspYaw(double yaw_found_rad, double yaw_arm_rad,
                                       double max_feature_turn_rad);
  /// GraspYaw's heading when `clear` accepts it; else the nearest to yaw_arm_rad of the headings
  /// step_rad apart from it that keep the feature within the bound and that `clear` accepts; none:
  /// GraspYaw's heading.
  [[nodiscard]] static double ClearGraspYaw(double yaw_found_rad, double yaw_arm_rad,
                                            double max_feature_turn_rad, double step_rad,
                                            const std::function<bool(double)>& clear);
  /// Scan points that kept the jaws from the heading nearest the arm's (grasp_about_axis with
  /// finger_clearance_m; 0 when that heading was clear).
  [[nodiscard]] int grasp_obstacle_points() const { return grasp_obstacle_points_; }
  /// The largest IK residual of a period the clock waited in, and the time waited in all.
  [[nodiscard]] double max_tracking_error_m() const { return max_tracking_error_m_; }
  [[nodiscard]] double waited_s() const { return waited_s_; }
  [[nodiscard]] double follow_start_s() const { return follow_start_s_; }
  [[nodiscard]] double done_s() const { return done_s_; }
  [[nodiscard]] const TaughtMotion& motion() const { return motion_; }
  /// Where the platform goes for the object's part of the motion, from where it stood: turned in
  /// place by turn_rad, then driven drive_m along the new heading (both 0 without a move).
  struct PlatformMove {
    double turn_rad = 0.0;
    double drive_m = 0.0;
  };
  [[nodiscard]] double object_drive_m() const { return object_move_.drive_m; }
  [[nodiscard]] double object_turn_rad() const { return object_move_.turn_rad; }
  /// With move_platform or grasp_about_axis: the PlacementMismatch of the object's part of the
  /// motion as placed, from where the platform goes for it (-1 otherwise).
  [[nodiscard]] double placement_mismatch_m() const { return placement_mismatch_m_; }
  /// How far tool points a_i (taught) and b_i (now), each relative to the arm's first joint in
  /// its platform frame, are from the same path: the largest |b_i - Rz(a) a_i| with the turn a
  /// about the joint's axis that fits best in the least-squares sense. 0 for the same path turned.
  [[nodiscard]] static double PlacementMismatch(const std::vector<Eigen::Vector3d>& taught_J,
                                                const std::vector<Eigen::Vector3d>& now_J);
  /// The platform's pose after `move` from p_W.
  [[nodiscard]] static Pose2 MovedPose(const Pose2& p_W, const PlatformMove& move);

  /// X_WP of an odometry pose (the platform on the floor).
  static Transform PlatformPose(const Pose2& p_W);

 private:
  [[nodiscard]] ReplayArm StepTowards(const ReplayArm& from, const ReplayArm& to) const;
  void Fail(ReplayFailure why, double t_s);
  /// The IK toward X_WT from q_from, each joint at most max_step_rad.
  [[nodiscard]] control::DlsIk::Result Solve(const Transform& X_WT, const Pose2& p_W,
                                             const ReplayArm& q_from, double max_step_rad) const;

  ReplayParams params_;
  TaughtMotion motion_;
  control::SerialChain chain_;
  perception::PointCloud model_O_;
  perception::Localiser localiser_;
  ReplayPhase phase_ = ReplayPhase::kIdle;
  ReplayFailure failure_ = ReplayFailure::kNone;
  ReplayArm q_start_ = ReplayArm::Zero();
  ReplayArm q_scan_ = ReplayArm::Zero();
  ReplayArm goal_ = ReplayArm::Zero();
  bool scan_requested_ = false;
  std::optional<perception::Localisation> localisation_;
  Transform X_WO_;
  Transform X_WO_motion_;
  double grasp_turn_rad_ = 0.0;
  int grasp_obstacle_points_ = 0;
  double follow_start_s_ = -1.0;
  double done_s_ = -1.0;
  double follow_t_s_ = 0.0;
  double last_opening_m_ = -1.0;
  double max_tracking_error_m_ = 0.0;
  double wait_s_ = 0.0;
  double waited_s_ = 0.0;
  // The platform: where it stood at the start, the move for the object's frames.
  Pose2 p_start_W_;
  bool p_start_known_ = false;
  PlatformMove object_move_;
  double placement_mismatch_m_ = -1.0;
  // OnScan's parts: where the platform goes for the object's part of the motion, and where that
  // part is placed (grasp_about_axis).
  struct ScanGeometry;
  [[nodiscard]] ScanGeometry Geometry(const Pose2& p_W) const;
  [[nodiscard]] static Eigen::Vector3d ObjectAfter(const ScanGeometry& g, const PlatformMove& move);
  [[nodiscard]] static double YawArmAfter(const ScanGeometry& g, const PlatformMove& move);
  [[nodiscard]] static double Mismatch(const ScanGeometry& g, const PlatformMove& move,
                                       const Transform& X_WO_m);
  /// The drive for a turn, within the bounds; *bounded: the bounds (or a sideways offset beyond
  /// the taught distance) keep the object from its taught distance.
  [[nodiscard]] PlatformMove MoveForTurn(const ScanGeometry& g, double turn_rad,
                                         bool* bounded) const;
  [[nodiscard]] PlatformMove ChooseMove(const ScanGeometry& g) const;
  void PlaceGrasp(const ScanGeometry& g, const perception::PointCloud& cloud_W);
  [[nodiscard]] PlatformMove MoveFor(double t_s) const;  ///< for the frame at t_s
  /// The heading (from the start's) the platform drives along now: a turn is made where the
  /// platform stood, so a move to another heading drives back there first.
  double leg_turn_rad_ = 0.0;
  struct PlatformCommand {
    double v_lin_mps = 0.0;
    double v_rot_radps = 0.0;
    bool there = false;
  };
  /// The platform's command toward `target` (kDriving; it updates leg_turn_rad_).
  [[nodiscard]] PlatformCommand DriveTowards(const Pose2& p_W, const PlatformMove& target);
  /// The platform's displacement along the leg's heading from where it stood.
  [[nodiscard]] double AlongLeg(const Pose2& p_W) const;
};

}  // namespace clever::skills
