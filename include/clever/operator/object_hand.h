#pragma once
/// The worker's hand of a hand-over (paper section 6): it grips the OBJECT the robot presents (not
/// the gripper) and returns, each physics tick, the wrench it applies at the object's centre of
/// mass (force in W, moment in W about the centre of mass: xfrc_applied of the object's body).
///
/// The hand is two loops, as a human arm is:
///   - intrinsic impedance (muscle and tendon stiffness, no delay): a spring-damper from the
///     object's current pose to the hand's set-point, stiffness_N_per_m / damping_Ns_per_m and
///     rot_stiffness_Nm_per_rad / rot_damping_Nms_per_rad;
///   - voluntary control, which sees the world reaction_delay_s late (ObservationDelayLine): the
///     lift, a feed-forward of `fraction(t) m g` up with m the object's mass as the worker feels
///     it, and after the release (noticed reaction_delay_s after the jaws opened) the whole weight
///     and a height correction that integrates the delayed height error at correction_rate_per_s
///     into the set-point (crossover about 2 rad/s against a 0.15 s delay: 0.3 rad of phase lag).
///
/// The lift profile (time u since the grip at grip_at_s): fraction ramps from 0 to
/// target_fraction over ramp_s (a cosine blend); a hesitation (hesitate_at_s >= 0) lowers it to
/// hesitate_fraction over hesitate_drop_s at u = hesitate_at_s, holds it for hesitate_s and ramps
/// back to target_fraction over ramp_s; a let-go (let_go_at_s >= 0) takes the hand off the object
/// at u = let_go_at_s for good (the worker walks away) unless the release was noticed before (then
/// the worker carries the object on). A shake adds a sideways (W y) force of
/// shake_amplitude_N at shake_frequency_hz. Tremor (op::Tremor, seeded) adds to the wrench while
/// the hand grips.
///
/// After the release the hand carries the object on: the set-point moves by carry_W_m (cosine
/// blend over carry_s) from where the object was when the release was noticed. The grip holds
/// the object by friction: while the robot holds the object the hand's force is clamped to
/// grip_strength_N (it cannot push harder than its grip); after the release, a demand above
/// grip_strength_N for slip_s means the object slips out of the hand, which lets go (the object
/// falls: a drop the worker caused).
#include <cstdint>

#include "clever/core/types.h"
#include "clever/operator/observation_delay_line.h"
#include "clever/operator/tremor.h"

namespace clever::op {

enum class HandPhase {
  kAway,      ///< before the grip: no force
  kLifting,   ///< gripping the object the robot still holds
  kCarrying,  ///< the release noticed: the hand carries the object
  kLetGo,     ///< the worker let go (walked away)
  kSlipped,   ///< the object slipped out of a grip too weak for it
};
const char* ToString(HandPhase phase);  ///< "away", "lifting", "carrying", "let go", "slipped"

class ObjectHand {
 public:
  struct Params {
    double dt_s = 0.001;          ///< physics tick period (filled in by the runner)
    double object_mass_kg = 1.0;  ///< the weight the worker feels (filled in by the runner)
    double grip_at_s = 2.0;       ///< run time at which the hand grips the object
    double reaction_delay_s = 0.15;
    double ramp_s = 2.0;
    double target_fraction = 1.0;  ///< of the object's weight, at the end of the ramp
    double hesitate_at_s = -1.0;   ///< after the grip; < 0: no hesitation
    double hesitate_drop_s = 0.2;
    double hesitate_s = 1.0;
    double hesitate_fraction = 0.3;
    double let_go_at_s = -1.0;  ///< after the grip; < 0: never
    double shake_amplitude_N = 0.0;
    double shake_frequency_hz = 2.0;
    double stiffness_N_per_m = 400.0;
    double damping_Ns_per_m = 40.0;
    double rot_stiffness_Nm_per_rad = 2.0;  ///< small: a 0.5 kg block has I of about 3e-4 kg m^2
    double rot_damping_Nms_per_rad = 0.05;  ///< D dt / I well below 1 at 1 ms
    double correction_rate_per_s = 2.0;
    double grip_strength_N = 300.0;
    double slip_s = 0.05;
    Eigen::Vector3d carry_W_m = Eigen::Vector3d(0.3, 0.0, 0.0);
    double carry_s = 2.0;
    Tremor::Params tremor;
    /// Throws clever::InputError naming the field and the bound.
    void Validate() const;
  };

  /// What the hand sees each tick (ground truth): the object's centre-of-mass frame and velocity,
  /// and whether the gripper's jaws have opened.
  struct Seen {
    Transform X_W_com;
    Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();
    Eigen::Vector3d w_W_radps = Eigen::Vector3d::Zero();
    bool jaws_open = false;
  };

  /// Validates `params`. Tremor draws from Rng(seed, "object_hand_tremor").
  ObjectHand(const Params& params, std::uint64_t seed);

  /// Once per physics tick, ticks consecutive. Returns force (W) and moment (W, about the centre
  /// of mass). Never throws after the first tick.
  Wrench Step(std::int64_t tick, const Seen& seen);

  [[nodiscard]] HandPhase phase() const { return phase_; }
  /// The lift the worker intends this tick, as a fraction of the object's weight (0 when away,
  /// let go or slipped; after the release 1). Truth for the hand-over's judge.
  [[nodiscard]] double intended_fraction() const { return fraction_; }
  /// The vertical force (W z) the hand applied in the last Step, N.
  [[nodiscard]] double lift_force_N() const { return last_.force_N.z(); }
  [[nodiscard]] const Wrench& last_wrench_W() const { return last_; }
  [[nodiscard]] std::int64_t slip_tick() const { return slip_tick_; }  ///< -1: none
  [[nodiscard]] std::int64_t release_seen_tick() const { return release_seen_tick_; }
  [[nodiscard]] const Params& params() const { return params_; }
  /// The intended fraction at u_s after the grip while the robot holds the object (the profile).
  [[nodiscard]] double ProfileFraction(double u_s) const;

 private:
  Params params_;
  std::int64_t grip_tick_ = 0, delay_ticks_ = 0, slip_ticks_ = 1, carry_ticks_ = 1;
  ObservationDelayLine seen_;  ///< the object's frame in X_W_tcp, its velocity in v/w_tcp_W
  Tremor tremor_;
  HandPhase phase_ = HandPhase::kAway;
  double fraction_ = 0.0;
  Transform X_set_;  ///< the hand's set-point for the object's centre-of-mass frame
  Eigen::Vector3d carry_from_W_ = Eigen::Vector3d::Zero();
  double z_correction_m_ = 0.0;
  std::int64_t jaws_open_tick_ = -1, release_seen_tick_ = -1, slip_tick_ = -1;
  std::int64_t over_strength_ticks_ = 0;
  Wrench last_;
};

}  // namespace clever::op
