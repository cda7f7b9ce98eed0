#pragma once
/// The ground truth of a hand-over (`handover:`), every physics step: what the worker's hand
/// really did (its intended lift, operator/object_hand.h) against what the robot decided, and
/// whether the object was dropped.
///   - A premature release: the release command came while the worker's intended lift was below
///     kPrematureFraction of the weight (the state machine's full_off_fraction, 0.90).
///   - Sustained full support: the intended lift in [kFullOnFraction, kFullMaxFraction]
///     (0.95-1.10, the state machine's band) without a break; the release delay is the release
///     time minus the start of the run of it that the release fell in.
///   - A drop: after the release, the object more than `handover.drop_fall_m` below its height at
///     the release; while the gripper holds it, the object moving more than `handover.slip_m`
///     relative to the TCP from where it was at the hand-over's start is a slip in the gripper.
///     Each with its time and cause (DropCause); the first one counts.
/// Reads the simulation (truth), never decides anything for the robot.
#include <cstdint>
#include <map>
#include <string>

#include "clever/operator/object_hand.h"
#include "clever/runner/handover_coordinator.h"
#include "clever/sim/clever_sim.h"

namespace clever::runner {

/// Why an object was dropped; the numbers are the `handover_drop_cause` metric.
enum class DropCause {
  kNone = 0,
  kFellAfterRelease = 1,    ///< released, the hand (if any) still gripping: it did not hold it
  kWorkerGripTooWeak = 2,   ///< the object slipped out of the worker's hand after the release
  kWorkerLetGo = 3,         ///< the worker let go after the release
  kSlippedInGripper = 4,    ///< moved in the gripper while the robot held it
  kReleasedWithNoHand = 5,  ///< released with no worker's hand on it
};
const char* ToString(DropCause cause);

class HandoverWatch {
 public:
  static constexpr double kPrematureFraction = 0.90;
  static constexpr double kFullOnFraction = 0.95;
  static constexpr double kFullMaxFraction = 1.10;

  /// `hand` may be null (no virtual worker). Both must outlive the watch.
  HandoverWatch(const scenario::HandoverSettings& hs, const sim::CleverSim& sim,
                const HandoverCoordinator& coordinator, const op::ObjectHand* hand);
  /// After every physics step, with the tick of the new instant.
  void OnStep(const sim::CleverSim& sim, std::int64_t tick);
  void AddMetrics(std::map<std::string, double>& metrics) const;

  [[nodiscard]] bool dropped() const { return drop_cause_ != DropCause::kNone; }
  [[nodiscard]] DropCause drop_cause() const { return drop_cause_; }

 private:
  void Drop(DropCause cause, std::int64_t tick);

  const scenario::HandoverSettings& hs_;
  const HandoverCoordinator& coordinator_;
  const op::ObjectHand* hand_;
  int body_ = -1;
  double dt_s_ = 0.001;
  bool anchored_ = false;
  Eigen::Vector3d p_T_start_ = Eigen::Vector3d::Zero();  ///< object in the TCP frame at the start
  double hold_slip_max_m_ = 0.0;
  std::int64_t full_since_tick_ = -1;
  double full_max_unreleased_s_ = 0.0;  ///< the longest sustained full support without a release
  bool release_seen_ = false;
  double intended_at_release_ = -1.0, lift_at_release_ = -1.0, release_delay_s_ = -1.0;
  double z_release_m_ = 0.0, fall_after_release_m_ = 0.0;
  DropCause drop_cause_ = DropCause::kNone;
  std::int64_t drop_tick_ = -1;
};

}  // namespace clever::runner
