#pragma once
/// The visit lists of the scenario structs: key, unit, documentation and bounds of every YAML key.
/// This is the one place that says what a scenario file may contain.
#include "clever/scenario/field_visit.h"
#include "clever/scenario/scenario.h"

namespace clever::scenario {

template <>
struct EnumNames<ControlMode> {
  static const std::vector<std::pair<ControlMode, const char*>>& Get() {
    static const std::vector<std::pair<ControlMode, const char*>> names = {
        {ControlMode::kHold, "hold"},
        {ControlMode::kGuidance, "guidance"},
        {ControlMode::kShunting, "shunting"}};
    return names;
  }
};
template <>
struct EnumNames<GuidanceLaw> {
  static const std::vector<std::pair<GuidanceLaw, const char*>>& Get() {
    static const std::vector<std::pair<GuidanceLaw, const char*>> names = {
        {GuidanceLaw::kPaper, "paper"}, {GuidanceLaw::kAdmittance, "admittance"}};
    return names;
  }
};
template <>
struct EnumNames<EventAction> {
  static const std::vector<std::pair<EventAction, const char*>>& Get() {
    static const std::vector<std::pair<EventAction, const char*>> names = {
        {EventAction::kCloseGripper, "close_gripper"},
        {EventAction::kOpenGripper, "open_gripper"},
        {EventAction::kSetGripper, "set_gripper"},
        {EventAction::kStop, "stop"},
        {EventAction::kRecalibrate, "recalibrate"}};
    return names;
  }
};
template <>
struct EnumNames<FtInput> {
  static const std::vector<std::pair<FtInput, const char*>>& Get() {
    static const std::vector<std::pair<FtInput, const char*>> names = {
        {FtInput::kSample, "sample"}, {FtInput::kPeriodMean, "period_mean"}};
    return names;
  }
};

template <>
struct EnumNames<Compensation> {
  static const std::vector<std::pair<Compensation, const char*>>& Get() {
    static const std::vector<std::pair<Compensation, const char*>> names = {
        {Compensation::kLastPeriod, "last_period"}, {Compensation::kPredictive, "predictive"}};
    return names;
  }
};

template <>
struct EnumNames<CalibrationSource> {
  static const std::vector<std::pair<CalibrationSource, const char*>>& Get() {
    static const std::vector<std::pair<CalibrationSource, const char*>> names = {
        {CalibrationSource::kIdeal, "ideal"},
        {CalibrationSource::kSkill, "skill"},
        {CalibrationSource::kNone, "none"}};
    return names;
  }
};
template <>
struct EnumNames<RenderQuality> {
  static const std::vector<std::pair<RenderQuality, const char*>>& Get() {
    static const std::vector<std::pair<RenderQuality, const char*>> names = {
        {RenderQuality::kDraft, "draft"},
        {RenderQuality::kHigh, "high"},
        {RenderQuality::kBest, "best"}};
    return names;
  }
};
template <>
struct EnumNames<sensors::ArmBridge::LimitPolicy> {
  using P = sensors::ArmBridge::LimitPolicy;
  static const std::vector<std::pair<P, const char*>>& Get() {
    static const std::vector<std::pair<P, const char*>> names = {{P::kClamp, "clamp"},
                                                                 {P::kRefuse, "refuse"}};
    return names;
  }
};
template <>
struct EnumNames<OperatorFrame> {
  static const std::vector<std::pair<OperatorFrame, const char*>>& Get() {
    static const std::vector<std::pair<OperatorFrame, const char*>> names = {
        {OperatorFrame::kWorld, "world"},
        {OperatorFrame::kPlatform, "platform"},
        {OperatorFrame::kTool, "tool"}};
    return names;
  }
};
template <>
struct EnumNames<OperatorShape> {
  static const std::vector<std::pair<OperatorShape, const char*>>& Get() {
    static const std::vector<std::pair<OperatorShape, const char*>> names = {
        {OperatorShape::kConstant, "constant"}, {OperatorShape::kRamp, "ramp"},
        {OperatorShape::kSine, "sine"},         {OperatorShape::kZigzag, "zigzag"},
        {OperatorShape::kLead, "lead"},         {OperatorShape::kSideways, "sideways"},
        {OperatorShape::kRecorded, "recorded"}};
    return names;
  }
};
template <>
struct EnumNames<SidewaysStrategy> {
  static const std::vector<std::pair<SidewaysStrategy, const char*>>& Get() {
    static const std::vector<std::pair<SidewaysStrategy, const char*>> names = {
        {SidewaysStrategy::kClassic, "classic"}, {SidewaysStrategy::kShunting, "shunting"}};
    return names;
  }
};
template <>
struct EnumNames<safety::FaultKind> {
  using K = safety::FaultKind;
  static const std::vector<std::pair<K, const char*>>& Get() {
    static const std::vector<std::pair<K, const char*>> names = {
        {K::kFtDrift, "ft_drift"},           {K::kFtNoiseBurst, "ft_noise_burst"},
        {K::kFtOverload, "ft_overload"},     {K::kFtStale, "ft_stale"},
        {K::kOdometrySlip, "odometry_slip"}, {K::kBridgeLate, "bridge_late"},
        {K::kBridgeMissed, "bridge_missed"}, {K::kJointStuck, "joint_stuck"},
        {K::kGripperSlip, "gripper_slip"}};
    return names;
  }
};
template <>
struct EnumNames<CompareOp> {
  static const std::vector<std::pair<CompareOp, const char*>>& Get() {
    static const std::vector<std::pair<CompareOp, const char*>> names = {
        {CompareOp::kLess, "lt"},
        {CompareOp::kLessEqual, "le"},
        {CompareOp::kGreater, "gt"},
        {CompareOp::kGreaterEqual, "ge"},
        {CompareOp::kNear, "near"}};
    return names;
  }
};

template <class V>
void VisitFields(V& v, ObjectPlacement& s) {
  v.Field("body", s.body, "", "MJCF body with a free joint");
  v.Field("x_m", s.x_m, "m", "its origin's x in W", Range(-100, 100));
  v.Field("y_m", s.y_m, "m", "its origin's y in W", Range(-100, 100));
  v.Field("yaw_deg", s.yaw_deg, "deg", "its heading in W (the keyframe's tilt and height kept)",
          Range(-360, 360));
}

template <class V>
void VisitFields(V& v, InitialState& s) {
  v.Field("base_x_m", s.base_x_m, "m", "platform reference point x in W");
  v.Field("base_y_m", s.base_y_m, "m", "platform reference point y in W");
  v.Field("base_yaw_rad", s.base_yaw_rad, "rad", "platform heading in W", Range(-10, 10));
  v.Field("arm_q_rad", s.arm_q_rad, "rad", "7 arm joint angles; empty: the model's home keyframe",
          Range(-7, 7));
  v.Field("gripper_opening_m", s.gripper_opening_m, "m", "opening per finger at the start",
          Range(0, 0.1));
  v.Field("objects", s.objects, "", "free bodies placed elsewhere than the keyframe has them");
}

template <class V>
void VisitFields(V& v, sensors::FtSensorModel::Params& s) {
  v.Field("bias_force_N", s.bias_force_N, "N", "sensor force bias, in S", Range(-1000, 1000));
  v.Field("bias_torque_Nm", s.bias_torque_Nm, "N m", "sensor torque bias, in S", Range(-100, 100));
  v.Field("noise_force_N", s.noise_force_N, "N", "Gaussian noise std per force axis",
          Range(0, 100));
  v.Field("noise_torque_Nm", s.noise_torque_Nm, "N m", "Gaussian noise std per torque axis",
          Range(0, 10));
  v.Field("range_force_N", s.range_force_N, "N", "saturation per force axis", Positive());
  v.Field("range_torque_Nm", s.range_torque_Nm, "N m", "saturation per torque axis", Positive());
  v.Field("lowpass_cutoff_hz", s.lowpass_cutoff_hz, "Hz", "Butterworth low-pass cut-off; 0 = off",
          Range(0, 400));
  v.Field("lowpass_order", s.lowpass_order, "", "Butterworth order", Range(1, 2));
}

template <class V>
void VisitFields(V& v, sensors::WheelOdometry::Params& s) {
  // wheel_radius_m, track_m and update_period_s come from the model and the timestep.
  v.Field("left_scale", s.left_scale, "", "true/nominal left wheel radius (slip, wear)",
          Range(0.5, 1.5));
  v.Field("right_scale", s.right_scale, "", "true/nominal right wheel radius", Range(0.5, 1.5));
  v.Field("encoder_resolution_rad", s.encoder_resolution_rad, "rad", "encoder quantum; 0 = ideal",
          Range(0, 0.1));
}

template <class V>
void VisitFields(V& v, SensorSettings& s) {
  v.Field("ft", s.ft, "", "wrist force/torque sensor model");
  v.Field("odometry", s.odometry, "", "wheel odometry model");
}

template <class V>
void VisitFields(V& v, sensors::ArmBridge::Params& s) {
  // q_min_rad, q_max_rad come from the model, tick_period_s is the timestep.
  v.Field("qd_max_radps", s.qd_max_radps, "rad/s", "joint velocity limit", Range(0.01, 10));
  v.Field("limit_margin_rad", s.limit_margin_rad, "rad",
          "goals are kept this far inside joint limits", Range(0, 0.5));
  v.Field("limit_policy", s.policy, "", "clamp or refuse a goal beyond the limits");
}

template <class V>
void VisitFields(V& v, ArmBridgeSettings& s) {
  VisitFields(v, s.bridge);  // the bridge's Params, at this level
  v.Field("load_feed_forward", s.load_feed_forward, "",
          "the servos feed forward the weight of the payload model beyond the arm's own bodies");
}

template <class V>
void VisitFields(V& v, sensors::PlatformVelocityLimiter::Params& s) {
  // tick_period_s is the control period.
  v.Field("v_lin_max_mps", s.v_lin_max_mps, "m/s", "platform speed limit", Range(0.01, 3));
  v.Field("v_rot_max_radps", s.v_rot_max_radps, "rad/s", "platform turn rate limit",
          Range(0.01, 5));
  v.Field("a_lin_max_mps2", s.a_lin_max_mps2, "m/s^2", "platform acceleration limit",
          Range(0.01, 10));
  v.Field("a_rot_max_radps2", s.a_rot_max_radps2, "rad/s^2", "platform angular acceleration limit",
          Range(0.01, 20));
  v.Renamed("max_v_lin_mps", "v_lin_max_mps");
  v.Renamed("max_v_rot_radps", "v_rot_max_radps");
  v.Renamed("max_a_lin_mps2", "a_lin_max_mps2");
  v.Renamed("max_a_rot_radps2", "a_rot_max_radps2");
}

template <class V>
void VisitFields(V& v, PlatformCommandSegment& s) {
  v.Field("start_s", s.start_s, "s", "start time", NonNegative());
  v.Field("duration_s", s.duration_s, "s", "duration", Positive());
  v.Field("v_lin_mps", s.v_lin_mps, "m/s", "forward speed command", Range(-3, 3));
  v.Field("v_rot_radps", s.v_rot_radps, "rad/s", "turn rate command", Range(-5, 5));
}

template <class V>
void VisitFields(V& v, ArmMotionSegment& s) {
  v.Field("start_s", s.start_s, "s", "start time", NonNegative());
  v.Field("duration_s", s.duration_s, "s", "duration", Positive());
  v.Field("joint", s.joint, "", "arm joint number", Range(1, 7));
  v.Field("amplitude_rad", s.amplitude_rad, "rad", "sine amplitude of the goal offset",
          Range(0, 1.5));
  v.Field("period_s", s.period_s, "s", "sine period", Range(0.5, 1000));
}

template <class V>
void VisitFields(V& v, ArmPoseStep& s) {
  v.Field("start_s", s.start_s, "s", "start of the blend from the previous pose", NonNegative());
  v.Field("duration_s", s.duration_s, "s", "duration of the blend", Positive());
  v.Field("offset_rad", s.offset_rad, "rad", "7 joint goal offsets from the initial posture",
          Range(-3, 3));
}

template <class V>
void VisitFields(V& v, GraspSettings& s) {
  v.Field("object_body", s.object_body, "",
          "MJCF body whose grasp is reported (object_* metrics); empty: none");
}

template <class V>
void VisitFields(V& v, op::ObjectHand::Params& s) {
  // dt_s and object_mass_kg are the runner's (timestep, the object body's MJCF mass).
  v.Field("grip_at_s", s.grip_at_s, "s", "run time at which the hand grips the object",
          NonNegative());
  v.Field("reaction_delay_s", s.reaction_delay_s, "s",
          "the worker's voluntary control sees the object this late", Range(0, 1));
  v.Field("ramp_s", s.ramp_s, "s", "duration of the lift ramp (slow about 3, fast about 0.5)",
          Range(0.01, 60));
  v.Field("target_fraction", s.target_fraction, "",
          "fraction of the object's weight lifted at the end of the ramp (too little < 0.95, too "
          "far > 1.1)",
          Range(0, 2));
  v.Field("hesitate_at_s", s.hesitate_at_s, "s",
          "after the grip: the worker lowers the lift to hesitate_fraction; < 0: never",
          Range(-1, 600));
  v.Field("hesitate_drop_s", s.hesitate_drop_s, "s", "how fast the lift drops when hesitating",
          Range(0.01, 10));
  v.Field("hesitate_s", s.hesitate_s, "s", "how long the lowered lift lasts before ramping back",
          Range(0, 60));
  v.Field("hesitate_fraction", s.hesitate_fraction, "", "the lowered lift", Range(0, 2));
  v.Field("let_go_at_s", s.let_go_at_s, "s",
          "after the grip: the hand lets go for good (walks away) unless it already carries the "
          "object; < 0: never",
          Range(-1, 600));
  v.Field("shake_amplitude_N", s.shake_amplitude_N, "N", "sideways (W y) shaking force",
          Range(0, 200));
  v.Field("shake_frequency_hz", s.shake_frequency_hz, "Hz", "shaking frequency", Range(0.01, 100));
  v.Field("stiffness_N_per_m", s.stiffness_N_per_m, "N/m", "the hand's intrinsic stiffness",
          Range(0, 5000));
  v.Field("damping_Ns_per_m", s.damping_Ns_per_m, "N s/m", "the hand's intrinsic damping",
          Range(0, 500));
  v.Field("rot_stiffness_Nm_per_rad", s.rot_stiffness_Nm_per_rad, "N m/rad",
          "the hand's rotational stiffness", Range(0, 500));
  v.Field("rot_damping_Nms_per_rad", s.rot_damping_Nms_per_rad, "N m s/rad",
          "the hand's rotational damping", Range(0, 50));
  v.Field("correction_rate_per_s", s.correction_rate_per_s, "1/s",
          "after the release: integral gain of the delayed height correction", Range(0, 20));
  v.Field("grip_strength_N", s.grip_strength_N, "N",
          "largest force the grip holds; after the release a larger demand for slip_s drops the "
          "object",
          Range(1, 2000));
  v.Field("slip_s", s.slip_s, "s", "how long a demand above grip_strength_N lasts before a slip",
          Range(0.001, 1));
  v.Field("carry_W_m", s.carry_W_m, "m", "after the release the hand carries the object this far");
  v.Field("carry_s", s.carry_s, "s", "over this long", Range(0.01, 60));
  v.Field("tremor", s.tremor, "", "seeded hand tremor while the hand grips");
}

template <class V>
void VisitFields(V& v, HandoverWorkerSettings& s) {
  v.Field("enabled", s.enabled, "", "a virtual worker's hand takes the object");
  VisitFields(v, s.hand);
}

template <class V>
void VisitFields(V& v, HandoverSettings& s) {
  v.Field("enabled", s.enabled, "", "run the hand-over skill (skills/handover.h)");
  v.Field("object_body", s.object_body, "", "MJCF body of the object in the gripper");
  v.Field("start_s", s.start_s, "s", "the skill starts at the first control tick at or after this",
          NonNegative());
  v.Field("pose_offset_rad", s.pose_offset_rad, "rad",
          "hand-over pose: 7 joint offsets from the posture at the start; empty: that posture",
          Range(-3, 3));
  v.Field("retract_offset_rad", s.retract_offset_rad, "rad",
          "retract pose: 7 joint offsets from the posture at the start; empty: that posture",
          Range(-3, 3));
  v.Field("joint_speed_radps", s.joint_speed_radps, "rad/s", "speed of the skill's arm moves",
          Range(0.01, 1));
  v.Field("reach_tolerance_rad", s.reach_tolerance_rad, "rad", "a pose counts as reached within",
          Range(0.001, 0.1));
  v.Field("confirmation_s", s.confirmation_s, "s", "full support held this long before the release",
          Range(0.25, 3));
  v.Field("approach_timeout_s", s.approach_timeout_s, "s", "no hand within this: timed out",
          Range(1, 600));
  v.Field("support_timeout_s", s.support_timeout_s, "s", "no release within this: timed out",
          Range(1, 600));
  v.Field("walk_away_s", s.walk_away_s, "s",
          "support back to zero this long after it rose: aborted (walked away)", Range(0.25, 30));
  v.Field("max_horizontal_force_N", s.max_horizontal_force_N, "N",
          "a larger horizontal force (period mean) is a push: aborted", Range(1, 500));
  v.Field("max_moment_Nm", s.max_moment_Nm, "N m",
          "a larger moment about the object's centre (period mean) is a push: aborted",
          Range(0.1, 100));
  v.Field("max_support_rate_N_per_s", s.max_support_rate_N_per_s, "N/s",
          "released only once the hand's lift changes by at most this (period mean against the "
          "one before): settled",
          Range(0.1, 1000));
  v.Field("drop_fall_m", s.drop_fall_m, "m",
          "after the release, a fall below the release height (and the hand) of more than this is "
          "a drop",
          Range(0.005, 1));
  v.Field("slip_m", s.slip_m, "m", "while held, a move in the gripper of more than this is a slip",
          Range(0.001, 0.1));
  v.Field("worker", s.worker, "", "the worker's hand on the object (operator/object_hand.h)");
}

template <class V>
void VisitFields(V& v, Event& s) {
  v.Field("at_s", s.at_s, "s", "time of the event", NonNegative());
  v.Field("action", s.action, "", "what happens");
  v.Field("value", s.value, "m", "opening per finger for set_gripper", Range(0, 0.1));
}

template <class V>
void VisitFields(V& v, OperatorSegment& s) {
  v.Field("start_s", s.start_s, "s", "start time", NonNegative());
  v.Field("duration_s", s.duration_s, "s", "duration", Positive());
  v.Field("frame", s.frame, "", "frame of the wrench components: world, platform or tool");
  v.Field("shape", s.shape, "", "constant, ramp, sine, zigzag, lead, sideways or recorded");
  const bool all = v.documenting();
  if (all || s.shape == OperatorShape::kConstant || s.shape == OperatorShape::kRamp ||
      s.shape == OperatorShape::kSine) {
    v.Field("force_N", s.force_N, "N", "force (constant), start force (ramp) or offset (sine)",
            Range(-500, 500));
    v.Field("torque_Nm", s.torque_Nm, "N m", "moment about the TCP, as force_N", Range(-100, 100));
  }
  if (all || s.shape == OperatorShape::kRamp) {
    v.Field("to_force_N", s.to_force_N, "N", "ramp: final force", Range(-500, 500));
    v.Field("to_torque_Nm", s.to_torque_Nm, "N m", "ramp: final moment", Range(-100, 100));
  }
  if (all || s.shape == OperatorShape::kSine) {
    v.Field("amplitude_force_N", s.amplitude_force_N, "N", "sine: force amplitude",
            Range(-500, 500));
    v.Field("amplitude_torque_Nm", s.amplitude_torque_Nm, "N m", "sine: moment amplitude",
            Range(-100, 100));
    v.Field("frequency_hz", s.frequency_hz, "Hz", "sine: frequency", Range(0, 50));
    v.Field("phase_rad", s.phase_rad, "rad", "sine: phase", Range(-10, 10));
  }
  if (all || s.shape == OperatorShape::kZigzag) {
    v.Field("symbols", s.symbols, "N, N m",
            "zigzag: list of [fx, fy, fz, mx, my, mz] held in turn");
    v.Field("symbol_duration_s", s.symbol_duration_s, "s", "zigzag: hold time of a symbol",
            Positive());
    v.Field("rise_s", s.rise_s, "s", "zigzag: smooth rise and fall of a symbol", NonNegative());
    v.Field("pause_s", s.pause_s, "s", "zigzag: pause between symbols", NonNegative());
    v.Field("repeats", s.repeats, "", "zigzag: repetitions of the symbol list", Range(1, 1000));
  }
  if (all || s.shape == OperatorShape::kLead) {
    v.Field("waypoints", s.waypoints, "m, rad",
            "lead: TCP targets [x, y, z, yaw] in W, visited in order");
  }
  // The lead's hand (spring-damper, limits, delay) also drives the sideways worker's strokes.
  if (all || s.shape == OperatorShape::kLead || s.shape == OperatorShape::kSideways) {
    v.Field("stiffness_N_per_m", s.stiffness_N_per_m, "N/m", "lead: hand spring", Positive());
    v.Field("damping_Ns_per_m", s.damping_Ns_per_m, "N s/m", "lead: hand damper", NonNegative());
    v.Field("rot_stiffness_Nm_per_rad", s.rot_stiffness_Nm_per_rad, "N m/rad", "lead: yaw spring",
            NonNegative());
    v.Field("rot_damping_Nms_per_rad", s.rot_damping_Nms_per_rad, "N m s/rad", "lead: yaw damper",
            NonNegative());
    v.Field("force_limit_N", s.force_limit_N, "N", "lead: largest force the hand applies",
            Positive());
    v.Field("torque_limit_Nm", s.torque_limit_Nm, "N m", "lead: largest moment", Positive());
    v.Field("reaction_delay_s", s.reaction_delay_s, "s",
            "lead: the hand reacts to what it saw this long ago", Range(0, 2));
    v.Field("position_tolerance_m", s.position_tolerance_m, "m",
            "lead: a waypoint is reached within", Positive());
    v.Field("yaw_tolerance_rad", s.yaw_tolerance_rad, "rad", "lead: and within this yaw",
            Positive());
  }
  if (all || s.shape == OperatorShape::kSideways) {
    v.Field("strategy", s.strategy, "",
            "sideways: classic (tool zigzag) or shunting (turn about the tool)");
    v.Field("lateral_goal_m", s.lateral_goal_m, "m",
            "sideways: platform displacement wanted, left +", Range(-5, 5));
    v.Field("tolerance_m", s.tolerance_m, "m", "sideways: done within this of the goal",
            Positive());
    v.Field("heading_tolerance_rad", s.heading_tolerance_rad, "rad",
            "sideways: and with the heading back within this", Positive());
    v.Field("forward_tolerance_m", s.forward_tolerance_m, "m",
            "sideways: and the forward drift within this (else a straight stroke corrects it)",
            Positive());
    v.Field("stroke_m", s.stroke_m, "m",
            "sideways: longest stroke along the turned heading (strokes alternate forward, back)",
            Range(0.01, 3));
    v.Field("diagonal_rad", s.diagonal_rad, "rad",
            "sideways classic: heading of the strokes to the start heading (+-)", Range(0.01, 1.5));
    v.Field("steer_rad", s.steer_rad, "rad",
            "sideways classic: steering push's angle from sideways toward the next stroke (0: the "
            "platform turns in place)",
            Range(0, 1.4));
    v.Field("turn_rad", s.turn_rad, "rad",
            "sideways shunting: heading of the strokes to the start heading (+-)",
            Range(0.01, 1.5));
    v.Field("symbol_force_N", s.symbol_force_N, "N",
            "sideways shunting: |F_y| of the turning symbol", Range(0.1, 200));
    v.Field("symbol_torque_Nm", s.symbol_torque_Nm, "N m",
            "sideways shunting: |M_z| of the turning symbol", Range(0.01, 50));
    v.Field("phase_timeout_s", s.phase_timeout_s, "s",
            "sideways: a phase without progress ends after", Positive());
    v.Field("stop_after_done_s", s.stop_after_done_s, "s",
            "sideways: the run ends this long after every worker is done (< 0: at duration_s)",
            Range(-1, 1000));
  }
  if (all || s.shape == OperatorShape::kRecorded) {
    v.Field("file", s.file, "",
            "recorded: operator timeline CSV (t_s, force in W, moment in W about the TCP; e.g. "
            "from `clever view --record-timeline`), relative to the scenario; rows held from "
            "start_s + t_s to the next row");
  }
}

template <class V>
void VisitFields(V& v, op::Tremor::Params& s) {
  v.Field("force_std_N", s.force_std_N, "N", "tremor force std; 0 = none", Range(0, 50));
  v.Field("torque_std_Nm", s.torque_std_Nm, "N m", "tremor moment std", Range(0, 10));
  v.Field("bandwidth_hz", s.bandwidth_hz, "Hz", "tremor bandwidth", Range(0.1, 100));
}

template <class V>
void VisitFields(V& v, OperatorSettings& s) {
  v.Field("tremor", s.tremor, "", "seeded hand tremor added to every segment");
  v.Field("segments", s.segments, "",
          "wrench segments applied at the TCP; overlapping segments add");
}

template <class V>
void VisitFields(V& v, control::ForceGuidance::Params& s) {
  // f_c_hz is control.f_c_hz, axes follow guidance.planar.
  v.Field("v_max_mps", s.v_max_mps, "m/s", "P v_max: TCP speed at |F| >= F_max", Range(0.001, 2));
  v.Field("omega_max_radps", s.omega_max_radps, "rad/s", "P omega_max", Range(0.001, 5));
  v.Field("F_max_N", s.F_max_N, "N", "force of full speed", Range(1, 500));
  v.Field("M_max_Nm", s.M_max_Nm, "N m", "moment of full rotation speed", Range(0.1, 100));
}

template <class V>
void VisitFields(V& v, control::Admittance::Params& s) {
  // f_c_hz, v_max_mps, omega_max_radps and axes are the guidance's (control.f_c_hz, the paper
  // law's limits, planar). The springs stay 0: a run sets no reference pose for them to pull to.
  v.Field("mass_kg", s.mass_kg, "kg", "virtual mass per axis of P (x, y, z)", Positive());
  v.Field("damping_Ns_per_m", s.damping_Ns_per_m, "N s/m", "virtual damping per axis",
          NonNegative());
  v.Field("inertia_kgm2", s.inertia_kgm2, "kg m^2", "virtual inertia per rotation axis",
          Positive());
  v.Field("damping_Nms_per_rad", s.damping_Nms_per_rad, "N m s/rad", "rotational damping per axis",
          NonNegative());
}

template <class V>
void VisitFields(V& v, GuidanceSettings& s) {
  v.Field("law", s.law, "", "paper (equations 1-3) or admittance");
  VisitFields(v, s.paper);  // the paper law's Params, at this level
  v.Field("planar", s.planar, "", "arm restricted to the platform's x-y plane (x, y, yaw)");
  v.Field("admittance", s.admittance, "",
          "the admittance law (law: admittance), its speed limits those above");
  v.Renamed("mass_kg", "admittance.mass_kg");
  v.Renamed("damping_Ns_per_m", "admittance.damping_Ns_per_m");
  v.Renamed("inertia_kgm2", "admittance.inertia_kgm2");
  v.Renamed("rot_damping_Nms_per_rad", "admittance.damping_Nms_per_rad");
}

template <class V>
void VisitFields(V& v, control::PlatformController::Params& s) {
  v.Field("g_P_per_s", s.g_P_per_s, "1/s", "platform controller gain g_P (equation 14)",
          Range(0.01, 20));
  v.Field("r_pref_P_m", s.r_pref_P, "m", "preferred TCP point (x, y) in P (equation 9)",
          Range(-3, 3));
  v.Field("min_abs_r_pref_x_m", s.min_abs_r_pref_x_m, "m",
          "|r_pref_x| below this is too near the wheel axis (det Phi = r_pref_x)", Range(0.001, 1));
  v.Field("v_lin_max_mps", s.v_lin_max_mps, "m/s", "controller speed limit", Range(0.01, 3));
  v.Field("v_rot_max_radps", s.v_rot_max_radps, "rad/s", "controller turn rate limit",
          Range(0.01, 5));
}

template <class V>
void VisitFields(V& v, PlatformControlSettings& s) {
  v.Field("enabled", s.enabled, "", "false: platform braked, only the arm moves");
  VisitFields(v, s.law);  // the controller's Params, at this level
}

template <class V>
void VisitFields(V& v, control::Intention::Params& s) {
  v.Field("rho_per_N2m", s.rho_per_N2m, "1/(N^2 m)", "smoothness rho of kappa (equation 15)",
          Positive());
  v.Field("epsilon_N2m", s.epsilon_N2m, "N^2 m", "threshold epsilon of kappa",
          Range(-10000, 10000));
}

template <class V>
void VisitFields(V& v, control::VirtualPreferredPoint::Params& s) {
  // F_max_N is the guidance law's.
  v.Field("h_m", s.h_m, "m", "gain h of the preferred point offset per period (equation 16)",
          Range(0, 1));
  v.Field("offset_limit_m", s.offset_limit_m, "m", "largest sideways offset of the preferred point",
          Positive());
}

template <class V>
void VisitFields(V& v, ShuntingSettings& s) {
  VisitFields(v, s.intention);        // kappa (equation 15), at this level
  VisitFields(v, s.preferred_point);  // the offset (equation 16), at this level
}

template <class V>
void VisitFields(V& v, ControlSettings& s) {
  v.Field("f_c_hz", s.f_c_hz, "Hz", "control rate of arm and platform bridges (the paper's 4 Hz)",
          Range(0.5, 500));
  v.Field("mode", s.mode, "", "hold, guidance or shunting");
  v.Field("ft_input", s.ft_input, "",
          "user wrench the controllers take: sample (of the control instant's F/T reading) or "
          "period_mean (of every reading, each compensated with its own arm pose, averaged over "
          "the control period)");
  v.Field("compensation", s.compensation, "",
          "platform motion compensation (equations 4-8): last_period (as written: the motion of "
          "the last period) or predictive (also the coming period's, from the command just "
          "given)");
  v.Field("inertial_compensation", s.inertial_compensation, "",
          "take the payload model's inertial wrench, m (a - g) and the rotational terms, off "
          "every F/T reading as well as its weight (beyond the paper; the sensor frame's motion "
          "from odometry and joint encoders)");
  v.Field("motion_half_span_s", s.motion_half_span_s, "s",
          "that motion by central differences over +- this (rounded to whole physics ticks)",
          Range(0.001, 0.05));
  v.Field("guidance", s.guidance, "", "force-guided motion of the TCP (section 4.1)");
  v.Field("platform", s.platform, "", "closed-loop platform controller (section 4.4)");
  v.Field("shunting", s.shunting, "", "intention and virtual preferred point (sections 4.5-4.6)");
}

template <class V>
void VisitFields(V& v, LoggingSettings& s) {
  v.Field("rate_hz", s.rate_hz, "Hz", "trajectory rows per second; 0 = one per control tick",
          Range(0, 1000));
  v.Field("state_file", s.state_file, "", "record the full state for `clever render`");
  v.Field("state_rate_hz", s.state_rate_hz, "Hz", "state frames per second", Range(1, 1000));
}

template <class V>
void VisitFields(V& v, RenderSettings& s) {
  v.Field("camera", s.camera, "", "a camera of the model, follow or top");
  v.Field("width", s.width, "px", "frame width (even)", Range(16, 3840));
  v.Field("height", s.height, "px", "frame height (even)", Range(16, 2160));
  v.Field("fps", s.fps, "1/s", "video frame rate", Range(1, 120));
  v.Field("quality", s.quality, "",
          "draft (fast: no shadows, reflections, multisampling), high (shadows, reflections) or "
          "best (also 4x multisampling; slow)");
  v.Field("wrench_arrows", s.wrench_arrows, "",
          "draw operator and estimated user wrench at the TCP");
  v.Field("preferred_point", s.preferred_point, "", "draw the preferred point");
  v.Field("trails", s.trails, "", "draw trails of the platform reference point and the TCP");
  v.Field("text_panel", s.text_panel, "", "draw time, mode, kappa and velocities");
  v.Field("scan_points", s.scan_points, "",
          "draw the run's head scans (scan.ply) as they were measured (render/scan_overlay.h)");
  v.Field("localised_model", s.localised_model, "",
          "draw the object's model where the replay's ICP put it (localisation.yaml)");
}

template <class V>
void VisitFields(V& v, OutputSettings& s) {
  v.Field("plot", s.plot, "",
          "draw the run's plots (tools/plot: x-y paths, wrenches, kappa) into the run directory");
  v.Field("video", s.video, "", "render RUN_DIR/video.mp4 with the render: settings");
}

template <class V>
void VisitFields(V& v, CalibrationSettings& s) {
  v.Field("source", s.source, "",
          "payload model of the user wrench: ideal (MJCF mass properties + configured bias), skill "
          "(calibration skill at the start) or none");
  v.Field("settle_s", s.settle_s, "s", "skill: wait at a pose after reaching it", Range(0, 10));
  v.Field("average_s", s.average_s, "s", "skill: averaging window per pose", Range(0.01, 10));
  v.Field("pose_offsets_rad", s.pose_offsets_rad, "rad",
          "skill: 3 to 8 full-calibration poses, [7 joint offsets] from the start posture each; "
          "empty: the default set");
  v.Field(
      "mass_only_pose_offsets_rad", s.mass_only_pose_offsets_rad, "rad",
      "recalibrate: 2 to 8 poses, offsets from the posture at the event; empty: the default set");
  v.Field("recalibrate_home_offset_rad", s.recalibrate_home_offset_rad, "rad",
          "recalibrate: 7 joint offsets of the posture it ends in (e.g. a lift), from the goal at "
          "the event; empty: none",
          Range(-1.5, 1.5));
  v.Field("online", s.online, "",
          "recursive estimator refines the payload while no operator segment is active");
  v.Field("payload_body", s.payload_body, "",
          "truth metrics: body whose mass is added to the gripper subtree's while carried");
}

template <class V>
void VisitFields(V& v, HeadScanSettings& s) {
  v.Field("tilt_start_deg", s.tilt_start_deg, "deg", "tilt of the first line (+ down)",
          Range(-45, 45));
  v.Field("tilt_end_deg", s.tilt_end_deg, "deg", "tilt of the last line", Range(-45, 45));
  v.Field("tilt_step_deg", s.tilt_step_deg, "deg", "tilt between lines", Range(0.01, 5));
  v.Field("resolution_deg", s.resolution_deg, "deg", "angular resolution of the laser's fan",
          Range(0.05, 5));
  v.Field("field_of_view_deg", s.field_of_view_deg, "deg", "the laser's fan", Range(1, 359));
  v.Field("arm_offset_rad", s.arm_offset_rad, "rad",
          "the arm's posture while scanning: 7 joint offsets from the posture at the start",
          Range(-3, 3));
  v.Field("joint_speed_radps", s.joint_speed_radps, "rad/s",
          "speed of the moves to and from that posture", Range(0.01, 1));
}

template <class V>
void VisitFields(V& v, PhaseMark& s) {
  v.Field("at_s", s.at_s, "s", "when the phase begins", NonNegative());
  v.Field("phase", s.phase, "", "its name (approach, grasp, lift, transfer, place, retract ...)");
}

template <class V>
void VisitFields(V& v, GuiWaypoint& s) {
  v.Field("at_s", s.at_s, "s", "the crude move starts at the first control tick at or after this",
          NonNegative());
  v.Field("duration_s", s.duration_s, "s",
          "it reaches its goal after this (longer if a joint's speed limit needs it)",
          Range(0.25, 600));
  v.Field("tool_W", s.tool_W, "",
          "goal TCP in W: [x_m, y_m, z_m, yaw_rad], tilt kept (or give q_rad)", Range(-100, 100));
  v.Field("q_rad", s.q_rad, "rad", "goal as 7 joint angles (or give tool_W)", Range(-10, 10));
  v.Field("phase", s.phase, "", "the phase its waypoints are recorded in");
  v.Field("tolerance_m", s.tolerance_m, "m", "reached: the TCP this close to the goal at the end",
          Range(1e-4, 0.5));
}

template <class V>
void VisitFields(V& v, TeachSettings& s) {
  v.Field("enabled", s.enabled, "", "teach a motion by compliant guidance (skills/teaching.h)");
  v.Field("start_s", s.start_s, "s", "the scan starts at the first control tick at or after this",
          NonNegative());
  v.Field("object_frame", s.object_frame, "", "the name of the object's frame in the motion");
  v.Field("crop_m", s.crop_m, "m",
          "crop box of the object in W: [xmin, ymin, zmin, xmax, ymax, zmax]", Range(-100, 100));
  v.Field("scan", s.scan, "", "the head scan the model is cut from");
  v.Field("phases", s.phases, "", "phase marks; recording starts at the first");
  v.Field("object_phases", s.object_phases, "",
          "phases stored relative to the object (the others in W)");
  v.Field("end_s", s.end_s, "s", "recording stops here; 0: at the end of the run", NonNegative());
  v.Field("truth_body", s.truth_body, "",
          "the object's MJCF body: the model frame's true pose in it is kept beside the model");
  v.Field("gui_waypoints", s.gui_waypoints, "",
          "crude moves by GUI (guidance off), joined to the led fine moves");
}

template <class V>
void VisitFields(V& v, ReplaySettings& s) {
  v.Field("enabled", s.enabled, "", "replay a taught motion where the object is now");
  v.Field("start_s", s.start_s, "s", "the scan starts at the first control tick at or after this",
          NonNegative());
  v.Field("taught_file", s.taught_file, "", "taught-motion file, relative to the scenario");
  v.Field("model_file", s.model_file, "",
          "object model cloud (.ply, .pcd), relative to the scenario");
  v.Field("guess", s.guess, "", "expected model frame in W: [x_m, y_m, z_m, yaw_deg]",
          Range(-1000, 1000));
  v.Field("guess_body", s.guess_body, "",
          "a hint instead: this body's true model frame at the start moved by guess_offset");
  v.Field("guess_offset", s.guess_offset, "", "the hint's error: [dx_m, dy_m, dyaw_deg]",
          Range(-360, 360));
  v.Field("scan", s.scan, "", "the head scan the object is found in");
  v.Field("roi_half_size_m", s.roi_half_size_m, "m",
          "half side of the scan cube kept about the guess", Range(0.02, 5));
  v.Field("search_radius_m", s.search_radius_m, "m",
          "ICP starts at each object (foreground cluster) within this of the guess in x, y; 0: at "
          "the guess only",
          Range(0, 5));
  v.Field("yaw_hypotheses", s.yaw_hypotheses, "", "... with this many headings each", Range(1, 72));
  v.Field("visible_only", s.visible_only, "",
          "align only the model points facing the scanner (perception/localiser.h)");
  v.Field("keep_height", s.keep_height, "",
          "keep the guess's height (the object on a support of known height): fit x, y, yaw");
  v.Field("max_mse_m2", s.max_mse_m2, "m^2", "recognised at most this point-to-point MSE",
          Range(1e-9, 1));
  v.Field("max_surface_mse_m2", s.max_surface_mse_m2, "m^2", "... and this surface MSE",
          Range(1e-9, 1));
  v.Field("min_inlier_fraction", s.min_inlier_fraction, "", "... and this inlier fraction",
          Range(0, 1));
  v.Field("free_space", s.free_space, "",
          "the pose among the fits with the fewest model points in the scan's free space "
          "(perception/localiser.h)");
  v.Field("free_space_tolerance", s.free_space_tolerance, "",
          "... up to this fraction of the model's points more than the fewest", Range(0, 1));
  v.Field("above_model", s.above_model, "",
          "not recognised where the scan rises above the model at the pose found (an object of "
          "its shape but taller; perception/above_model.h)");
  v.Field("max_above_model_fraction", s.max_above_model_fraction, "",
          "... more than this fraction of the scan's points over the model above its top",
          Range(0, 1));
  v.Field("grasp_about_axis", s.grasp_about_axis, "",
          "turn the object's part of the motion about the object's axis to meet the arm as taught "
          "(skills/replay.h)");
  v.Field("max_feature_turn_deg", s.max_feature_turn_deg, "deg",
          "... the object's feature (a handle) at most this from its taught side or the opposite",
          Range(0, 90));
  v.Field(
      "finger_clearance_m", s.finger_clearance_m, "m",
      "... and the open fingers this far clear of other scan points at the grasp (0: unchecked)",
      Range(0, 0.1));
  v.Field("joint_speed_radps", s.joint_speed_radps, "rad/s",
          "speed of the move to the motion's first waypoint", Range(0.01, 1));
  v.Field("move_platform", s.move_platform, "",
          "drive along the heading to bring the object where it was taught relative to the arm");
  v.Field("platform_speed_mps", s.platform_speed_mps, "m/s", "the platform's speed, at most",
          Range(0.01, 1));
  v.Field("min_drive_m", s.min_drive_m, "m", "the drive along the heading at least (<= 0)",
          Range(-2, 0));
  v.Field("max_drive_m", s.max_drive_m, "m",
          "the drive along the heading at most (>= 0): what the station leaves the platform",
          Range(0, 2));
  v.Field("max_turn_deg", s.max_turn_deg, "deg",
          "the platform's turn in place before the drive when the drive's bounds keep the object "
          "from its taught distance, at most (0: never; what the station leaves the chassis)",
          Range(0, 89));
  v.Field("turn_speed_radps", s.turn_speed_radps, "rad/s", "the platform's turn rate, at most",
          Range(0.01, 1));
  v.Field("max_tracking_error_m", s.max_tracking_error_m, "m",
          "the motion's clock advances only when the IK comes within this of the path",
          Range(0.0001, 0.1));
  v.Field("max_wait_s", s.max_wait_s, "s",
          "the clock waiting longer than this at a time: failed, unreachable", Range(0.25, 600));
  v.Field("truth_body", s.truth_body, "", "the object's MJCF body (localisation error metrics)");
  v.Field("truth_sidecar_body", s.truth_sidecar_body, "",
          "the body the model's truth sidecar names when truth_body is another of the same make "
          "(empty: truth_body)");
  v.Field("container_body", s.container_body, "", "the container's MJCF body (metrics)");
  v.Field("container_inside_m", s.container_inside_m, "m",
          "the container's inside in its frame: [half x, half y, wall height] (its origin on the "
          "floor)",
          Range(0.001, 10));
}

template <class V>
void VisitFields(V& v, safety::Fault& s) {
  using safety::FaultKind;
  v.Field("kind", s.kind, "", "which fault, and where it acts (docs/robustness.md)");
  v.Field("start_s", s.start_s, "s", "when the fault begins", Range(0, 1e6));
  v.Field("duration_s", s.duration_s, "s", "how long it acts (a drift's bias stays after it)",
          Range(1e-6, 1e6));
  const bool all = v.documenting();
  if (all || s.kind == FaultKind::kFtDrift || s.kind == FaultKind::kFtOverload) {
    v.Field("force_N", s.force_N, "N, N/s",
            "ft_drift: bias rate in S (N/s); ft_overload: force added in S before the range",
            Range(-10000, 10000));
    v.Field("torque_Nm", s.torque_Nm, "N m, N m/s", "the same for the torque", Range(-1000, 1000));
  }
  if (all || s.kind == FaultKind::kFtNoiseBurst) {
    v.Field("noise_force_N", s.noise_force_N, "N", "ft_noise_burst: extra noise std per axis",
            Range(0, 1000));
    v.Field("noise_torque_Nm", s.noise_torque_Nm, "N m", "ft_noise_burst: the same for torque",
            Range(0, 100));
  }
  if (all || s.kind == FaultKind::kOdometrySlip) {
    v.Field("slip_fraction", s.slip_fraction, "",
            "odometry_slip: extra encoder travel per unit of ground travel", Range(-0.99, 10));
    v.Field("wheel", s.wheel, "", "odometry_slip: 0 left, 1 right", Range(0, 1));
  }
  if (all || s.kind == FaultKind::kBridgeLate)
    v.Field("delay_s", s.delay_s, "s", "bridge_late: each goal reaches the arm this late",
            Range(0, 10));
  if (all || s.kind == FaultKind::kJointStuck)
    v.Field("joint", s.joint, "", "joint_stuck: which joint, 1..7", Range(1, 7));
}

template <class V>
void VisitFields(V& v, safety::SafetyMonitor::Params& s) {
  v.Field("enabled", s.enabled, "",
          "stop the robot (arm holds, platform brakes) on an implausible reading");
  v.Field("ft_max_step_rms_N", s.ft_max_step_rms_N, "N",
          "F/T noise: RMS sample-to-sample change of a force axis over ft_window_s", Positive());
  v.Field("ft_max_step_rms_Nm", s.ft_max_step_rms_Nm, "N m", "the same for a torque axis",
          Positive());
  v.Field("ft_window_s", s.ft_window_s, "s", "window of that RMS", Range(0.002, 10));
  v.Field("ft_stale_samples", s.ft_stale_samples, "",
          "identical F/T samples in a row that make a stale reading (noisy sensors only)",
          Range(2, 100000));
  v.Field("trip_on_saturation", s.trip_on_saturation, "", "an F/T axis at its range trips");
  v.Field("max_user_force_N", s.max_user_force_N, "N",
          "estimated user force above which the reading is no hand", Positive());
  v.Field("max_tracking_error_rad", s.max_tracking_error_rad, "rad",
          "a joint this far from its setpoint ...", Positive());
  v.Field("tracking_time_s", s.tracking_time_s, "s", "... for this long has stopped tracking",
          Range(0.001, 10));
  v.Field("bridge_timeout_periods", s.bridge_timeout_periods, "",
          "control periods without a goal at the arm bridge that trip", Range(1.01, 100));
  v.Field("grip_loss_m", s.grip_loss_m, "m",
          "jaws closing this far past their grip (per finger): the object slipped out",
          Range(0.0005, 0.05));
}

template <class V>
void VisitFields(V& v, safety::SafetyEnvelope::Params& s) {
  v.Field("enabled", s.enabled, "", "a crossed limit fails the run");
  v.Field("max_tcp_speed_mps", s.max_tcp_speed_mps, "m/s", "TCP speed in W", Positive());
  v.Field("max_platform_speed_mps", s.max_platform_speed_mps, "m/s", "platform speed in W",
          Positive());
  v.Field("max_platform_rate_radps", s.max_platform_rate_radps, "rad/s", "platform yaw rate",
          Positive());
  v.Field("max_operator_force_N", s.max_operator_force_N, "N", "the hand's force on the gripper",
          Positive());
  v.Field("max_torque_saturation_s", s.max_torque_saturation_s, "s",
          "a joint's torque demand above its rated torque for longer than this", Positive());
}

template <class V>
void VisitFields(V& v, SafetySettings& s) {
  v.Field("monitor", s.monitor, "", "plausibility monitor of the readings (safety stop)");
  v.Field("envelope", s.envelope, "", "limits checked every tick on the truth (run fails)");
}

template <class V>
void VisitFields(V& v, StabilitySettings& s) {
  v.Field("max_kinetic_energy_J", s.max_kinetic_energy_J, "J",
          "fail the run above this kinetic energy", Positive());
  v.Field("max_penetration_m", s.max_penetration_m, "m", "fail the run on a deeper contact",
          Positive());
}

template <class V>
void VisitFields(V& v, Expectation& s) {
  v.Field("metric", s.metric, "", "a summary metric name (see scenarios/README.md)");
  v.Field("op", s.op, "", "lt, le, gt, ge or near");
  v.Field("value", s.value, "", "the value compared with");
  v.Field("tolerance", s.tolerance, "", "for near: allowed |metric - value|", NonNegative());
}

template <class V>
void VisitFields(V& v, Scenario& s) {
  v.Field("name", s.name, "", "scenario name; default: the file name");
  v.Field("description", s.description, "", "what the scenario shows");
  v.Field("model", s.model, "", "MJCF scene, relative to the scenario file");
  v.Field("timestep_s", s.timestep_s, "s", "physics timestep", Range(0.0001, 0.01));
  v.Field("duration_s", s.duration_s, "s", "simulated time", Range(0.001, 36000));
  v.Field("seed", s.seed, "", "seed of every random source");
  v.Field("initial", s.initial, "", "initial state");
  v.Field("sensors", s.sensors, "", "sensor models");
  v.Field("arm_bridge", s.arm_bridge, "", "4 Hz position-mode arm interface");
  v.Field("platform", s.platform, "", "platform bridge limits");
  v.Field("control", s.control, "", "controllers");
  v.Field("platform_script", s.platform_script, "", "open-loop platform commands (mode hold)");
  v.Field("arm_script", s.arm_script, "", "sinusoidal arm goal offsets (mode hold)");
  v.Field("arm_poses", s.arm_poses, "",
          "scripted arm postures (mode hold), blended smoothly one after the other and held");
  v.Field("events", s.events, "", "timed events");
  v.Field("grasp", s.grasp, "", "the grasped object the run reports on");
  v.Field("handover", s.handover, "", "the safe hand-over with acoustic feedback (section 6)");
  v.Field("teach", s.teach, "", "teaching a motion relative to an object (section 5)");
  v.Field("replay", s.replay, "", "replaying a taught motion where the object is now (section 5)");
  v.Field("calibration", s.calibration, "", "payload calibration of the F/T sensor (section 3)");
  v.Field("operator", s.operator_, "", "the virtual operator's hand");
  v.Field("logging", s.logging, "", "outputs");
  v.Field("render", s.render, "", "video and still defaults (clever run --video, clever render)");
  v.Field("output", s.output, "",
          "plots and video made by `clever run` (--plot/--no-plot, --video/--no-video override)");
  v.Field("faults", s.faults, "", "faults injected into the run (docs/robustness.md)");
  v.Field("safety", s.safety, "", "safety monitor and envelope (docs/robustness.md)");
  v.Field("stability", s.stability, "", "physics stability watch");
  v.Field("expect", s.expect, "", "assertions on summary metrics; the run passes when all hold");
}

}  // namespace clever::scenario
