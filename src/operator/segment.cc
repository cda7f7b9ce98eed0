#include "clever/operator/segment.h"

#include "check.h"

namespace clever::op {
using internal::Num;
using internal::RequireAtLeastZero;
using internal::RequireFinite;
using internal::RequirePositive;

const char* FrameName(Frame frame) {
  switch (frame) {
    case Frame::kWorld:
      return "world";
    case Frame::kPlatform:
      return "platform";
    case Frame::kTool:
      return "tool";
  }
  return "unknown";
}

Frame ParseFrame(const std::string& name) {
  for (Frame f : {Frame::kWorld, Frame::kPlatform, Frame::kTool}) {
    if (name == FrameName(f)) return f;
  }
  throw InputError("", 0, "frame",
                   "unknown frame '" + name + "' (expected world, platform or tool)");
}

void ConstantShape::Validate(const std::string& key) const {
  RequireFinite(wrench, key + ".wrench");
}

void RampShape::Validate(const std::string& key) const {
  RequireFinite(from, key + ".from");
  RequireFinite(to, key + ".to");
}

void SineShape::Validate(const std::string& key) const {
  RequireFinite(offset, key + ".offset");
  RequireFinite(amplitude, key + ".amplitude");
  RequireAtLeastZero(frequency_hz, key + ".frequency_hz");
  RequireFinite(phase_rad, key + ".phase_rad");
}

void ZigzagShape::Validate(const std::string& key) const {
  if (symbols.empty()) throw InputError("", 0, key + ".symbols", "must hold at least one wrench");
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    RequireFinite(symbols[i], key + ".symbols[" + std::to_string(i) + "]");
  }
  RequirePositive(symbol_duration_s, key + ".symbol_duration_s");
  RequireAtLeastZero(rise_s, key + ".rise_s");
  RequireAtLeastZero(pause_s, key + ".pause_s");
  if (repetitions < 1) {
    throw InputError("", 0, key + ".repetitions",
                     "must be >= 1, got " + std::to_string(repetitions));
  }
}

double ZigzagShape::PatternDuration_s() const {
  return repetitions * static_cast<double>(symbols.size()) *
         (2.0 * rise_s + symbol_duration_s + pause_s);
}

void LeadShape::Validate(const std::string& key) const {
  if (waypoints.empty())
    throw InputError("", 0, key + ".waypoints", "must hold at least one target pose");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const LeadWaypoint& w = waypoints[i];
    const std::string k = key + ".waypoints[" + std::to_string(i) + "]";
    RequireFinite(w.x_m, k + ".x_m");
    RequireFinite(w.y_m, k + ".y_m");
    RequireFinite(w.z_m, k + ".z_m");
    RequireFinite(w.yaw_rad, k + ".yaw_rad");
  }
  RequirePositive(position_tolerance_m, key + ".position_tolerance_m");
  RequirePositive(yaw_tolerance_rad, key + ".yaw_tolerance_rad");
  RequirePositive(stiffness_N_per_m, key + ".stiffness_N_per_m");
  RequireAtLeastZero(damping_Ns_per_m, key + ".damping_Ns_per_m");
  RequireAtLeastZero(rot_stiffness_Nm_per_rad, key + ".rot_stiffness_Nm_per_rad");
  RequireAtLeastZero(rot_damping_Nms_per_rad, key + ".rot_damping_Nms_per_rad");
  RequirePositive(force_limit_N, key + ".force_limit_N");
  RequirePositive(torque_limit_Nm, key + ".torque_limit_Nm");
  if (!(reaction_delay_s >= 0.0 && reaction_delay_s <= 2.0)) {
    throw InputError(
        "", 0, key + ".reaction_delay_s",
        "must lie in [0, 2] s (human reaction times are 0.1-0.3 s), got " + Num(reaction_delay_s));
  }
}

void Segment::Validate(const std::string& key) const {
  if (!(start_s >= 0.0) || !std::isfinite(start_s)) {
    throw InputError("", 0, key + ".start_s", "must be finite and >= 0, got " + Num(start_s));
  }
  RequirePositive(duration_s, key + ".duration_s");
  if (frame != Frame::kWorld && frame != Frame::kPlatform && frame != Frame::kTool) {
    throw InputError("", 0, key + ".frame", "unknown frame (expected world, platform or tool)");
  }
  static const char* const kShapeNames[] = {"constant", "ramp",     "sine",    "zigzag",
                                            "lead",     "sideways", "recorded"};
  const std::string shape_key = key + "." + kShapeNames[shape.index()];
  std::visit([&](const auto& s) { s.Validate(shape_key); }, shape);
  if (std::holds_alternative<LeadShape>(shape) && frame != Frame::kWorld) {
    throw InputError("", 0, key + ".frame",
                     std::string("a lead segment's targets are in W: frame must be world, got ") +
                         FrameName(frame));
  }
  if (std::holds_alternative<RecordedShape>(shape) && frame != Frame::kWorld) {
    throw InputError("", 0, key + ".frame",
                     std::string("a recorded segment's wrenches are in W: frame must be world, "
                                 "got ") +
                         FrameName(frame));
  }
}

void Timeline::Validate() const {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    segments[i].Validate("timeline.segments[" + std::to_string(i) + "]");
  }
}

void SidewaysShape::Validate(const std::string& key) const {
  RequireFinite(lateral_goal_m, key + ".lateral_goal_m");
  if (lateral_goal_m == 0.0) throw InputError("", 0, key + ".lateral_goal_m", "must not be 0");
  RequirePositive(tolerance_m, key + ".tolerance_m");
  RequirePositive(heading_tolerance_rad, key + ".heading_tolerance_rad");
  RequirePositive(stroke_m, key + ".stroke_m");
  RequirePositive(forward_tolerance_m, key + ".forward_tolerance_m");
  RequirePositive(diagonal_rad, key + ".diagonal_rad");
  RequireAtLeastZero(steer_rad, key + ".steer_rad");
  if (!(diagonal_rad < kPi / 2 && turn_rad < kPi / 2 && steer_rad < kPi / 2)) {
    throw InputError("", 0, key,
                     "diagonal_rad, turn_rad and steer_rad must be below pi/2 (strokes need a "
                     "forward component)");
  }
  RequirePositive(turn_rad, key + ".turn_rad");
  RequirePositive(symbol_force_N, key + ".symbol_force_N");
  RequirePositive(symbol_torque_Nm, key + ".symbol_torque_Nm");
  RequirePositive(phase_timeout_s, key + ".phase_timeout_s");
  LeadShape h = hand;
  if (h.waypoints.empty()) h.waypoints.push_back(LeadWaypoint{});
  h.Validate(key + ".hand");
}

void RecordedShape::Validate(const std::string& key) const {
  for (std::size_t i = 0; i < timeline.rows.size(); ++i) {
    const RecordedRow& r = timeline.rows[i];
    const bool finite =
        std::isfinite(r.t_s) && r.wrench_W.force_N.allFinite() && r.wrench_W.torque_Nm.allFinite();
    if (!finite || r.t_s < 0 || (i > 0 && !(r.t_s > timeline.rows[i - 1].t_s))) {
      throw InputError(timeline.file, r.line, key,
                       "row " + std::to_string(i) +
                           ": times must be finite, >= 0 and increasing, wrenches finite");
    }
  }
}

}  // namespace clever::op
