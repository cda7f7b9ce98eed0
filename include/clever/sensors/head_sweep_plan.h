#pragma once
/// The plan of a 3D scan as Clever took it: a 2D laser scanner on the pan/tilt head, swept by one
/// joint of the head (the tilt, "nodding", or the pan) at a constant rate while it takes lines, so
/// that consecutive lines are `step_per_line_rad` apart. MuJoCo-free: it says which joint goal to
/// command at each physics tick and at which ticks to take a line; the line itself is cast by
/// sim::LaserScanner at the state of that tick (the head's real, lagging pose, not the goal).
///
/// Ticks are counted from the start of the sweep, 0-based: at tick i the run loop (1) commands
/// `GoalAtTick_rad(i)` to the joint's position servo, (2) steps the physics once, (3) if
/// `LineAtTick(i)` >= 0 takes that line at the new state (time (i + 1) dt after the start).
/// Everything is in integer ticks so the schedule does not depend on comparing float times.
#include <vector>

#include "clever/core/types.h"

namespace clever::sensors {

class HeadSweepPlan {
 public:
  /// Default figures: a tilt sweep with the head's tilt servo (+ = look down, models/README.md)
  /// over the table of the factory hall, a line every 0.25 deg taken by an LMS 200 at 0.5 deg
  /// resolution (26.7 ms per line: 9.4 deg/s). The rate limit is that of a Directed Perception
  /// PTU-D47/PTU-D46 class pan/tilt unit: "tilt speeds over 60 deg/second" (PTU-D47 User's Manual
  /// v2.14.0, 2007, introduction; pan over 300 deg/s, tilt resolution 0.0129 deg).
  struct Params {
    double start_rad = 0.20;  ///< joint angle of the first line
    double end_rad = 0.55;    ///< joint angle of the last line (either direction)
    double step_per_line_rad = 0.25 * kPi / 180.0;  ///< > 0: 0.25 deg between lines
    double line_period_s = 2.0 / 75.0;           ///< > 0: LaserRangeModel::Params::LinePeriod_s()
    double max_rate_radps = 60.0 * kPi / 180.0;  ///< > 0: 60 deg/s, the PTU's tilt speed
    double joint_min_rad = -0.8;                 ///< the joint's range (tilt in clever_robot.xml)
    double joint_max_rad = 0.8;
    double settle_s = 0.5;  ///< >= dt: hold at start_rad before the first line
    /// Throws clever::InputError naming the field, its value and the bound; a sweep faster than
    /// max_rate_radps is refused with the rate it would need.
    void Validate() const;
  };

  struct Line {
    int tick = 0;           ///< take the line after the step of this tick
    double t_s = 0.0;       ///< (tick + 1) dt: the line's time after the sweep's start
    double goal_rad = 0.0;  ///< the joint goal at that time (the head lags behind it)
  };

  /// Throws clever::InputError for bad params or dt_s <= 0.
  static HeadSweepPlan Create(const Params& params, double dt_s);

  /// The joint goal to command before the step of tick i: start_rad while settling, then a ramp
  /// at rate_radps(), then end_rad. Any i >= 0 is valid.
  [[nodiscard]] double GoalAtTick_rad(int tick) const;
  /// Index of the line to take after the step of tick i, or -1.
  [[nodiscard]] int LineAtTick(int tick) const;
  /// Ticks the sweep lasts: the last line is taken at tick duration_ticks() - 1.
  [[nodiscard]] int duration_ticks() const { return lines_.empty() ? 0 : lines_.back().tick + 1; }
  [[nodiscard]] const std::vector<Line>& lines() const { return lines_; }
  /// Signed joint rate of the ramp (negative when end_rad < start_rad).
  [[nodiscard]] double rate_radps() const { return rate_radps_; }
  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] double dt_s() const { return dt_s_; }

 private:
  [[nodiscard]] double GoalAt_rad(double t_s) const;

  Params params_;
  double dt_s_ = 0.0;
  double rate_radps_ = 0.0;
  std::vector<Line> lines_;
  std::vector<int> line_at_tick_;  ///< per tick, -1 or a line index
};

}  // namespace clever::sensors
