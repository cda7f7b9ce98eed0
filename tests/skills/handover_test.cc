// The hand-over state machine on its own: a simulated wrist (the calibrated gripper + object model
// read back through the payload model, plus the worker's hand force on the object, F/T noise and
// tremor from seeded streams) at 1 kHz, the skill stepped at 4 Hz.
#include "clever/skills/handover.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"

namespace clever::skills {
namespace {

using ::testing::HasSubstr;

// What the worker's hand does at time t: its force on the object in W, and where it acts,
// relative to the object's centre of gravity, in W.
struct Hand {
  Eigen::Vector3d F_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_W_m = Eigen::Vector3d::Zero();
};

// The gripper pointing down: S's z along -W z, S's x along W x.
Eigen::Matrix3d GripperDown() {
  return Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

calibration::PayloadParams Gripper() {
  calibration::PayloadParams g;
  g.f_bias_N = {1.5, -2.0, 3.1};
  g.t_bias_Nm = {0.12, -0.05, 0.08};
  g.mass_kg = 1.4;
  g.com_S_m = {0.0, 0.005, 0.07};
  return g;
}

// Gripper + object of `mass_kg` whose centre of gravity is 0.16 m along S's z (between the
// fingers, below the gripper's).
calibration::PayloadParams WithObject(double mass_kg, HandoverObject* object) {
  calibration::PayloadParams g = Gripper();
  object->mass_kg = mass_kg;
  object->com_S_m = {0.0, 0.0, 0.16};
  calibration::PayloadParams go = g;
  go.mass_kg = g.mass_kg + mass_kg;
  go.com_S_m = (g.mass_kg * g.com_S_m + mass_kg * object->com_S_m) / go.mass_kg;
  return go;
}

// The sensor's reading with the hand's force F_W applied at p_S (in S): the model's reading plus
// the external wrench in the sensor's convention, minus the hand's (payload_model.h).
Wrench Reading(const calibration::PayloadParams& model, const Eigen::Matrix3d& R_WS,
               const Eigen::Vector3d& F_hand_W, const Eigen::Vector3d& p_S) {
  Wrench w = calibration::PredictReading(model, R_WS);
  const Eigen::Vector3d F_S = R_WS.transpose() * F_hand_W;
  w.force_N -= F_S;
  w.torque_Nm -= p_S.cross(F_S);
  return w;
}

struct Trace {
  std::vector<HandoverOutput> outputs;  // one per control tick
  std::vector<std::int64_t> ticks;
  std::vector<double> true_fraction;  // the worker's support at the control tick
  std::int64_t release_tick = -1;     // first control tick with the gripper commanded open
  int pulses = 0;                     // control ticks with the full-support pulses
};

// The runner's loop: physics ticks at dt, Sample() after each, Step() at each control tick. The
// arm is at the hand-over pose from `at_pose_s`, the gripper open 0.5 s after it was commanded
// open, the arm at the retract pose 1 s after the retract began.
class World {
 public:
  explicit World(double object_mass_kg, const HandoverParams& p = {}) : params(p), skill(p) {
    model = WithObject(object_mass_kg, &object);
  }
  HandoverParams params;
  HandoverSkill skill;
  HandoverObject object;
  calibration::PayloadParams model;
  Eigen::Matrix3d R_WS = GripperDown();
  double at_pose_s = 1.0;
  double force_noise_sd_N = 0.5;
  double torque_noise_sd_Nm = 0.02;
  Rng rng{7, "handover_test"};
  std::function<Hand(double)> hand = [](double) { return Hand{}; };

  double TrueFraction(double t_s) const {
    return hand(t_s).F_W_N.z() / (object.mass_kg * kGravity_mps2);
  }

  Trace Run(double duration_s) {
    Trace tr;
    const double dt = params.dt_s;
    const std::int64_t period = params.control_period_ticks();
    const auto end = static_cast<std::int64_t>(std::llround(duration_s / dt));
    EXPECT_EQ(skill.Start(0), HandoverStartStatus::kStarted);
    std::int64_t open_cmd_tick = -1, retract_tick = -1;
    Wrench last;
    for (std::int64_t k = 0; k <= end; ++k) {
      const double t = static_cast<double>(k) * dt;
      if (k > 0) {  // the physics step that led to tick k
        const Hand h = hand(t);
        const Eigen::Vector3d p_S = object.com_S_m + R_WS.transpose() * h.offset_W_m;
        // After the release the object has left: the reading is the gripper's alone.
        last = open_cmd_tick >= 0 && k - open_cmd_tick >= 500
                   ? calibration::PredictReading(Gripper(), R_WS)
                   : Reading(model, R_WS, h.F_W_N, p_S);
        for (int i = 0; i < 3; ++i) {
          last.force_N[i] += rng.Normal(0.0, force_noise_sd_N);
          last.torque_Nm[i] += rng.Normal(0.0, torque_noise_sd_Nm);
        }
        skill.Sample({R_WS, last});
      }
      if (k % period != 0) continue;
      HandoverInput in;
      in.tick = k;
      in.R_WS = R_WS;
      in.reading_S = last;
      in.model = model;
      in.object = object;
      in.at_handover_pose = t >= at_pose_s;
      in.gripper_open = open_cmd_tick >= 0 && k - open_cmd_tick >= 500;
      in.at_retract_pose = retract_tick >= 0 && k - retract_tick >= 1000;
      const HandoverOutput out = skill.Step(in);
      if (out.gripper == HandoverGripperCommand::kOpen && open_cmd_tick < 0) {
        open_cmd_tick = k;
        tr.release_tick = k;
      }
      if (out.arm == HandoverArmCommand::kToRetractPose && retract_tick < 0) retract_tick = k;
      if (out.tone == HandoverTone::kFullSupportPulses) ++tr.pulses;
      tr.outputs.push_back(out);
      tr.ticks.push_back(k);
      tr.true_fraction.push_back(TrueFraction(t));
      if (skill.finished()) break;
    }
    return tr;
  }
};

Hand Lift(double fraction, double mass_kg) {
  Hand h;
  h.F_W_N.z() = fraction * mass_kg * kGravity_mps2;
  return h;
}

// A worker who lifts along a ramp from `start_s` over `ramp_s` up to `level`, then holds.
std::function<Hand(double)> Ramp(double mass_kg, double start_s, double ramp_s, double level) {
  return [=](double t) {
    const double s = std::clamp((t - start_s) / ramp_s, 0.0, 1.0) * level;
    return Lift(s, mass_kg);
  };
}

// The first time from which the true support stays >= `level` (tick resolution).
double SustainedFrom_s(const World& w, double level, double until_s) {
  double from = -1.0;
  for (double t = 0.0; t <= until_s; t += w.params.dt_s) {
    if (w.TrueFraction(t) >= level) {
      if (from < 0) from = t;
    } else {
      from = -1.0;
    }
  }
  return from;
}

TEST(HandoverTest, ReleasesOnlyAfterFullSupportIsHeldForTheConfirmationPeriod) {
  World w(5.0);
  w.hand = Ramp(5.0, 2.0, 3.0, 1.0);
  const Trace tr = w.Run(20.0);
  ASSERT_GE(tr.release_tick, 0);
  const HandoverOutcome& o = w.skill.state().outcome;
  EXPECT_EQ(o.result, HandoverResult::kReleased);
  EXPECT_EQ(o.cause, HandoverCause::kFullSupportConfirmed);
  EXPECT_EQ(w.skill.state().phase, HandoverPhase::kDone);
  // The phases in order: present, wait, confirm, release, retract, done; never aborted.
  std::vector<HandoverPhase> seen;
  for (const auto& out : tr.outputs)
    if (seen.empty() || seen.back() != out.phase) seen.push_back(out.phase);
  EXPECT_EQ(seen, (std::vector<HandoverPhase>{HandoverPhase::kPresent, HandoverPhase::kWait,
                                              HandoverPhase::kConfirm, HandoverPhase::kRelease,
                                              HandoverPhase::kRetract, HandoverPhase::kDone}));
  // At every control tick of the confirmation before the release the worker truly held >= 95 %,
  // and at least confirmation_s of it.
  std::int64_t confirm_from = -1;
  for (std::size_t i = 0; i < tr.outputs.size(); ++i) {
    if (tr.outputs[i].phase == HandoverPhase::kConfirm) {
      if (confirm_from < 0) confirm_from = tr.ticks[i];
      EXPECT_GE(tr.true_fraction[i], 0.95) << "t = " << tr.ticks[i] * 1e-3;
    }
    if (tr.ticks[i] < tr.release_tick) {
      EXPECT_EQ(tr.outputs[i].gripper, HandoverGripperCommand::kHold);
    }
  }
  EXPECT_EQ(tr.release_tick - confirm_from, w.params.confirmation_ticks());
  const double full_from = SustainedFrom_s(w, 0.95, 20.0);  // 2 + 0.95 x 3 = 4.85 s
  const double delay_s = static_cast<double>(tr.release_tick) * 1e-3 - full_from;
  std::printf("ramp 0 -> 1 over 3 s, 5 kg: release %.3f s after the true support reached 95 %%\n",
              delay_s);
  EXPECT_GT(delay_s, w.params.confirmation_s - 0.25);
  EXPECT_LT(delay_s, 1.0);
  EXPECT_EQ(tr.pulses, 1);
  EXPECT_DOUBLE_EQ(o.t_s, static_cast<double>(tr.release_tick) * 1e-3);
}

TEST(HandoverTest, ReleasesWithinOneSecondOfASustainedStepToFullSupport) {
  // A fixed-seed sweep: masses 0.5 to 10 kg, steps to 0.95-1.08 of the weight at any phase of the
  // control period.
  Rng pick(11, "handover_step_sweep");
  double worst_s = 0.0, best_s = 10.0;
  for (int trial = 0; trial < 60; ++trial) {
    const double mass = pick.Uniform(0.5, 10.0);
    const double step_s = pick.Uniform(2.0, 4.0);
    const double level = pick.Uniform(0.97, 1.08);
    World w(mass);
    w.hand = [=](double t) { return Lift(t >= step_s ? level : 0.0, mass); };
    const Trace tr = w.Run(15.0);
    ASSERT_GE(tr.release_tick, 0) << "trial " << trial << " mass " << mass << " step " << step_s
                                  << " level " << level;
    const double delay_s = static_cast<double>(tr.release_tick) * 1e-3 - step_s;
    worst_s = std::max(worst_s, delay_s);
    best_s = std::min(best_s, delay_s);
    EXPECT_LT(delay_s, 1.0) << "trial " << trial << " mass " << mass << " step " << step_s;
    EXPECT_GE(delay_s, w.params.confirmation_s) << "trial " << trial;
  }
  std::printf("60 steps to full support: release %.3f to %.3f s after the step\n", best_s, worst_s);
}

TEST(HandoverTest, NeverReleasesWhenTheWorkerLiftsTooLittle) {
  for (const double level : {0.5, 0.85, 0.92}) {
    HandoverParams p;
    p.support_timeout_s = 20.0;
    World w(8.0, p);
    w.hand = Ramp(8.0, 2.0, 2.0, level);
    const Trace tr = w.Run(40.0);
    EXPECT_EQ(tr.release_tick, -1) << level;
    EXPECT_EQ(tr.pulses, 0) << level;
    const HandoverOutcome& o = w.skill.state().outcome;
    EXPECT_EQ(w.skill.state().phase, HandoverPhase::kTimedOut) << level;
    EXPECT_EQ(o.cause, HandoverCause::kSupportNotFull);
    // Presented at 1 s (the first control tick at the pose), timed out support_timeout_s later.
    EXPECT_NEAR(o.t_s, 21.0, 1e-9);
    EXPECT_THAT(o.message, HasSubstr("support not full within 20 s"));
    for (const auto& out : tr.outputs) EXPECT_EQ(out.gripper, HandoverGripperCommand::kHold);
  }
}

TEST(HandoverTest, LettingGoDuringTheConfirmationGoesBackToWaitingAndKeepsHolding) {
  // Full at 3 s, lets go to 40 % at 3.5 s (within the confirmation), lifts fully again at 6 s.
  World w(4.0);
  w.hand = [](double t) {
    const double s = t < 3.0 ? 0.0 : t < 3.5 ? 1.0 : t < 6.0 ? 0.4 : 1.0;
    return Lift(s, 4.0);
  };
  const Trace tr = w.Run(20.0);
  bool went_back = false;
  for (std::size_t i = 1; i < tr.outputs.size(); ++i) {
    if (tr.outputs[i - 1].phase == HandoverPhase::kConfirm &&
        tr.outputs[i].phase == HandoverPhase::kWait) {
      went_back = true;
      EXPECT_EQ(tr.outputs[i].gripper, HandoverGripperCommand::kHold);
      EXPECT_EQ(tr.outputs[i].tone, HandoverTone::kPitch);
    }
  }
  EXPECT_TRUE(went_back);
  EXPECT_EQ(tr.pulses, 2);  // once per entry into confirmation
  ASSERT_GE(tr.release_tick, 0);
  EXPECT_GT(tr.release_tick, 6000);
  EXPECT_LT(tr.release_tick, 7000);
  EXPECT_EQ(w.skill.state().outcome.result, HandoverResult::kReleased);
}

TEST(HandoverTest, AWorkerWhoLetsGoForGoodIsAbortedWithoutRelease) {
  World w(6.0);
  w.hand = [](double t) { return Lift(t > 3.0 && t < 5.0 ? 0.6 : 0.0, 6.0); };
  const Trace tr = w.Run(30.0);
  EXPECT_EQ(tr.release_tick, -1);
  const HandoverOutcome& o = w.skill.state().outcome;
  EXPECT_EQ(o.result, HandoverResult::kAborted);
  EXPECT_EQ(o.cause, HandoverCause::kWorkerWalkedAway);
  // Let go at 5 s: the first period below 5 % ends at 5.25 s; 2 s later.
  EXPECT_NEAR(o.t_s, 7.25, 1e-9);
  EXPECT_THAT(o.message, HasSubstr("for 2 s after rising to"));
  EXPECT_NEAR(w.skill.state().max_fraction, 0.6, 0.005);  // period-mean noise: sd 0.0005
  EXPECT_EQ(tr.outputs.back().gripper, HandoverGripperCommand::kHold);
  EXPECT_EQ(tr.outputs.back().mode, kModeHandoverAborted);
}

TEST(HandoverTest, AWorkerWhoNeverComesTimesOut) {
  World w(2.0);
  const Trace tr = w.Run(60.0);
  const HandoverOutcome& o = w.skill.state().outcome;
  EXPECT_EQ(o.result, HandoverResult::kTimedOut);
  EXPECT_EQ(o.cause, HandoverCause::kNoWorker);
  EXPECT_NEAR(o.t_s, 31.0, 1e-9);  // presented at 1 s + approach_timeout_s
  EXPECT_EQ(tr.release_tick, -1);
  EXPECT_EQ(tr.outputs.back().mode, kModeHandoverTimedOut);
  for (const auto& out : tr.outputs) EXPECT_EQ(out.tone, HandoverTone::kSilent);
}

TEST(HandoverTest, AHorizontalPushAbortsAndTheObjectIsKept) {
  World w(5.0);
  w.hand = [](double t) {
    Hand h = Lift(t > 2.0 ? 0.7 : 0.0, 5.0);
    if (t > 4.0 && t < 4.6) h.F_W_N.y() = 45.0;
    return h;
  };
  const Trace tr = w.Run(20.0);
  const HandoverOutcome& o = w.skill.state().outcome;
  EXPECT_EQ(o.cause, HandoverCause::kHorizontalPush);
  EXPECT_EQ(w.skill.state().phase, HandoverPhase::kAborted);
  EXPECT_THAT(o.message, HasSubstr("horizontal force"));
  EXPECT_THAT(o.message, HasSubstr("> 30 N"));
  EXPECT_EQ(tr.release_tick, -1);
  EXPECT_GT(o.t_s, 4.0);
  EXPECT_LE(o.t_s, 4.5);
}

TEST(HandoverTest, ShakingTheObjectSidewaysIsNoPush) {
  // +-30 N at 5 Hz sideways while lifting: the 0.25 s period mean keeps at most
  // 30 N |sin(1.25 pi) / (1.25 pi)| = 5.4 N of it, far below max_horizontal_force_N.
  World w(3.0);
  w.hand = [](double t) {
    Hand h = Lift(std::clamp((t - 2.0) / 2.0, 0.0, 1.0), 3.0);
    if (t > 2.0) h.F_W_N.x() = 30.0 * std::sin(2 * kPi * 5.0 * t);
    return h;
  };
  const Trace tr = w.Run(20.0);
  double worst_N = 0.0;
  for (const auto& out : tr.outputs)
    if (out.outcome.result != HandoverResult::kReleased)
      worst_N = std::max(worst_N, out.estimate.horizontal_force_N);
  std::printf("shake of 30 N at 5 Hz: period-mean horizontal force up to %.2f N\n", worst_N);
  EXPECT_LT(worst_N, 5.4 + 0.5);  // + period-mean noise (0.03 N sd)
  EXPECT_EQ(w.skill.state().outcome.result, HandoverResult::kReleased);
}

TEST(HandoverTest, APushWhilePresentingAbortsBeforeTheWorkerIsWaitedFor) {
  World w(3.0);
  w.at_pose_s = 5.0;
  w.hand = [](double t) {
    Hand h;
    if (t > 2.0 && t < 3.0) h.F_W_N.y() = -60.0;
    return h;
  };
  const Trace tr = w.Run(20.0);
  EXPECT_EQ(w.skill.state().outcome.cause, HandoverCause::kHorizontalPush);
  EXPECT_NEAR(w.skill.state().outcome.t_s, 2.25, 1e-9);
  for (const auto& out : tr.outputs) EXPECT_NE(out.phase, HandoverPhase::kWait);
}

TEST(HandoverTest, AMomentBeyondHoldingTheObjectAbortsEvenAtFullSupport) {
  // Full weight of 5 kg (49 N) lifted 0.2 m beside the object's centre: 9.8 N m.
  World w(5.0);
  w.hand = [](double t) {
    Hand h = Lift(t > 2.0 ? 1.0 : 0.0, 5.0);
    h.offset_W_m = {0.2, 0.0, 0.0};
    return h;
  };
  const Trace tr = w.Run(20.0);
  EXPECT_EQ(w.skill.state().outcome.cause, HandoverCause::kMomentPush);
  EXPECT_THAT(w.skill.state().outcome.message, HasSubstr("moment about the object's centre"));
  EXPECT_EQ(tr.release_tick, -1);
}

TEST(HandoverTest, ALiftAFewCentimetresOffTheCentreOfAHeavyObjectIsNoPush) {
  // 10 kg lifted 4 cm beside its centre: 3.9 N m, below max_moment_Nm.
  World w(10.0);
  w.hand = [](double t) {
    Hand h = Lift(std::clamp((t - 2.0) / 2.0, 0.0, 1.0), 10.0);
    h.offset_W_m = {0.0, 0.04, 0.0};
    return h;
  };
  const Trace tr = w.Run(20.0);
  EXPECT_EQ(w.skill.state().outcome.result, HandoverResult::kReleased);
  EXPECT_GE(tr.release_tick, 0);
}

TEST(HandoverTest, PushingTheObjectUpTooFarIsNotFullSupport) {
  // Pushes up to 130 % (the tone says "less"), then settles at 100 % at 8 s.
  World w(3.0);
  w.hand = [](double t) { return Lift(t < 2.0 ? 0.0 : t < 8.0 ? 1.3 : 1.0, 3.0); };
  const Trace tr = w.Run(20.0);
  for (std::size_t i = 0; i < tr.outputs.size(); ++i) {
    if (tr.ticks[i] > 2500 && tr.ticks[i] <= 8000) {
      EXPECT_EQ(tr.outputs[i].phase, HandoverPhase::kWait) << tr.ticks[i];
      EXPECT_EQ(tr.outputs[i].tone, HandoverTone::kPitch);
      EXPECT_NEAR(tr.outputs[i].supported_fraction, 1.3, 0.01);
    }
  }
  EXPECT_EQ(tr.pulses, 1);
  EXPECT_GT(tr.release_tick, 8000);
  EXPECT_LT(tr.release_tick, 9000);
}

TEST(HandoverTest, AWorkerStillRampingUpThroughTheBandIsNotReleased) {
  // 10 kg, the lift rising by 0.2 of the weight per second (19.6 N/s) on to 130 %: it crosses the
  // full band [0.95, 1.10] in 0.75 s, long enough for a confirmation, but the lift has not
  // settled. Released there, the worker would push the block up until it reacts (the
  // handover_10kg sweep's variant 104: up 6 cm, then 3.7 cm below the release height).
  const auto ramp = Ramp(10.0, 2.0, 6.5, 1.3);
  HandoverParams p;
  p.support_timeout_s = 15.0;
  World w(10.0, p);
  w.hand = ramp;
  const Trace tr = w.Run(20.0);
  EXPECT_EQ(tr.release_tick, -1);
  EXPECT_EQ(tr.pulses, 1);  // it did reach full support and said so
  EXPECT_GE(w.skill.state().held_periods, 1);
  for (const auto& out : tr.outputs) EXPECT_EQ(out.gripper, HandoverGripperCommand::kHold);
  // Timed out at 130 % (too much: the tone says lift less), not "not settled".
  EXPECT_EQ(w.skill.state().outcome.cause, HandoverCause::kSupportNotFull);
  // The same worker with the settling rule switched off (a rate no lift reaches) is released
  // while still ramping: the rule is what holds the object.
  HandoverParams loose;
  loose.max_support_rate_N_per_s = 1000.0;
  World w2(10.0, loose);
  w2.hand = ramp;
  const Trace tr2 = w2.Run(20.0);
  ASSERT_GE(tr2.release_tick, 0);
  EXPECT_LT(static_cast<double>(tr2.release_tick) * 1e-3, 2.0 + 6.5);  // before the ramp ends
}

TEST(HandoverTest, ARampThatSettlesAtFullSupportIsReleasedOnceSettled) {
  // The same rate, up to 105 % and held from 7.25 s: released after the ramp has ended, with the
  // settled lift in the outcome's message.
  World w(10.0);
  w.hand = Ramp(10.0, 2.0, 5.25, 1.05);
  const Trace tr = w.Run(20.0);
  ASSERT_GE(tr.release_tick, 0);
  EXPECT_GT(tr.release_tick, 7250);
  EXPECT_LT(tr.release_tick, 7250 + 1000);  // within 1 s of the settled support
  EXPECT_THAT(w.skill.state().outcome.message, HasSubstr("settled"));
}

TEST(HandoverTest, ALiftThatSinksIntoTheHysteresisBandIsNeverReleased) {
  // 5 kg: full (97 %) from 2 s, then the worker sinks to 92 % at 2.3 s, before the confirmation
  // ends, and stays: still "full" for the hysteresis (above 0.90), so the confirmation goes on,
  // but 92 % is not the full weight: no release (the handover_5kg sweep's variant 128 hesitated
  // at 0.899 of the weight and was released at a true 0.8996).
  HandoverParams p;
  p.support_timeout_s = 10.0;
  World w(5.0, p);
  w.hand = [](double t) { return Lift(t < 2.0 ? 0.0 : t < 2.3 ? 0.97 : 0.92, 5.0); };
  const Trace tr = w.Run(20.0);
  EXPECT_EQ(tr.release_tick, -1);
  EXPECT_EQ(tr.pulses, 1);
  bool confirming_at_92 = false;
  for (std::size_t i = 0; i < tr.outputs.size(); ++i) {
    if (tr.ticks[i] > 3000 && tr.outputs[i].phase == HandoverPhase::kConfirm)
      confirming_at_92 = true;
  }
  EXPECT_TRUE(confirming_at_92);  // the hysteresis held the confirmation, the band the release
  EXPECT_GE(w.skill.state().held_periods, 1);
  EXPECT_EQ(w.skill.state().outcome.cause, HandoverCause::kSupportNotFull);
  EXPECT_THAT(w.skill.state().outcome.message, HasSubstr("outside [0.95, 1.1]"));
}

TEST(HandoverTest, AFullLiftThatNeverSettlesTimesOutAndKeepsTheObject) {
  // 10 kg, the lift switching between 97 % and 108 % every control period: full support all the
  // time (inside the band), changing by 10.8 N per period (43 N/s).
  HandoverParams p;
  p.support_timeout_s = 10.0;
  World w(10.0, p);
  w.hand = [](double t) {
    if (t < 2.0) return Lift(0.0, 10.0);
    const auto period = static_cast<long>(std::floor(t / 0.25));
    return Lift(period % 2 == 0 ? 0.97 : 1.08, 10.0);
  };
  const Trace tr = w.Run(20.0);
  EXPECT_EQ(tr.release_tick, -1);
  EXPECT_EQ(tr.pulses, 1);
  const HandoverOutcome& o = w.skill.state().outcome;
  EXPECT_EQ(w.skill.state().phase, HandoverPhase::kTimedOut);
  EXPECT_EQ(o.cause, HandoverCause::kSupportNotSettled);
  EXPECT_NEAR(o.t_s, 11.0, 1e-9);  // presented at 1 s
  EXPECT_THAT(o.message, HasSubstr("not settled within 10 s"));
  EXPECT_STREQ(ToString(o.cause), "support not settled");
}

TEST(HandoverTest, TremorWithinTheBandNeitherEndsTheConfirmationNorRepeatsThePulses) {
  // The lightest object, the worker at 100 % with 2 N of 10 Hz tremor (40 % of its 4.9 N weight)
  // and 0.5 N at 3 Hz: the period means swing by +-5.2 % and +-3 % (closed form of a 0.25 s box
  // mean of a sine), inside the hysteresis band [0.90, 1.15] once full. A 2 s confirmation sees 8
  // period means.
  HandoverParams p;
  p.confirmation_s = 2.0;
  World w(0.5, p);
  w.hand = [](double t) {
    Hand h = Lift(t > 2.0 ? 1.0 : 0.0, 0.5);
    if (t > 2.0)
      h.F_W_N.z() += 2.0 * std::sin(2 * kPi * 10.0 * t) + 0.5 * std::sin(2 * kPi * 3.0 * t);
    return h;
  };
  const Trace tr = w.Run(20.0);
  double lo = 10.0, hi = -10.0;
  for (const auto& out : tr.outputs) {
    if (out.phase != HandoverPhase::kConfirm) continue;
    lo = std::min(lo, out.supported_fraction);
    hi = std::max(hi, out.supported_fraction);
  }
  std::printf("0.5 kg with tremor: supported fraction %.3f to %.3f while confirming\n", lo, hi);
  EXPECT_LT(lo, 0.95);  // below full_on: without the hysteresis the confirmation would restart
  EXPECT_EQ(tr.pulses, 1);
  EXPECT_EQ(w.skill.state().outcome.result, HandoverResult::kReleased);
  EXPECT_LE(tr.release_tick, 4750);
}

TEST(HandoverTest, TheSupportedFractionIsTheShareOfTheObjectsWeightTheHandCarries) {
  // Closed form at random orientations (fixed seed): a lift of s m g at the object's centre gives
  // s, a zero moment about that centre and the horizontal part of the force.
  Rng rng(3, "support_orientations");
  HandoverObject object;
  const calibration::PayloadParams model = WithObject(7.0, &object);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1),
                               rng.Normal(0, 1));
    const Eigen::Matrix3d R_WS = q.normalized().toRotationMatrix();
    const double s = rng.Uniform(-0.5, 1.5);
    const Eigen::Vector3d F_W(rng.Uniform(-20, 20), rng.Uniform(-20, 20), s * 7.0 * kGravity_mps2);
    const SupportEstimate e =
        EstimateSupport(model, object, R_WS, Reading(model, R_WS, F_W, object.com_S_m));
    ASSERT_TRUE(e.valid);
    worst =
        std::max({worst, std::abs(e.supported_fraction - s),
                  std::abs(e.horizontal_force_N - F_W.head<2>().norm()), e.M_object_S_Nm.norm()});
  }
  EXPECT_LT(worst, 1e-12);  // measured 3e-14 (rounding of the model's sums)
  const SupportEstimate none = EstimateSupport(model, object, GripperDown(),
                                               calibration::PredictReading(model, GripperDown()));
  EXPECT_NEAR(none.supported_fraction, 0.0, 1e-12);
  HandoverObject massless;
  EXPECT_FALSE(EstimateSupport(model, massless, GripperDown(), Wrench{}).valid);
}

TEST(HandoverTest, TheObjectIsTheDifferenceOfTheTwoCalibrations) {
  HandoverObject truth;
  const calibration::PayloadParams go = WithObject(3.5, &truth);
  const HandoverObject o = ObjectFromCalibrations(Gripper(), go);
  EXPECT_NEAR(o.mass_kg, 3.5, 1e-12);
  EXPECT_LT((o.com_S_m - truth.com_S_m).norm(), 1e-12);
}

TEST(HandoverTest, PresentsUntilTheCallerReportsThePoseAndTimesOutWithout) {
  World w(1.0);
  w.at_pose_s = 1e9;  // never there
  const Trace tr = w.Run(40.0);
  EXPECT_EQ(tr.outputs.front().phase, HandoverPhase::kPresent);
  EXPECT_EQ(tr.outputs.front().mode, kModeHandoverPresent);
  EXPECT_EQ(tr.outputs.front().arm, HandoverArmCommand::kToHandoverPose);
  EXPECT_EQ(w.skill.state().outcome.cause, HandoverCause::kPresentTimeout);
  EXPECT_NEAR(w.skill.state().outcome.t_s, 30.0, 1e-9);
  EXPECT_EQ(tr.outputs.back().arm, HandoverArmCommand::kHold);
}

TEST(HandoverTest, AnInvalidObjectModelAbortsWithoutRelease) {
  World w(1.0);
  w.object.mass_kg = 0.0;
  w.Run(5.0);
  EXPECT_EQ(w.skill.state().outcome.cause, HandoverCause::kInvalidModel);
  EXPECT_THAT(w.skill.state().outcome.message, HasSubstr("object mass 0 kg"));
}

TEST(HandoverTest, AbortBeforeTheReleaseKeepsTheObjectAndAfterItDoesNothing) {
  HandoverSkill skill{HandoverParams{}};
  EXPECT_EQ(skill.Start(0), HandoverStartStatus::kStarted);
  EXPECT_EQ(skill.Start(250), HandoverStartStatus::kAlreadyActive);
  skill.Abort(500, "operator stop");
  EXPECT_EQ(skill.state().phase, HandoverPhase::kAborted);
  EXPECT_EQ(skill.state().outcome.cause, HandoverCause::kExternalAbort);
  EXPECT_EQ(skill.state().outcome.message, "operator stop");
  EXPECT_TRUE(skill.finished());
  // A finished hand-over can start again.
  EXPECT_EQ(skill.Start(1000), HandoverStartStatus::kStarted);

  World w(2.0);
  w.hand = Ramp(2.0, 2.0, 1.0, 1.0);
  const Trace tr = w.Run(20.0);
  ASSERT_EQ(w.skill.state().outcome.result, HandoverResult::kReleased);
  w.skill.Abort(tr.ticks.back() + 250, "late");
  EXPECT_EQ(w.skill.state().outcome.result, HandoverResult::kReleased);
}

TEST(HandoverTest, AfterTheReleaseTheGripperStaysOpenAndTheSupportReadsZero) {
  World w(2.0);
  w.hand = Ramp(2.0, 2.0, 1.0, 1.0);
  const Trace tr = w.Run(20.0);
  ASSERT_GE(tr.release_tick, 0);
  for (std::size_t i = 0; i < tr.outputs.size(); ++i) {
    if (tr.ticks[i] < tr.release_tick) continue;
    EXPECT_EQ(tr.outputs[i].gripper, HandoverGripperCommand::kOpen);
    EXPECT_EQ(tr.outputs[i].supported_fraction, 0.0);
    EXPECT_EQ(tr.outputs[i].tone, HandoverTone::kSilent);
  }
  // Retract after the gripper opened (0.5 s), done after the arm got there (1 s).
  EXPECT_EQ(tr.outputs.back().phase, HandoverPhase::kDone);
  EXPECT_EQ(tr.ticks.back() - tr.release_tick, 1500);
}

TEST(HandoverTest, WithoutSamplesTheInputsReadingIsUsed) {
  HandoverSkill skill{HandoverParams{}};
  HandoverObject object;
  const calibration::PayloadParams model = WithObject(4.0, &object);
  ASSERT_EQ(skill.Start(0), HandoverStartStatus::kStarted);
  HandoverInput in;
  in.model = model;
  in.object = object;
  in.R_WS = GripperDown();
  in.at_handover_pose = true;
  in.reading_S = Reading(model, in.R_WS, Lift(0.42, 4.0).F_W_N, object.com_S_m);
  EXPECT_NEAR(skill.Step(in).supported_fraction, 0.42, 1e-12);
  in.tick = 250;
  EXPECT_NEAR(skill.Step(in).supported_fraction, 0.42, 1e-12);
}

TEST(HandoverTest, BadParametersAreRejectedWithTheFieldAndTheBound) {
  const auto message = [](const std::function<void(HandoverParams&)>& edit) {
    HandoverParams p;
    edit(p);
    try {
      p.Validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([](HandoverParams&) {}), "accepted");
  EXPECT_EQ(message([](HandoverParams& p) { p.confirmation_s = 0.1; }),
            "handover: confirmation_s must be in [0.25, 3], got 0.1");
  EXPECT_EQ(message([](HandoverParams& p) { p.full_off_fraction = 0.96; }),
            "handover: full_off_fraction (0.96) must be below full_on_fraction (0.95)");
  EXPECT_EQ(message([](HandoverParams& p) { p.full_on_fraction = std::nan(""); }),
            "handover: full_on_fraction must be in [0.8, 1], got nan");
  EXPECT_EQ(message([](HandoverParams& p) { p.max_horizontal_force_N = 0.0; }),
            "handover: max_horizontal_force_N must be in [1, 500], got 0");
  EXPECT_EQ(message([](HandoverParams& p) { p.full_max_off_fraction = 1.05; }),
            "handover: full_max_on_fraction (1.1) must be below full_max_off_fraction (1.05)");
  EXPECT_THAT(message([](HandoverParams& p) {
                p.f_c_hz = 1.0;
                p.confirmation_s = 0.5;
              }),
              HasSubstr("confirmation_s (0.5) must last at least one control period (1 s)"));
  EXPECT_EQ(message([](HandoverParams& p) { p.max_support_rate_N_per_s = -1.0; }),
            "handover: max_support_rate_N_per_s must be in [0.1, 1000], got -1");
  HandoverParams bad;
  bad.zero_fraction = 0.2;
  EXPECT_THROW(HandoverSkill{bad}, InputError);
}

TEST(HandoverTest, TheModesAreTheDocumentedNumbers) {
  EXPECT_EQ(ModeOf(HandoverPhase::kIdle), 0);
  EXPECT_EQ(ModeOf(HandoverPhase::kPresent), 10);
  EXPECT_EQ(ModeOf(HandoverPhase::kWait), 11);
  EXPECT_EQ(ModeOf(HandoverPhase::kConfirm), 12);
  EXPECT_EQ(ModeOf(HandoverPhase::kRelease), 13);
  EXPECT_EQ(ModeOf(HandoverPhase::kRetract), 14);
  EXPECT_EQ(ModeOf(HandoverPhase::kDone), 15);
  EXPECT_EQ(ModeOf(HandoverPhase::kTimedOut), 16);
  EXPECT_EQ(ModeOf(HandoverPhase::kAborted), 17);
  EXPECT_STREQ(ToString(HandoverPhase::kTimedOut), "timed out");
  EXPECT_STREQ(ToString(HandoverResult::kReleased), "released");
}

}  // namespace
}  // namespace clever::skills
