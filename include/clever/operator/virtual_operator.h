#pragma once
/// The scripted virtual operator: "a worker's hand on the gripper". Plays a Timeline of wrench
/// segments, adds optional tremor, and returns each physics tick the wrench the hand applies at the
/// TCP: a force in W and a moment in W about the TCP (the simulation adapter moves it to the body's
/// centre of mass for xfrc_applied).
///
/// Times are converted to integer tick ranges once, at construction (round to nearest tick); Step()
/// compares ticks only. Segment i is active on ticks [start_tick(i), end_tick(i)). Overlapping
/// segments add. Frames use the current observation (the Tool frame follows the TCP orientation,
/// the Platform frame the platform yaw); lead segments react to the observation of reaction_delay
/// ticks ago. Tremor is drawn every tick (so its sequence does not depend on the script) and added
/// on ticks where at least one segment is active (the hand is on the gripper).
#include <cstdint>
#include <optional>
#include <vector>

#include "clever/core/types.h"
#include "clever/operator/lead_hand.h"
#include "clever/operator/observation.h"
#include "clever/operator/observation_delay_line.h"
#include "clever/operator/segment.h"
#include "clever/operator/sideways_worker.h"
#include "clever/operator/tremor.h"

namespace clever::op {

class VirtualOperator {
 public:
  struct Params {
    Timeline timeline;
    Tremor::Params tremor;
    double dt_s = 0.001;  ///< Physics tick period, > 0.
    /// Throws clever::InputError with the field name and the bound: the timeline's own checks, plus
    /// each segment at least one tick long, sine frequencies below half the tick rate, zigzag
    /// patterns that fit their segment.
    void Validate() const;
  };

  /// Validates `params`. Tremor draws from Rng(seed, "tremor").
  VirtualOperator(const Params& params, std::uint64_t seed);

  /// Call once per physics tick, ticks consecutive (the first may be any; a gap throws
  /// clever::RunError). Returns the hand's wrench: force_N in W, torque_Nm = moment in W about the
  /// TCP.
  Wrench Step(std::int64_t tick, const Observation& obs);

  /// Replaces the wrench the last Step() returned by `hand_W` (force in W, moment in W about the
  /// TCP), e.g. with a caller's own operator model (RunOptions::on_operator): last_wrench_W() and
  /// last_wrench_P() report it, and active() is also true while it is not zero. The segments' own
  /// state (leads, workers, tremor) is untouched.
  void ReplaceLast(const Wrench& hand_W, const Observation& obs);

  /// The last returned wrench (W, about the TCP); zero before the first Step().
  [[nodiscard]] const Wrench& last_wrench_W() const { return last_W_; }
  /// The same wrench expressed in the platform frame P (rotated by the platform yaw), still about
  /// the TCP: the op_* log columns.
  [[nodiscard]] const Wrench& last_wrench_P() const { return last_P_; }

  /// Indices into timeline.segments of the segments active in the last Step(), ascending.
  [[nodiscard]] const std::vector<std::size_t>& active_segments() const { return active_; }
  [[nodiscard]] bool active() const { return !active_.empty() || replaced_active_; }
  /// The phase code (SidewaysWorker::phase_code) of the last active `sideways` segment's worker in
  /// the last Step(); -1 when none is active.
  [[nodiscard]] int sideways_phase() const;

  /// Whether every lead segment of the timeline has reached its final target (false if there is
  /// none).
  [[nodiscard]] bool lead_done() const;
  /// Whether lead segment `segment` has reached its final target (false for other shapes).
  [[nodiscard]] bool lead_done(std::size_t segment) const;

  /// The tick range of segment `segment`: [start_tick, end_tick).
  [[nodiscard]] std::int64_t start_tick(std::size_t segment) const {
    return compiled_.at(segment).start_tick;
  }
  [[nodiscard]] std::int64_t end_tick(std::size_t segment) const {
    return compiled_.at(segment).end_tick;
  }
  /// The first tick after every segment has ended (0 for an empty timeline).
  [[nodiscard]] std::int64_t end_tick() const;

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  struct Compiled {
    std::int64_t start_tick = 0;
    std::int64_t end_tick = 0;  // exclusive
    std::int64_t delay_ticks = 0;
    // zigzag
    std::int64_t rise_ticks = 0, hold_ticks = 0, pause_ticks = 0, pattern_ticks = 0;
    std::optional<LeadHand> lead;
    std::optional<SidewaysWorker> sideways;
    bool recorded = false;
    std::vector<std::int64_t> row_ticks;  ///< recorded: each row's first tick
  };

  Wrench Evaluate(std::size_t i, std::int64_t tick, const Observation& obs);

  Params params_;
  std::vector<Compiled> compiled_;
  ObservationDelayLine seen_;
  Tremor tremor_;
  Wrench last_W_;
  Wrench last_P_;
  std::vector<std::size_t> active_;
  bool replaced_active_ = false;  ///< ReplaceLast() gave a non-zero wrench for this tick
};

}  // namespace clever::op
