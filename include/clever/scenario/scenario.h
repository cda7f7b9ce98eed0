#pragma once
/// A scenario: everything one run needs, as plain structs with defaults. The YAML keys, units,
/// defaults and bounds are the visit lists in scenario_fields.h; `clever schema` prints them and
/// scenarios/README.md is generated from them.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "clever/control/admittance.h"
#include "clever/control/force_guidance.h"
#include "clever/control/intention.h"
#include "clever/control/platform_controller.h"
#include "clever/control/virtual_preferred_point.h"
#include "clever/operator/object_hand.h"
#include "clever/operator/recorded_timeline.h"
#include "clever/operator/tremor.h"
#include "clever/safety/fault_injector.h"
#include "clever/safety/safety_envelope.h"
#include "clever/safety/safety_monitor.h"
#include "clever/sensors/arm_bridge.h"
#include "clever/sensors/ft_sensor_model.h"
#include "clever/sensors/platform_velocity_limiter.h"
#include "clever/sensors/wheel_odometry.h"

namespace clever::scenario {

enum class ControlMode {
  kHold,      ///< the arm holds its posture; the platform follows `platform_script`
  kGuidance,  ///< force-guided motion (equations 1-3) with compensation and the platform controller
  kShunting,  ///< guidance plus intention detection and the virtual preferred point (equations
              ///< 15-16)
};

enum class GuidanceLaw { kPaper, kAdmittance };

/// What the controllers take of the F/T sensor, which is read at every physics tick (1 kHz).
enum class FtInput {
  kSample,      ///< the user wrench of the control instant's reading alone (one sample a period)
  kPeriodMean,  ///< the user wrench of every reading, compensated with its own arm pose, averaged
                ///< over the control period: what a 4 Hz loop on a 1 kHz sensor would filter
                ///< (noise / sqrt(samples), half a period of delay)
};
enum class OperatorFrame { kWorld, kPlatform, kTool };
enum class OperatorShape { kConstant, kRamp, kSine, kZigzag, kLead, kSideways, kRecorded };
enum class SidewaysStrategy { kClassic, kShunting };

/// A free body placed elsewhere than the keyframe has it: on the same support (its height and
/// tilt kept), moved in x and y and turned about the vertical.
struct ObjectPlacement {
  std::string body;      ///< MJCF body with a free joint
  double x_m = 0.0;      ///< its origin's x in W
  double y_m = 0.0;      ///< ... and y
  double yaw_deg = 0.0;  ///< its heading in W (the keyframe's tilt kept)
};

struct InitialState {
  double base_x_m = 0.0;
  double base_y_m = 0.0;
  double base_yaw_rad = 0.0;
  std::vector<double> arm_q_rad;  ///< empty: the model's `home` keyframe
  double gripper_opening_m = 0.03;
  std::vector<ObjectPlacement> objects;  ///< free bodies moved from the keyframe's poses
};

/// The arm's position-mode interface: the bridge's own Params (its joint limits and tick period
/// are filled in by the runner from the model and the timestep; the visit list reads the rest).
struct ArmBridgeSettings {
  sensors::ArmBridge::Params bridge;
  /// The servos feed forward the weight of the payload model beyond the arm's own bodies (load
  /// data, as industrial arms are given).
  bool load_feed_forward = true;
};

/// Open-loop platform command over a time window (used when no controller drives the platform).
struct PlatformCommandSegment {
  double start_s = 0.0;
  double duration_s = 1.0;
  double v_lin_mps = 0.0;
  double v_rot_radps = 0.0;
};

/// A sinusoidal goal offset on one arm joint, for exercising the arm.
struct ArmMotionSegment {
  double start_s = 0.0;
  double duration_s = 1.0;
  int joint = 1;  ///< 1..7
  double amplitude_rad = 0.1;
  double period_s = 4.0;
};

/// A scripted arm posture (mode hold): joint goal offsets from the initial posture, reached from
/// the previous pose's offsets with a smooth (cosine) blend over [start_s, start_s + duration_s]
/// and held afterwards.
struct ArmPoseStep {
  double start_s = 0.0;
  double duration_s = 1.0;
  std::vector<double> offset_rad;  ///< 7 joint offsets
};

/// The object whose grasp the run reports (object_* metrics).
struct GraspSettings {
  std::string object_body;  ///< MJCF body; empty: no grasp metrics
};

/// The worker's hand of a hand-over: its own Params (operator/object_hand.h), read at the level of
/// `enabled`; the object's mass and the tick period are filled in by the runner.
struct HandoverWorkerSettings {
  bool enabled = false;  ///< false: nobody takes the object (or a scripted `operator` on the TCP)
  op::ObjectHand::Params hand;
};

/// The safe hand-over (skills/handover.h) as a skill of the run.
struct HandoverSettings {
  bool enabled = false;
  std::string object_body;  ///< the object in the gripper (the worker's hand acts on it)
  double start_s = 1.0;     ///< the skill starts at the first control tick at or after this
  /// The hand-over and retract poses: 7 joint offsets from the posture at the start each; empty:
  /// that posture.
  std::vector<double> pose_offset_rad;
  std::vector<double> retract_offset_rad;
  double joint_speed_radps = 0.2;     ///< of the skill's joint-space moves
  double reach_tolerance_rad = 0.01;  ///< a pose counts as reached within this
  double confirmation_s = 0.5;
  double approach_timeout_s = 30.0;
  double support_timeout_s = 60.0;
  double walk_away_s = 2.0;
  double max_horizontal_force_N = 30.0;
  double max_moment_Nm = 6.0;
  double max_support_rate_N_per_s = 15.0;  ///< settled support before the release (handover.h)
  /// After the release: the object more than this below its height at the release (and below the
  /// worker's hand) is a drop; while held, moving more than slip_m in the gripper is a slip.
  double drop_fall_m = 0.03;
  double slip_m = 0.01;
  HandoverWorkerSettings worker;
};

/// kRecalibrate: a mass-only payload re-calibration (the paper's on-line recalibration after a
/// grasp), keeping the sensor bias of the current payload model; it starts at the next control
/// tick.
enum class EventAction { kCloseGripper, kOpenGripper, kSetGripper, kStop, kRecalibrate };

struct Event {
  double at_s = 0.0;
  EventAction action = EventAction::kCloseGripper;
  double value = 0.0;  ///< opening per finger for set_gripper, m
};

/// One operator segment (the scripted worker's hand); fields beyond the common ones apply to its
/// shape.
struct OperatorSegment {
  double start_s = 0.0;
  double duration_s = 1.0;
  OperatorFrame frame = OperatorFrame::kWorld;
  OperatorShape shape = OperatorShape::kConstant;
  // constant / ramp (ramp goes from force_N/torque_Nm to to_force_N/to_torque_Nm)
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_torque_Nm = Eigen::Vector3d::Zero();
  // sine: force_N/torque_Nm are the offset
  Eigen::Vector3d amplitude_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d amplitude_torque_Nm = Eigen::Vector3d::Zero();
  double frequency_hz = 0.5;
  double phase_rad = 0.0;
  // zigzag: symbols as flat lists [fx, fy, fz, tx, ty, tz] each
  std::vector<std::vector<double>> symbols;
  double symbol_duration_s = 1.0;
  double rise_s = 0.2;
  double pause_s = 0.2;
  int repeats = 1;
  // lead: waypoints as [x, y, z, yaw] in W
  std::vector<std::vector<double>> waypoints;
  double stiffness_N_per_m = 200.0;
  double damping_Ns_per_m = 50.0;
  double rot_stiffness_Nm_per_rad = 10.0;
  double rot_damping_Nms_per_rad = 2.0;
  double force_limit_N = 60.0;
  double torque_limit_Nm = 8.0;
  double reaction_delay_s = 0.2;
  double position_tolerance_m = 0.02;
  double yaw_tolerance_rad = 0.05;
  // sideways (a worker displacing the platform sideways, section 4.7); the hand uses the lead keys
  // above
  SidewaysStrategy strategy = SidewaysStrategy::kShunting;
  double lateral_goal_m = 0.8;
  double tolerance_m = 0.05;
  double heading_tolerance_rad = 0.1;
  double forward_tolerance_m = 0.1;
  double stroke_m = 0.5;
  double diagonal_rad = 0.6;
  double steer_rad = 0.0;
  double turn_rad = 0.5;
  double symbol_force_N = 30.0;
  double symbol_torque_Nm = 4.0;
  double phase_timeout_s = 20.0;
  double stop_after_done_s =
      -1.0;  ///< the run ends this long after the worker is done (< 0: never)
  // recorded: an operator timeline file (operator/recorded_timeline.h), e.g. from `clever view`
  std::string file;
  std::string file_path;          ///< `file` resolved against the scenario's directory (loader)
  op::RecordedTimeline recorded;  ///< its rows, read by the loader
};

struct OperatorSettings {
  op::Tremor::Params tremor;  ///< its visit list reads force_std_N, torque_std_Nm, bandwidth_hz
  std::vector<OperatorSegment> segments;
};

/// Force-guided motion: the laws' own Params. What the scenario sets elsewhere is filled in by the
/// runner: f_c_hz from `control.f_c_hz`, the axes from `planar`, and for the admittance law its
/// speed limits from the paper law's v_max_mps and omega_max_radps (one set of TCP limits).
struct GuidanceSettings {
  GuidanceLaw law = GuidanceLaw::kPaper;
  bool planar = false;  ///< the arm restricted to the platform's x-y plane (section 4.7)
  control::ForceGuidance::Params paper;    ///< equations 1-3; read at the level of `law`
  control::Admittance::Params admittance;  ///< law: admittance; read from `admittance:`
};

/// The platform controller (equations 10-14): its own Params, read at the same level as `enabled`.
struct PlatformControlSettings {
  PlatformControlSettings() { law.r_pref_P = Eigen::Vector2d(0.8, 0.0); }  // the home TCP, about
  bool enabled = true;  ///< false: platform braked (guidance of the arm alone)
  control::PlatformController::Params law;
};

/// Intention detection and the virtual preferred point: their own Params, both read at the level of
/// `shunting:`. The preferred point's F_max_N is the guidance law's (filled in by the runner).
struct ShuntingSettings {
  control::Intention::Params intention;
  control::VirtualPreferredPoint::Params preferred_point;
};

/// Compensation of platform motion (equations 4-8). The tool goal is kept in W and re-expressed in
/// P from odometry at every control tick, which is equations 6-8 over the last period
/// (PlatformCompensation's tests check the equality); the choice is whether the arm's goal also
/// anticipates the platform's motion until the arm gets there.
enum class Compensation {
  kLastPeriod,  ///< as the paper writes it: the motion of the last period only; the arm lags the
                ///< platform by one period of its motion
  kPredictive,  ///< also the motion of the coming period, predicted from the platform command just
                ///< given (unicycle arc)
};

struct ControlSettings {
  double f_c_hz = 4.0;
  ControlMode mode = ControlMode::kHold;
  FtInput ft_input = FtInput::kPeriodMean;
  Compensation compensation = Compensation::kPredictive;
  /// The payload model's inertial wrench taken off every reading (calibration/inertial_load.h),
  /// from the sensor frame's motion by odometry and the joint encoders.
  bool inertial_compensation = true;
  double motion_half_span_s = 0.005;  ///< the central differences of that motion, +- this
  GuidanceSettings guidance;
  PlatformControlSettings platform;
  ShuntingSettings shunting;
};

/// The sensor models' own Params; what the model gives (wheel radius, track, sample rates) is
/// filled in by the runner, the visit lists read the rest.
struct SensorSettings {
  sensors::FtSensorModel::Params ft;
  sensors::WheelOdometry::Params odometry;
};

struct LoggingSettings {
  double rate_hz = 0.0;    ///< 0: one row per control tick
  bool state_file = true;  ///< record the full state for `clever render`
  double state_rate_hz = 30.0;
};

/// Rendering quality presets (render/quality_preset.h says what each turns on).
enum class RenderQuality { kDraft, kHigh, kBest };

/// Defaults for `clever run --video/--frames` and `clever render`; the command line overrides them.
struct RenderSettings {
  std::string camera = "follow";  ///< a camera of the model, follow or top
  int width = 640;
  int height = 480;
  double fps = 30.0;
  RenderQuality quality = RenderQuality::kDraft;
  bool wrench_arrows = true;  ///< operator and estimated user wrench at the TCP
  bool preferred_point = true;
  bool trails = true;      ///< platform reference point and TCP on the floor
  bool text_panel = true;  ///< time, mode, kappa, velocities
  /// The run's head scans, drawn as they were measured (off by default; --overlay scan).
  bool scan_points = false;
  /// The replay's object model at the ICP pose (off by default; --overlay model).
  bool localised_model = false;
};

/// What `clever run` makes besides the trajectory and summary (the command line overrides it:
/// --plot/--no-plot, --video FILE/--no-video). Sweeps and `clever check` make neither.
struct OutputSettings {
  bool plot = false;   ///< tools/plot RUN_DIR: x-y paths, wrenches, kappa and velocities (PNG, SVG)
  bool video = false;  ///< RUN_DIR/video.mp4 with the render: settings
};

/// Where the payload model (sensor bias, gripper + payload mass and centre of gravity) that the
/// user wrench is compensated with comes from.
enum class CalibrationSource {
  kIdeal,  ///< the MJCF's mass properties distal of the sensor and the configured sensor bias
  kSkill,  ///< the calibration skill, run at the start before the controllers take over
  kNone,   ///< no compensation (zero bias, zero mass)
};

/// The payload calibration (skills/calibration_skill.h) and the on-line estimator
/// (calibration/online_payload_estimator.h).
struct CalibrationSettings {
  CalibrationSource source = CalibrationSource::kIdeal;
  double settle_s = 0.4;    ///< wait at each pose after it is reached
  double average_s = 0.35;  ///< averaging window per pose
  /// Full-calibration poses as 7 joint offsets from the start posture each; empty: the default set.
  std::vector<std::vector<double>> pose_offsets_rad;
  /// Mass-only (recalibrate) poses, offsets from the posture at the event; empty: the default set.
  std::vector<std::vector<double>> mass_only_pose_offsets_rad;
  /// The mass-only job ends at the arm's goal at the event plus these 7 joint offsets (e.g. a lift
  /// after a grasp), its poses are offsets from there; empty: it ends where the arm was.
  std::vector<double> recalibrate_home_offset_rad;
  bool online = false;  ///< the recursive estimator refines the payload while nobody touches it
  /// For the truth metrics only: a body whose mass is added to the gripper subtree's while it is
  /// carried (its pose relative to S unchanged over a calibration).
  std::string payload_body;
};

/// A 3D scan by the head inside a run (sim/head_sweep.h): the arm first moves out of the
/// scanner's view, the tilt servo sweeps while the laser takes lines, the platform stands.
struct HeadScanSettings {
  double tilt_start_deg = 28.0;  ///< tilt of the first line (+ down)
  double tilt_end_deg = 45.0;    ///< ... of the last
  double tilt_step_deg = 0.1;    ///< between lines
  double resolution_deg = 0.25;  ///< of the laser's fan
  double field_of_view_deg = 100.0;
  /// The arm's posture while scanning: 7 joint offsets from the posture at the skill's start.
  std::vector<double> arm_offset_rad;
  double joint_speed_radps = 0.4;  ///< of the moves to and from that posture
};

/// A point in a skill's timeline where the worker's activity changes (teach.phases).
struct PhaseMark {
  double at_s = 0.0;
  std::string phase;  ///< approach, grasp, lift, transfer, place, retract ...
};

/// A crude move of the paper's GUI (teach.gui_waypoints): the robot drives the arm through the 4 Hz
/// bridge to a goal (a TCP pose in W, or joint angles) while the force guidance is off; the
/// operator's lead does the fine moves between them. Exactly one of tool_W and q_rad is given.
struct GuiWaypoint {
  double at_s = 0.0;        ///< the move starts at the first control tick at or after this
  double duration_s = 3.0;  ///< goal reached after this (longer if a joint's speed limit needs it)
  /// [x_m, y_m, z_m, yaw_rad]: the TCP in W, its tilt kept from the move's start, its yaw
  /// (ToolYaw_rad) set; solved by IK at the move's start from the arm's posture then.
  std::vector<double> tool_W;
  std::vector<double> q_rad;  ///< or the goal as 7 joint angles
  std::string phase;          ///< the phase the move's waypoints are recorded in
  double tolerance_m = 0.01;  ///< reached: the TCP this close to the goal at the move's end
};

/// Teaching by compliant motion (paper section 5, skills/teaching.h): the robot scans the object,
/// cuts its model out of the scan, then records the tool's path while the operator leads it.
struct TeachSettings {
  bool enabled = false;
  double start_s = 0.5;              ///< the scan starts at the first control tick at or after this
  std::string object_frame = "cup";  ///< the name the taught motion gives the object's frame
  /// The crop box around the object in W: [xmin, ymin, zmin, xmax, ymax, zmax]; zmin on the table
  /// top puts the model's frame on the table under the object.
  std::vector<double> crop_m;
  HeadScanSettings scan;
  std::vector<PhaseMark> phases;  ///< recording runs from the first mark to `end_s`
  /// Phases whose waypoints are stored relative to the object; the others in W (the container).
  std::vector<std::string> object_phases = {"approach", "grasp", "lift"};
  double end_s = 0.0;  ///< recording stops here; 0: at the end of the run
  /// The object's MJCF body: the model frame's pose in it is kept beside the model (ground truth
  /// for the replay's localisation error, never used by the robot). Empty: none kept.
  std::string truth_body;
  /// The crude moves by GUI, in time order, each before the next starts; the guidance is off
  /// during each, and its waypoints are marked `source: gui` in taught.yaml.
  std::vector<GuiWaypoint> gui_waypoints;
};

/// Replay of a taught motion where the object stands now (skills/replay.h): scan, recognise and
/// localise the object by ICP, transform the motion, perform it through the 4 Hz bridge.
struct ReplaySettings {
  bool enabled = false;
  double start_s = 0.5;
  std::string taught_file;  ///< relative to the scenario file
  std::string model_file;   ///< the object model (PLY or PCD, frame O), relative to the scenario
  /// Where the robot expects the model frame in W: [x, y, z, yaw_deg] ...
  std::vector<double> guess;
  /// ... or, with a body named here, a hint of where that object stands (as a world model or a
  /// worker pointing at it would give): its true model frame at the start (truth sidecar) moved by
  /// guess_offset [dx_m, dy_m, dyaw_deg]; `guess` gives the height (its z) only.
  std::string guess_body;
  std::vector<double> guess_offset;
  HeadScanSettings scan;
  double roi_half_size_m = 0.25;
  double search_radius_m = 0.15;  ///< ICP started at the objects within this of the guess
  int yaw_hypotheses = 12;        ///< ... each with this many headings (perception/localiser.h)
  bool visible_only = true;       ///< align the model's side that faces the scanner only
  bool keep_height = true;        ///< the model frame's height is the guess's (x, y, yaw fitted)
  double max_mse_m2 = 3e-5;       ///< recognition (perception/recognition.h)
  double max_surface_mse_m2 = 9e-6;
  double min_inlier_fraction = 0.5;
  /// The pose among the fits with the fewest model points in the scan's free space
  /// (perception/localiser.h), within this tolerance.
  bool free_space = false;
  double free_space_tolerance = 0.01;
  /// Not recognised where more than this fraction of the scan's points over the model at the pose
  /// found rise above its top: an object of its shape but taller (perception/above_model.h).
  bool above_model = false;
  double max_above_model_fraction = 0.05;
  /// The object's part of the motion turned about the object's axis to meet the arm as taught,
  /// its feature (a handle) kept within max_feature_turn_deg of its taught side or the opposite
  /// (skills/replay.h).
  bool grasp_about_axis = false;
  double max_feature_turn_deg = 30.0;
  /// ... and the open fingers this far clear of other scan points at the grasp (0: unchecked).
  double finger_clearance_m = 0.0;
  double joint_speed_radps = 0.4;  ///< of the move to the motion's first waypoint
  /// The platform drives along its heading to bring the object where it was taught relative to
  /// the arm (skills/replay.h), at most platform_speed_mps.
  bool move_platform = true;
  double platform_speed_mps = 0.15;
  /// The drive's bounds along the heading (skills/replay.h): what the station leaves the platform.
  double min_drive_m = -0.15;
  double max_drive_m = 0.5;
  /// ... and when they keep the object from its taught distance, the platform turns in place
  /// first, at most this far either way (skills/replay.h; 0: never), at most turn_speed_radps.
  double max_turn_deg = 0.0;
  double turn_speed_radps = 0.2;
  /// The motion's clock advances only when the IK came within this of the path (skills/replay.h),
  /// waiting at most max_wait_s at a time.
  double max_tracking_error_m = 0.002;
  double max_wait_s = 5.0;
  std::string truth_body;  ///< the object's body, for the localisation error (metrics only)
  /// The body the model's truth sidecar names, when the object replayed is another of the same make
  /// (a cup of the three other than the one modelled: its model frame sits in it as in that one).
  /// Empty: truth_body.
  std::string truth_sidecar_body;
  /// The container (metrics only): its body and its inside in its frame, [half x, half y, wall
  /// height] about its origin (on the container's floor, centred).
  std::string container_body;
  std::vector<double> container_inside_m;

  // Filled by the loader: the two files resolved against the scenario's directory.
  std::string taught_path;
  std::string model_path;
};

/// The plausibility monitor and the safety envelope (safety/, docs/robustness.md).
struct SafetySettings {
  safety::SafetyMonitor::Params monitor;
  safety::SafetyEnvelope::Params envelope;
};

struct StabilitySettings {
  double max_kinetic_energy_J = 2000.0;
  double max_penetration_m = 0.05;
};

enum class CompareOp { kLess, kLessEqual, kGreater, kGreaterEqual, kNear };

struct Expectation {
  std::string metric;
  CompareOp op = CompareOp::kGreater;
  double value = 0.0;
  double tolerance = 0.0;  ///< for near

  // Filled by the loader, not read from YAML, for messages about the expectation:
  int source_line = 0;          ///< 1-based line of its `metric` in the scenario file; 0: unknown
  std::string source_override;  ///< the `--set` argument that set its metric, if one did
};

struct Scenario {
  std::string name;  ///< default: the file name without .yaml
  std::string description;
  std::string model = "../models/scenes/factory_hall.xml";  ///< relative to the scenario file
  double timestep_s = 0.001;
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  InitialState initial;
  SensorSettings sensors;
  ArmBridgeSettings arm_bridge;
  sensors::PlatformVelocityLimiter::Params platform;  ///< the platform's own limits
  ControlSettings control;
  std::vector<PlatformCommandSegment> platform_script;
  std::vector<ArmMotionSegment> arm_script;
  std::vector<ArmPoseStep> arm_poses;
  std::vector<Event> events;
  GraspSettings grasp;
  HandoverSettings handover;
  TeachSettings teach;
  ReplaySettings replay;
  CalibrationSettings calibration;
  OperatorSettings operator_;
  LoggingSettings logging;
  RenderSettings render;
  OutputSettings output;
  std::vector<safety::Fault> faults;
  SafetySettings safety;
  StabilitySettings stability;
  std::vector<Expectation> expect;

  // Filled by the loader, not read from YAML:
  std::string source_file;  ///< the scenario file
  std::string model_path;   ///< `model` resolved against the scenario's directory
};

}  // namespace clever::scenario
