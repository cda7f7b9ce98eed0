#pragma once
/// The worker of the zigzag experiment (section 4.7): closed loop toward a sideways displacement of
/// the platform, producing the force/torque pattern the robot's mode needs. See SidewaysShape for
/// the strategies.
#include <cstdint>
#include <string>

#include "clever/operator/observation.h"
#include "clever/operator/segment.h"

namespace clever::op {

class SidewaysWorker {
 public:
  /// Validates `shape` (key "sideways"). `dt_s` is the tick period.
  SidewaysWorker(const SidewaysShape& shape, double dt_s);

  /// The hand's wrench in W (moment about the TCP) reacting to what the worker saw (delayed
  /// observation).
  Wrench Step(const Observation& seen);

  [[nodiscard]] bool done() const { return phase_ == Phase::kDone; }
  /// The phase, for logs: "turn_out", "stroke", "turn_back", "diagonal", "back", "done".
  [[nodiscard]] const char* phase_name() const;
  /// Lateral displacement of the platform so far, in the start frame (left +), as the worker sees
  /// it.
  [[nodiscard]] double lateral_m() const { return lateral_m_; }
  [[nodiscard]] int cycles() const { return cycles_; }

 private:
  enum class Phase { kStart, kTurnOut, kStroke, kTurnBack, kDiagonal, kBack, kDone };
  void Enter(Phase p, const Observation& seen);
  [[nodiscard]] Wrench Pull(const Observation& seen) const;
  [[nodiscard]] Wrench Symbol(const Observation& seen, double sigma) const;
  [[nodiscard]] bool Reached(const Observation& seen) const;
  [[nodiscard]] bool GoalMet(double heading_error_rad) const;

  SidewaysShape shape_;
  double dt_s_;
  Phase phase_ = Phase::kStart;
  std::int64_t phase_ticks_ = 0;
  Pose2 p0_W_;
  double lateral_m_ = 0.0;
  double target_heading_rad_ = 0.0;  ///< shunting: heading the current turn goes to
  double stroke_sign_ = 1.0;         ///< classic: forward (+1) or back (-1) diagonal next
  Eigen::Vector3d target_W_ = Eigen::Vector3d::Zero();
  double target_yaw_rad_ = 0.0;
  int cycles_ = 0;
};

}  // namespace clever::op
