#pragma once
/// The script of the virtual operator: a timeline of segments, each a wrench shape over a time
/// window. Plain data with Validate(); VirtualOperator turns it into integer tick ranges and plays
/// it.
///
/// Wrench components of a segment are given in its `frame` (World, Platform or Tool) and always as
/// a force and a moment about the TCP; the operator outputs their sum as a world-frame force and a
/// world-frame moment about the TCP. Overlapping segments add. A segment covers the half-open tick
/// range [round(start_s/dt), round((start_s + duration_s)/dt)), so back-to-back segments never
/// double up.
#include <string>
#include <variant>
#include <vector>

#include "clever/core/types.h"
#include "clever/operator/recorded_timeline.h"

namespace clever::op {

/// The frame a segment's wrench components are given in. Platform follows the platform yaw (P),
/// Tool follows the TCP orientation; in every frame the moment is about the TCP.
enum class Frame { kWorld, kPlatform, kTool };

/// "world", "platform", "tool".
const char* FrameName(Frame frame);
/// Inverse of FrameName; throws clever::InputError (key "frame") listing the known names.
Frame ParseFrame(const std::string& name);

/// The same wrench for the whole segment.
struct ConstantShape {
  Wrench wrench;
  void Validate(const std::string& key) const;
};

/// Linear from `from` at the first tick toward `to`, reached at the segment's end tick (exclusive):
/// w(j) = from + (to - from) j / n for local tick j in [0, n).
struct RampShape {
  Wrench from;
  Wrench to;
  void Validate(const std::string& key) const;
};

/// Per component: offset + amplitude sin(2 pi f t + phase), t = j dt since the segment's start
/// tick. One frequency and phase for all components; a negative amplitude component is in
/// antiphase.
struct SineShape {
  Wrench offset;
  Wrench amplitude;
  double frequency_hz = 1.0;  ///< >= 0, below half the tick rate.
  double phase_rad = 0.0;
  void Validate(const std::string& key) const;
};

/// A sequence of held wrench "symbols", played `repetitions` times from the segment's start. Each
/// symbol: half-cosine rise over rise_s, hold symbol_duration_s, half-cosine fall over rise_s, then
/// zero for pause_s. Each of the three durations is rounded to whole ticks. After the pattern the
/// shape is zero; the segment's duration must not be shorter than the pattern (repetitions *
/// symbols * (2 rise + hold + pause)).
struct ZigzagShape {
  std::vector<Wrench> symbols;     ///< Non-empty.
  double symbol_duration_s = 1.0;  ///< Hold time at full value, > 0.
  double rise_s = 0.2;             ///< >= 0 (0 = a step).
  double pause_s = 0.5;            ///< >= 0.
  int repetitions = 1;             ///< >= 1.
  void Validate(const std::string& key) const;
  /// Length of the whole pattern in seconds (before rounding to ticks).
  [[nodiscard]] double PatternDuration_s() const;
};

/// A target pose of the TCP for the lead shape: position in W and yaw (heading of the TCP x axis in
/// the W x-y plane).
struct LeadWaypoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
};

/// Closed loop: the hand pulls the TCP toward the waypoints in order through a spring-damper, on
/// what it observed reaction_delay_s ago. A waypoint counts as reached when the seen TCP is within
/// both tolerances; the last one is the final target (then lead_done). Force and yaw moment, in W,
/// about the TCP:
///   F = clampnorm(K (p_target - p_tcp) - C v_tcp, force_limit_N)
///   M = (0, 0, clamp(K_r wrap(yaw_target - yaw_tcp) - C_r w_tcp_z, torque_limit_Nm))
/// The segment's frame must be World (targets are in W).
struct LeadShape {
  std::vector<LeadWaypoint> waypoints;    ///< Non-empty; the last is the final target.
  double position_tolerance_m = 0.01;     ///< > 0
  double yaw_tolerance_rad = 0.05;        ///< > 0
  double stiffness_N_per_m = 100.0;       ///< K, > 0
  double damping_Ns_per_m = 10.0;         ///< C, >= 0
  double rot_stiffness_Nm_per_rad = 5.0;  ///< K_r, >= 0 (0 = no yaw guidance)
  double rot_damping_Nms_per_rad = 0.5;   ///< C_r, >= 0
  double force_limit_N = 30.0;            ///< > 0, limit on |F|.
  double torque_limit_Nm = 3.0;           ///< > 0, limit on |M|.
  double reaction_delay_s = 0.15;         ///< In [0, 2] s; rounded to whole ticks.
  void Validate(const std::string& key) const;
};

/// Closed loop: a worker who wants the platform displaced sideways by `lateral_goal_m` (in the
/// platform's frame at the segment's start, left +) with its heading back and little forward
/// drift, and who produces the force/torque pattern the robot's mode needs (section 4.7). Both
/// strategies make strokes along a heading turned by +-angle from the start heading, forward and
/// back in turn (a zigzag), so that the forward parts cancel and the sideways parts add; they
/// differ in how they turn the platform. Strategy kClassic (`diagonal_rad`): only the tool can be
/// moved, so the worker steers the platform by pushing the tool sideways (the platform turns about
/// its wheel axis to follow it; the tool travels about 0.85 m per radian). Strategy kShunting
/// (`turn_rad`): the worker turns the platform about the tool with the force/torque symbol of
/// Figure 5b (F_y and M_z of opposite sign). See SidewaysWorker for the plan and the kinematics.
/// The worker watches the platform (ground truth) with the reaction delay and pulls the tool
/// through the lead hand's spring-damper.
struct SidewaysShape {
  enum class Strategy { kClassic, kShunting };
  Strategy strategy = Strategy::kShunting;
  double lateral_goal_m = 0.8;         ///< sideways displacement wanted, left + (non-zero)
  double tolerance_m = 0.05;           ///< done within this of the goal ...
  double heading_tolerance_rad = 0.1;  ///< ... with the heading back within this ...
  double forward_tolerance_m = 0.1;    ///< ... and the forward drift within this
  double stroke_m = 0.5;               ///< longest stroke along the turned heading
  double diagonal_rad = 0.6;  ///< classic: heading of the strokes to the start heading (+-)
  /// classic: angle of the steering push from the platform's lateral axis toward the next stroke
  /// (0: straight sideways, the platform turns in place about its wheel axis)
  double steer_rad = 0.0;
  double turn_rad = 0.5;          ///< shunting: heading of the strokes to the start heading (+-)
  double symbol_force_N = 30.0;   ///< shunting: |F_y| of the turning symbol
  double symbol_torque_Nm = 4.0;  ///< shunting: |M_z| of the turning symbol
  LeadShape hand;  ///< spring-damper, limits and delay of the strokes (waypoints unused)
  double phase_timeout_s = 20.0;  ///< a phase that makes no progress ends after this
  void Validate(const std::string& key) const;
};

/// A recorded hand (recorded_timeline.h, e.g. a person's drag in `clever view`): each row's wrench
/// from tick start_tick + round(t_s / dt) on, held to the next row's tick; zero before the first
/// row, the last row's held to the segment's end. The segment's frame must be World. It counts as
/// active only on ticks where its wrench is not zero (as a hand that let go), and no tremor is
/// added to it: the recording already holds what the hand did.
struct RecordedShape {
  RecordedTimeline timeline;
  void Validate(const std::string& key) const;
};

using Shape = std::variant<ConstantShape, RampShape, SineShape, ZigzagShape, LeadShape,
                           SidewaysShape, RecordedShape>;

struct Segment {
  std::string name;         ///< Free text for logs.
  double start_s = 0.0;     ///< >= 0
  double duration_s = 1.0;  ///< > 0 (at least one tick)
  Frame frame = Frame::kWorld;
  Shape shape = ConstantShape{};
  /// Checks the fields that do not depend on the tick period; `key` prefixes the field names in
  /// errors.
  void Validate(const std::string& key = "segment") const;
};

/// The operator's script. Segments may overlap; an empty timeline is an idle operator.
struct Timeline {
  std::vector<Segment> segments;
  /// Validates each segment with the key "timeline.segments[i]".
  void Validate() const;
};

}  // namespace clever::op
