#pragma once
/// The safe hand-over of the paper's section 6 (PAPER_NOTES.md): present the object, wait until the
/// worker carries its full weight, hold that for a confirmation period, only then open the gripper,
/// then retract. A pure, tick-driven state machine: MuJoCo-free, no runner; a `Skill` wraps it.
///
/// The supported fraction. The object hangs in the gripper below the F/T sensor and the worker's
/// hand acts on the object, so the sensor sees the gripper + object weight minus what the hand
/// lifts. With the calibrated gripper + object model (calibration/payload_model.h: bias, combined
/// mass m and centre of gravity c_S) the hand's wrench on the gripper subtree is minus the external
/// part of the reading:
///     (F_hand_S, M_hand_S) = -ExternalWrench_S(model, R_WS, reading_S)   (moment about S's origin)
///     F_hand_W = R_WS F_hand_S
///     supported fraction s = F_hand_W.z / (m_object g)
/// so s = 0 with no hand, 1 when the hand carries exactly the object's weight, above 1 when it
/// pushes the object up. The moment the hand exerts about the object's own centre of gravity
/// c_object_S, M_hand_S - c_object_S x F_hand_S, is zero for a lift through the object's centre;
/// together with the horizontal force |F_hand_W.xy| it tells a push from a lift.
///
/// Filtering. Sample() is called after every physics step (1 kHz); Step() at every control tick
/// (4 Hz) uses the mean of the samples since the previous Step() (the reading and R_WS are averaged
/// separately: the payload model is linear in R_WS, so the mean reading minus the model at the
/// mean R_WS is the mean external wrench exactly; the rotation into W uses the rotation nearest to
/// the mean R_WS, exact while the wrist stands still as it does while waiting). This boxcar over
/// one 250 ms period is the decimation filter of the 4 Hz loop: the F/T noise shrinks by
/// sqrt(250) (0.5 N sd per sample -> 0.03 N), hand tremor at 8-12 Hz is attenuated to about 13 %
/// (|sinc| of a 0.25 s box at 10 Hz: 0.127) and the lag is half a period (125 ms); a further
/// low-pass would only add lag against the 1 s release budget. With no samples, Step() uses the
/// reading of its input. "Full support" has hysteresis: it begins when s rises into
/// [full_on_fraction, full_max_on_fraction] and ends when s falls below full_off_fraction or rises
/// above full_max_off_fraction, so a tremor within the band neither ends the confirmation nor
/// repeats the two pulses.
///
/// States and the `mode` column of the trajectory (0-3 are the runner's, mobile_manipulator.h and
/// scenarios/README.md; 10-17 are the hand-over's; an idle hand-over logs nothing of its own):
///   present   10  the caller moves the arm to the hand-over pose (its goal is the caller's) until
///                 input.at_handover_pose; present_timeout_s -> timed out
///   wait      11  for the worker: tone rising with s; full support -> confirm; no support above
///                 touch_fraction within approach_timeout_s -> timed out (no worker); support that
///                 rose above touch_fraction and fell below zero_fraction for walk_away_s ->
///                 aborted (walked away); no release within support_timeout_s -> timed out
///   confirm   12  full support held: two pulses on entry, then silence; full for confirmation_s
///                 (whole control periods), settled, and this period's support inside the band
///                 full support begins in ([full_on_fraction, full_max_on_fraction]: the
///                 hysteresis keeps a confirmation through a dip, never releases in one) ->
///                 release; full support lost -> wait.
///                 Settled: the hand's lift changed by at most max_support_rate_N_per_s over the
///                 last control period (period mean against the one before). A worker still
///                 ramping through the band would go on pushing the released object up (or
///                 letting it sink) until it reacts; the robot keeps confirming until the lift
///                 settles or leaves the band.
///   release   13  gripper open until input.gripper_open (or release_timeout_s: retract anyway)
///   retract   14  the caller moves the arm away until input.at_retract_pose (or retract_timeout_s)
///   done      15  finished, the object handed over
///   timed out 16  finished, the object kept: gripper held closed, arm held
///   aborted   17  finished, the object kept: a push (horizontal force above max_horizontal_force_N
///                 or a moment about the object's centre above max_moment_Nm, in present, wait or
///                 confirm), the worker walked away, an invalid object model, or Abort()
/// (support_timeout_s also ends a confirmation that stays full but never settles: timed out.)
/// The gripper command is kOpen only in release, retract and done: the object is never released in
/// any other state.
///
/// Timing: ticks are integer physics ticks (t = tick dt_s); durations are compared as tick counts.
/// Release comes at the first control tick at which full support has been seen at every control
/// tick for confirmation_s. After a step of the true support to full between ticks k and k+1, the
/// period mean at k+2 is full (at k+1 only if the step came within 5 % of a period after k), so
/// the gripper is commanded open at k+2 + confirmation ticks: less than 2 periods + confirmation_s
/// = 1.0 s with the defaults (handover_test's 60 seeded steps, 0.5-10 kg: 0.72 to 0.98 s).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>

#include "clever/calibration/payload_model.h"
#include "clever/core/types.h"

namespace clever::skills {

enum class HandoverPhase {
  kIdle,
  kPresent,
  kWait,
  kConfirm,
  kRelease,
  kRetract,
  kDone,
  kTimedOut,
  kAborted
};

/// The trajectory's `mode` values of the hand-over phases (see the file comment). kIdle: 0 (the
/// runner logs its own mode while the hand-over is idle).
constexpr int kModeHandoverPresent = 10;
constexpr int kModeHandoverWait = 11;
constexpr int kModeHandoverConfirm = 12;
constexpr int kModeHandoverRelease = 13;
constexpr int kModeHandoverRetract = 14;
constexpr int kModeHandoverDone = 15;
constexpr int kModeHandoverTimedOut = 16;
constexpr int kModeHandoverAborted = 17;
int ModeOf(HandoverPhase phase);

/// What the arm should do; the poses themselves are the caller's.
enum class HandoverArmCommand { kHold, kToHandoverPose, kToRetractPose };
enum class HandoverGripperCommand { kHold, kOpen };
/// What the tone should say this period (audio/tone_mapping.h turns it into sound): silence, a
/// pitch rising with the supported fraction, or the two short pulses of full support (on the tick
/// that full support begins).
enum class HandoverTone { kSilent, kPitch, kFullSupportPulses };

enum class HandoverResult { kNone, kReleased, kTimedOut, kAborted };
enum class HandoverCause {
  kNone,
  kFullSupportConfirmed,  ///< released
  kPresentTimeout,        ///< timed out: the hand-over pose was not reached
  kNoWorker,              ///< timed out: support never rose above touch_fraction
  kSupportNotFull,        ///< timed out: support not full and confirmed within support_timeout_s
  kWorkerWalkedAway,      ///< aborted: support back to zero after having risen
  kHorizontalPush,        ///< aborted
  kMomentPush,            ///< aborted
  kInvalidModel,          ///< aborted: the object model cannot give a supported fraction
  kExternalAbort,         ///< aborted by Abort()
  /// timed out: full support that never settled (max_support_rate_N_per_s) within
  /// support_timeout_s
  kSupportNotSettled
};

const char* ToString(HandoverPhase phase);    ///< "idle", "present", "wait", ..., "timed out"
const char* ToString(HandoverResult result);  ///< "none", "released", "timed out", "aborted"
const char* ToString(HandoverCause cause);    ///< "none", "full support confirmed", ...

/// Decided once: at the release command (kReleased) or on entering timed out / aborted.
struct HandoverOutcome {
  HandoverResult result = HandoverResult::kNone;
  HandoverCause cause = HandoverCause::kNone;
  std::int64_t tick = -1;
  double t_s = 0.0;
  std::string message;  ///< the cause with its figures, e.g. "horizontal force 41.2 N > 30 N"
};

/// The object in the gripper, as calibrated: its mass, and its centre of gravity in S (where a
/// pure lift acts).
struct HandoverObject {
  double mass_kg = 0.0;
  Eigen::Vector3d com_S_m = Eigen::Vector3d::Zero();
};

/// The object as the difference of two calibrations: the gripper alone (before the grasp) and the
/// gripper with the object (the mass-only re-calibration after it). mass = m_go - m_g, com =
/// (m_go c_go - m_g c_g) / mass (com zero when mass <= 0).
HandoverObject ObjectFromCalibrations(const calibration::PayloadParams& gripper_only,
                                      const calibration::PayloadParams& gripper_and_object);

struct SupportEstimate {
  double supported_fraction = 0.0;                          ///< F_hand_W.z / (m_object g)
  Eigen::Vector3d F_hand_W_N = Eigen::Vector3d::Zero();     ///< the hand's force on the object, W
  double horizontal_force_N = 0.0;                          ///< |F_hand_W.xy|
  Eigen::Vector3d M_object_S_Nm = Eigen::Vector3d::Zero();  ///< hand's moment about the object's c
  bool valid = false;  ///< false when the object mass is not finite and > 0 (then all zero)
};

/// The estimate of the file comment from one (or a mean) reading. `model`: gripper + object.
SupportEstimate EstimateSupport(const calibration::PayloadParams& model,
                                const HandoverObject& object, const Eigen::Matrix3d& R_WS,
                                const Wrench& reading_S);

struct HandoverParams {
  double dt_s = 0.001;  ///< physics tick period
  double f_c_hz = 4.0;  ///< control rate at which Step() is called
  /// Full support: the paper's "full weight", less the 5 % that calibration error (a few % of the
  /// mass, PAPER_NOTES section 3) and the period-mean tremor leave.
  double full_on_fraction = 0.95;
  /// Full support ends below this: 5 % of hysteresis, the period-mean residual of 2 N of 10 Hz
  /// tremor on the lightest (0.5 kg) object: 2 N x 0.127 / 4.9 N = 5.2 % (handover_test).
  double full_off_fraction = 0.90;
  /// Pushing the object up by more than this is not "full" but "lift less" (the tone goes above
  /// the pulse level): released while pushed up 10 %+ the object would jump.
  double full_max_on_fraction = 1.10;
  double full_max_off_fraction = 1.15;
  /// The paper's "short period": 0.5 s (2 periods at 4 Hz) keeps the release within 1 s of
  /// sustained full support; long enough for a worker to hear the pulses and keep lifting.
  /// Rounded up to whole control periods. Bounds [0.25, 3] s.
  double confirmation_s = 0.5;
  /// A hand on the object: a worker touching it lifts more than this. Tone on above tone_on.
  double touch_fraction = 0.10;
  /// "Back to zero": below this (5 %: noise and a resting touch) the worker has let go.
  double zero_fraction = 0.05;
  double tone_on_fraction = 0.05;
  /// Let go for this long after having held: walked away (a hesitating worker re-grips sooner).
  double walk_away_s = 2.0;
  /// No hand within this after the object is presented: no worker.
  double approach_timeout_s = 30.0;
  /// No release within this after the object is presented.
  double support_timeout_s = 60.0;
  double present_timeout_s = 30.0;
  /// The gripper opens in about 0.5 s; after this the arm retracts anyway.
  double release_timeout_s = 3.0;
  double retract_timeout_s = 30.0;
  /// Settled support (confirm): at most this change of the hand's vertical force per second over
  /// the last control period. 15 N/s moves the hand's force by about 5 N (half a kilogram) over a
  /// reaction time of 0.35 s, the slowest of the virtual worker's (operator/object_hand.h); a
  /// 10 kg release while the lift still rose by 21 N/s let the block rise 6 cm and sink 3.7 cm in
  /// the worker's hand (the handover_10kg sweep, docs/skills.md). Tremor leaves far less in the
  /// period means: 2 N of 10 Hz moves them by 0.25 N.
  double max_support_rate_N_per_s = 15.0;
  /// A push, not a lift: a hand steadying an object pushes sideways by 10-15 N; a shove of the arm
  /// (through the object) is larger. On the period mean, so a shake averages out.
  double max_horizontal_force_N = 30.0;
  /// A lift of a 10 kg object up to 5 cm off its centre of gravity gives 98 N x 0.05 m = 4.9 N m.
  double max_moment_Nm = 6.0;

  /// Throws InputError naming the field, its value and the bound.
  void Validate() const;
  [[nodiscard]] std::int64_t control_period_ticks() const;  ///< round(1 / (f_c_hz dt_s))
  /// ceil(confirmation_s f_c_hz) control periods, in ticks.
  [[nodiscard]] std::int64_t confirmation_ticks() const;
};

/// Per physics tick (after the step): the sensor's orientation in W and the F/T reading in S.
struct HandoverSample {
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Wrench reading_S;
};

/// Per control tick.
struct HandoverInput {
  std::int64_t tick = 0;
  /// The latest reading, used when no Sample() came since the previous Step().
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Wrench reading_S;
  calibration::PayloadParams model;  ///< calibrated gripper + object
  HandoverObject object;             ///< the object's calibrated mass and centre of gravity
  bool at_handover_pose = false;     ///< the arm has reached the caller's hand-over pose
  bool gripper_open = false;         ///< the gripper has opened (after a kOpen command)
  bool at_retract_pose = false;      ///< the arm has reached the caller's retract pose
};

struct HandoverOutput {
  HandoverPhase phase = HandoverPhase::kIdle;
  int mode = 0;                     ///< ModeOf(phase)
  double supported_fraction = 0.0;  ///< of this period (0 when idle or after the release)
  bool full_support = false;        ///< the hysteresis state
  HandoverArmCommand arm = HandoverArmCommand::kHold;
  HandoverGripperCommand gripper = HandoverGripperCommand::kHold;
  HandoverTone tone = HandoverTone::kSilent;
  SupportEstimate estimate;  ///< this period's
  HandoverOutcome outcome;   ///< result kNone until decided
};

enum class HandoverStartStatus { kStarted, kAlreadyActive };

class HandoverSkill {
 public:
  /// The mutable memory, exposed for logging and tests.
  struct State {
    HandoverPhase phase = HandoverPhase::kIdle;
    std::int64_t phase_tick = 0;       ///< tick at which the phase began
    std::int64_t wait_tick = 0;        ///< tick at which the object was first presented (wait)
    std::int64_t confirm_tick = 0;     ///< first tick of the current full-support run
    std::int64_t low_since_tick = -1;  ///< first tick of the current run below zero_fraction
    bool touched = false;              ///< support rose above touch_fraction since presenting
    bool full = false;                 ///< hysteresis state of full support
    double max_fraction = 0.0;         ///< since presenting
    /// The previous period's hand lift F_hand_W.z (N) while waiting or confirming; NaN: none.
    double prev_lift_N = std::numeric_limits<double>::quiet_NaN();
    double lift_rate_N_per_s = 0.0;  ///< this period's change of it, per second (0 without one)
    long held_periods = 0;  ///< confirm ticks that were due but held (not settled or off band)
    HandoverOutcome outcome;
    // The current period's samples.
    Eigen::Matrix3d sum_R_WS = Eigen::Matrix3d::Zero();
    Eigen::Vector3d sum_force_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum_torque_Nm = Eigen::Vector3d::Zero();
    long samples = 0;
  };

  /// Throws InputError on bad params.
  explicit HandoverSkill(const HandoverParams& params);

  /// Begins presenting at the control tick `tick`. Refused (status) while active.
  [[nodiscard]] HandoverStartStatus Start(std::int64_t tick);
  /// One physics-tick reading, averaged into the current period. Never throws.
  void Sample(const HandoverSample& sample);
  /// One control tick. Never throws.
  HandoverOutput Step(const HandoverInput& in);
  /// Ends an active hand-over before the release as aborted (the object kept). After the release
  /// (or when idle or finished) it does nothing. Never throws.
  void Abort(std::int64_t tick, const std::string& why);

  [[nodiscard]] bool active() const;    ///< started and not finished
  [[nodiscard]] bool finished() const;  ///< done, timed out or aborted
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const HandoverParams& params() const { return params_; }

 private:
  void Enter(HandoverPhase phase, std::int64_t tick);
  void Finish(HandoverPhase phase, HandoverResult result, HandoverCause cause, std::int64_t tick,
              const std::string& message);
  SupportEstimate PeriodEstimate(const HandoverInput& in);
  void UpdateFull(double fraction);

  HandoverParams params_;
  std::int64_t confirmation_ticks_ = 0;
  std::int64_t walk_away_ticks_ = 0, approach_ticks_ = 0, support_ticks_ = 0;
  std::int64_t present_ticks_ = 0, release_ticks_ = 0, retract_ticks_ = 0;
  State state_;
};

}  // namespace clever::skills
