#pragma once
/// The ground truth of a hand-over (`handover:`), every physics step: the support the worker's
/// hand really gives (its vertical force on the object, operator/object_hand.h, over the object's
/// weight, averaged over the last control period as the skill averages its readings: the "true
/// support" below, tremor and shaking included) against what the robot decided, and whether the
/// object was dropped.
///   - A premature release: the release command came while the true support was below
///     kPrematureFraction (the state machine's full_off_fraction, 0.90).
///   - A release above full: the true support above kAboveFullFraction (1.15, the state machine's
///     full_max_off_fraction) at the release (a worker pushing the object up as it is let go).
///   - Sustained full support: the true support in [kFullOnFraction, kFullMaxFraction]
///     (0.95-1.10, the state machine's band) without a break, while the skill can still release
///     (waiting or confirming); the release delay is the release time minus the start of the run
///     of it that the release fell in.
///   - A drop: after the release, the object more than `handover.drop_fall_m` below its height at
///     the release; while the gripper holds it, the object moving more than `handover.slip_m`
///     relative to the TCP from where it was at the hand-over's start is a slip in the gripper.
///     Each with its time and cause (DropCause); the first one counts.
/// Reads the simulation (truth), never decides anything for the robot.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "clever/operator/object_hand.h"
#include "clever/runner/handover_coordinator.h"
#include "clever/sim/clever_sim.h"

namespace clever::runner {

/// Why an object was dropped; the numbers are the `handover_drop_cause` metric.
enum class DropCause {
  kNone = 0,
  kFellAfterRelease = 1,  ///< released, the hand (if any) still gripping: it did not hold it
  /// the object slipped out of the worker's hand after the release, or sank in a grip weaker
  /// than its weight
  kWorkerGripTooWeak = 2,
  kWorkerLetGo = 3,         ///< the worker let go after the release
  kSlippedInGripper = 4,    ///< moved in the gripper while the robot held it
  kReleasedWithNoHand = 5,  ///< released with no worker's hand on it
  /// the worker's own lift fell below kPrematureFraction after the release, before it noticed it
  /// (a hesitation as the gripper opened)
  kWorkerLoweredAfterRelease = 6,
};
const char* ToString(DropCause cause);

class HandoverWatch {
 public:
  static constexpr double kPrematureFraction = 0.90;
  static constexpr double kFullOnFraction = 0.95;
  static constexpr double kFullMaxFraction = 1.10;
  static constexpr double kAboveFullFraction = 1.15;

  /// `hand` may be null (no virtual worker). Both must outlive the watch. `period_ticks`: the
  /// control period, the true support's averaging window.
  HandoverWatch(const scenario::HandoverSettings& hs, const sim::CleverSim& sim,
                const HandoverCoordinator& coordinator, const op::ObjectHand* hand,
                std::int64_t period_ticks);
  /// After every physics step, with the tick of the new instant.
  void OnStep(const sim::CleverSim& sim, std::int64_t tick);
  void AddMetrics(std::map<std::string, double>& metrics) const;

  [[nodiscard]] bool dropped() const { return drop_cause_ != DropCause::kNone; }
  /// The cause: as detected, except that a fall after the release first seen while the hand
  /// still gripped counts as the worker's grip (2) when the hand later slipped.
  [[nodiscard]] DropCause drop_cause() const;

 private:
  void Drop(DropCause cause, std::int64_t tick);

  const scenario::HandoverSettings& hs_;
  const HandoverCoordinator& coordinator_;
  const op::ObjectHand* hand_;
  int body_ = -1;
  double dt_s_ = 0.001;
  double weight_N_ = 0.0;
  std::vector<double> lift_N_;  ///< ring buffer of the hand's vertical force, one period
  double lift_sum_N_ = 0.0;
  std::size_t lift_next_ = 0;
  double support_ = 0.0;  ///< the true support of the last period
  bool lowered_after_release_ = false;
  bool anchored_ = false;
  Eigen::Vector3d p_T_start_ = Eigen::Vector3d::Zero();  ///< object in the TCP frame at the start
  double hold_slip_max_m_ = 0.0;
  std::int64_t full_since_tick_ = -1;
  double full_max_unreleased_s_ = 0.0;  ///< the longest sustained full support without a release
  bool release_seen_ = false;
  double support_at_release_ = -1.0, intended_at_release_ = -1.0, release_delay_s_ = -1.0;
  double z_release_m_ = 0.0, fall_after_release_m_ = 0.0;
  DropCause drop_cause_ = DropCause::kNone;
  std::int64_t drop_tick_ = -1;
};

}  // namespace clever::runner
