#pragma once
/// The payload calibration skill (PAPER_NOTES.md section 3): the arm carries the wrist through a
/// list of joint-space poses, waits for it to settle at each, averages the F/T readings, and solves
/// with the calibration library (full: bias, mass, centre of gravity; mass-only: the paper's
/// on-line re-calibration after grasping, keeping the sensor bias of the last full calibration).
/// Then it brings the arm back to its reference ("home") posture. MuJoCo-free: the runner hands it
/// ticks, the sensor orientation and the reading, and hands its goals to the 4 Hz arm bridge.
///
/// Scheduling, by integer physics ticks (tick k = the state at time k dt_s):
///   - Start(k, q_now, q_home) / StartMassOnly(k, q_now, q_home, bias) at a control tick k.
///   - Goal(k) at every control tick k while active(): the 7 joint goals for
///     ArmBridge::Command(goal, k, control_period_ticks()). Each goal moves every joint by at most
///     qd_max_radps / f_c_hz from the previous goal (straight line in joint space), so a bridge
///     with the same or a higher speed limit never clamps or refuses it. A pose counts as reached
///     at k + control_period_ticks() of the control tick whose goal equals it (the bridge's
///     interpolation ends there); then settle_s of waiting and average_s of averaging follow.
///   - Sample(k + 1, R_WS, reading_S) after every physics step k (the step that turned the state of
///     tick k into that of tick k + 1): only samples whose tick falls in the averaging window of
///     the current pose are used. R_WS is the sensor's orientation in W from the arm's kinematics
///     (on a level floor: platform yaw x forward kinematics of the measured joint angles), the
///     reading the F/T sensor model's output, in S (payload_model.h sign convention).
///   - At the first control tick after the last pose's window, Goal() solves; report().outcome is
///     then kSucceeded (estimate, residuals, condition numbers) or kRefused (the calibration
///     library's message: nothing in the tick path throws) while the arm is still returning home;
///     done() turns true once the arm's goal is home again and the bridge has reached it.
///   Abort(k) (e.g. the operator touched the gripper) stops averaging and returns home, outcome
///   kAborted.
///
/// Default poses (DefaultCalibrationPoseOffsets_rad(), offsets from the home posture of
/// models/README.md, measured by tests/sim/calibration_skill_sim_test.cc with the model's
/// kinematics): a ring of four wrist tilts of 1.2 rad (j6 +-1.2, j7 +-1.2) plus j7 -2.4; gravity
/// directions in S spread so that ConditionOfPoseSet gives force 1.22 and torque 1.54. With settle
/// 0.5 s, average 0.5 s and 1 rad/s the skill finishes, back at home, 15.25 s after Start.
/// The short mass-only set (j7 +1.2, j6 +1.2, j7 -1.2) takes 8.75 s.
///
/// On-line refinement (calibration/online_payload_estimator.h) needs no skill: after a successful
/// calibration, construct OnlinePayloadEstimator(params, report().result.estimate) and, every
/// physics tick after Step(), call
///     Update({R_WS, reading_S, w_WS, wdot_WS}, contact_possible)
/// with w_WS the angular velocity of S in W (CleverSim::TcpAngularVelocity_W(): S and the TCP are
/// on the same body), wdot_WS its finite difference over one tick, and contact_possible true while
/// the operator's script has a segment active (or the guidance is engaged); the estimator's own
/// residual gate rejects undeclared contact. After a grasp or release call ResetCovariance().
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "clever/calibration/calibration_poses.h"
#include "clever/calibration/payload_calibration.h"
#include "clever/calibration/payload_model.h"
#include "clever/core/types.h"

namespace clever::skills {

constexpr int kArmJoints = 7;
using ArmVector = Eigen::Matrix<double, kArmJoints, 1>;

/// Full: bias, mass and centre of gravity. Mass-only: mass and centre of gravity with the bias
/// kept.
enum class CalibrationMode { kFull, kMassOnly };

/// Offsets from home of the default full pose set (see the file comment): j6 +1.2; j7 +1.2; j6
/// -1.2; j7 -1.2; j7 -2.4 (rad, other joints 0).
std::vector<ArmVector> DefaultCalibrationPoseOffsets_rad();
/// Offsets of the default short mass-only set: j7 +1.2; j6 +1.2; j7 -1.2.
std::vector<ArmVector> DefaultMassOnlyPoseOffsets_rad();

struct CalibrationSkillParams {
  double dt_s = 0.001;     ///< physics tick period
  double f_c_hz = 4.0;     ///< control rate at which Goal() is called
  double settle_s = 0.5;   ///< wait after a pose is reached, before averaging
  double average_s = 0.5;  ///< averaging window per pose
  /// Per-joint speed of the goals; keep it at or below the arm bridge's qd_max_radps.
  double qd_max_radps = 1.0;
  /// Poses as offsets from the home posture given to Start(): 3 to 8 (full), 2 to 8 (mass-only).
  std::vector<ArmVector> pose_offsets_rad = DefaultCalibrationPoseOffsets_rad();
  std::vector<ArmVector> mass_only_pose_offsets_rad = DefaultMassOnlyPoseOffsets_rad();
  /// Joint limits (CleverSim::geometry()); every pose must stay limit_margin_rad inside them.
  ArmVector q_min_rad = ArmVector::Constant(-kPi);
  ArmVector q_max_rad = ArmVector::Constant(kPi);
  double limit_margin_rad = 0.1;
  calibration::PayloadCalibrationParams solver;

  /// Throws InputError naming the field and the bound.
  void Validate() const;
  std::int64_t control_period_ticks() const;  ///< round(1 / (f_c_hz dt_s))
  std::int64_t settle_ticks() const;          ///< round(settle_s / dt_s)
  std::int64_t average_ticks() const;         ///< round(average_s / dt_s)
};

enum class CalibrationPhase { kIdle, kMoving, kSettling, kAveraging, kReturning, kDone };
enum class CalibrationOutcome { kNone, kSucceeded, kRefused, kAborted };

const char* ToString(CalibrationPhase phase);      ///< "idle", "moving", ...
const char* ToString(CalibrationOutcome outcome);  ///< "none", "succeeded", "refused", "aborted"
const char* ToString(CalibrationMode mode);        ///< "full", "mass-only"

struct CalibrationReport {
  CalibrationOutcome outcome = CalibrationOutcome::kNone;
  CalibrationMode mode = CalibrationMode::kFull;
  std::string message;  ///< why it was refused or aborted; empty on success
  /// Estimate, residuals and condition numbers; valid when outcome == kSucceeded.
  calibration::PayloadCalibrationResult result;
  /// ConditionOfPoseSet of the averaged orientations (also when the solver refused them).
  calibration::PoseSetCondition pose_condition;
  std::vector<calibration::CalibrationSample> samples;  ///< one averaged sample per pose
  std::vector<long> samples_per_pose;                   ///< raw samples averaged into each
  std::int64_t start_tick = -1;
  std::int64_t solve_tick = -1;  ///< control tick at which it solved (or was aborted)
  std::int64_t done_tick = -1;   ///< tick at which the arm was back home
};

/// Whether Start() took the job; when not, `message` says why (nothing else changes).
struct StartResult {
  bool started = false;
  std::string message;
};

class CalibrationSkill {
 public:
  /// Throws InputError on bad params.
  explicit CalibrationSkill(CalibrationSkillParams params);

  /// Full calibration from the arm at `q_now_rad` through home + pose_offsets_rad, back to
  /// `q_home_rad`. Refused (no exception) while active or when a pose leaves the joint limits.
  StartResult Start(std::int64_t tick, const ArmVector& q_now_rad, const ArmVector& q_home_rad);
  /// Mass-only re-calibration through home + mass_only_pose_offsets_rad, keeping `bias`.
  StartResult StartMassOnly(std::int64_t tick, const ArmVector& q_now_rad,
                            const ArmVector& q_home_rad, const calibration::SensorBias& bias);

  /// The arm goal for the control tick `tick` (see the file comment). When not active: the last
  /// goal (q_now of Start, or home when done). Never throws.
  ArmVector Goal(std::int64_t tick);
  /// One reading; used only inside the current pose's averaging window. Never throws.
  void Sample(std::int64_t tick, const Eigen::Matrix3d& R_WS, const Wrench& reading_S);
  /// Stops the calibration (outcome kAborted) and returns the arm home. No effect when not active.
  void Abort(std::int64_t tick, const std::string& why);

  /// Between Start and done (the arm is under the skill's command).
  bool active() const {
    return phase_ != CalibrationPhase::kIdle && phase_ != CalibrationPhase::kDone;
  }
  bool done() const { return phase_ == CalibrationPhase::kDone; }
  CalibrationPhase phase() const { return phase_; }
  int pose_index() const { return pose_; }  ///< current pose, 0-based
  int pose_count() const { return static_cast<int>(poses_.size()); }
  /// The absolute poses of the current job (home + offsets).
  const std::vector<ArmVector>& poses_rad() const { return poses_; }
  const CalibrationReport& report() const { return report_; }
  const CalibrationSkillParams& params() const { return params_; }

 private:
  StartResult Begin(std::int64_t tick, CalibrationMode mode, const ArmVector& q_now,
                    const ArmVector& q_home, const std::vector<ArmVector>& offsets);
  /// Moves goal_ one step towards target_; when it arrives, the arrival tick is set.
  void StepTowardsTarget(std::int64_t tick);
  void BeginPose(int index, std::int64_t tick);
  void FinishPose();
  void Solve(std::int64_t tick);

  CalibrationSkillParams params_;
  std::int64_t period_ticks_ = 1, settle_ticks_ = 0, average_ticks_ = 1;
  double max_step_rad_ = 0.0;

  CalibrationPhase phase_ = CalibrationPhase::kIdle;
  calibration::SensorBias bias_;
  std::vector<ArmVector> poses_;
  ArmVector home_ = ArmVector::Zero();
  ArmVector goal_ = ArmVector::Zero();
  ArmVector target_ = ArmVector::Zero();
  bool target_reached_ = false;
  std::int64_t reached_tick_ = 0;
  std::int64_t window_begin_ = 0, window_end_ = 0;
  int pose_ = 0;
  // Accumulators of the current pose's window.
  Eigen::Matrix3d sum_R_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum_f_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_t_ = Eigen::Vector3d::Zero();
  long count_ = 0;
  CalibrationReport report_;
};

}  // namespace clever::skills
