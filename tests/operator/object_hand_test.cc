#include "clever/operator/object_hand.h"

#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/error.h"

namespace clever::op {
namespace {

constexpr double kDt = 0.001;

ObjectHand::Params Params(double mass_kg) {
  ObjectHand::Params p;
  p.dt_s = kDt;
  p.object_mass_kg = mass_kg;
  p.grip_at_s = 1.0;
  p.ramp_s = 2.0;
  p.reaction_delay_s = 0.15;
  return p;
}

// An object the robot holds still at the origin.
ObjectHand::Seen HeldStill() { return ObjectHand::Seen{}; }

std::int64_t Tick(double t_s) { return static_cast<std::int64_t>(std::llround(t_s / kDt)); }

TEST(ObjectHand, AppliesNoForceBeforeItGrips) {
  ObjectHand hand(Params(5.0), 1);
  for (std::int64_t k = 0; k < Tick(1.0); ++k) {
    const Wrench w = hand.Step(k, HeldStill());
    EXPECT_EQ(w.force_N.norm(), 0.0) << "tick " << k;
  }
  EXPECT_EQ(hand.phase(), HandPhase::kAway);
}

TEST(ObjectHand, LiftsTheTargetFractionOfTheWeightAtTheEndOfTheRamp) {
  ObjectHand::Params p = Params(5.0);
  p.target_fraction = 0.7;
  ObjectHand hand(p, 1);
  Wrench w;
  for (std::int64_t k = 0; k <= Tick(3.5); ++k) w = hand.Step(k, HeldStill());
  // No tremor, the object still at the set-point: the force is the feed-forward alone,
  // 0.7 x 5 kg x 9.81 = 34.335 N up.
  EXPECT_NEAR(w.force_N.z(), 0.7 * 5.0 * kGravity_mps2, 1e-9);
  EXPECT_NEAR(w.force_N.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(hand.intended_fraction(), 0.7, 1e-12);
  // Half-way up the cosine ramp (u = 1 s of 2 s) the fraction is half the target.
  EXPECT_NEAR(hand.ProfileFraction(1.0), 0.35, 1e-12);
}

TEST(ObjectHand, HesitatesDownToTheLoweredLiftAndComesBack) {
  ObjectHand::Params p = Params(2.0);
  p.ramp_s = 1.0;
  p.hesitate_at_s = 1.5;
  p.hesitate_drop_s = 0.2;
  p.hesitate_s = 1.0;
  p.hesitate_fraction = 0.3;
  ObjectHand hand(p, 1);
  EXPECT_NEAR(hand.ProfileFraction(1.4), 1.0, 1e-12);
  EXPECT_NEAR(hand.ProfileFraction(1.7), 0.3, 1e-12);  // dropped by 1.5 + 0.2
  EXPECT_NEAR(hand.ProfileFraction(2.6), 0.3, 1e-12);  // held until 2.7
  EXPECT_NEAR(hand.ProfileFraction(3.7), 1.0, 1e-12);  // ramped back over 1 s
}

TEST(ObjectHand, LetsGoForGoodAtTheLetGoTime) {
  ObjectHand::Params p = Params(2.0);
  p.let_go_at_s = 1.5;
  ObjectHand hand(p, 1);
  for (std::int64_t k = 0; k <= Tick(1.0 + 1.5); ++k) (void)hand.Step(k, HeldStill());
  EXPECT_EQ(hand.phase(), HandPhase::kLetGo);
  EXPECT_EQ(hand.last_wrench_W().force_N.norm(), 0.0);
}

TEST(ObjectHand, KeepsCarryingTheObjectWhenTheLetGoTimeComesAfterTheRelease) {
  ObjectHand::Params p = Params(2.0);
  p.let_go_at_s = 3.0;  // u = 3 s: t = 4 s, after the release noticed at 3.15 s
  ObjectHand hand(p, 1);
  ObjectHand::Seen seen = HeldStill();
  for (std::int64_t k = 0; k <= Tick(5.0); ++k) {
    seen.jaws_open = k >= Tick(3.0);
    (void)hand.Step(k, seen);
  }
  EXPECT_EQ(hand.phase(), HandPhase::kCarrying);
}

TEST(ObjectHand, PushesNoHarderThanItsGripWhileTheRobotHoldsTheObject) {
  ObjectHand::Params p = Params(10.0);
  p.grip_strength_N = 60.0;  // of 98.1 N
  ObjectHand hand(p, 1);
  for (std::int64_t k = 0; k <= Tick(3.5); ++k) (void)hand.Step(k, HeldStill());
  EXPECT_NEAR(hand.lift_force_N(), 60.0, 1e-9);
  EXPECT_EQ(hand.phase(), HandPhase::kLifting);
}

TEST(ObjectHand, NoticesTheReleaseAfterItsReactionDelayAndCarriesTheWholeWeight) {
  ObjectHand hand(Params(5.0), 1);
  const std::int64_t open = Tick(3.2);
  ObjectHand::Seen seen = HeldStill();
  for (std::int64_t k = 0; k < open + Tick(0.15); ++k) {
    seen.jaws_open = k >= open;
    (void)hand.Step(k, seen);
    if (k >= Tick(1.0)) {
      EXPECT_EQ(hand.phase(), HandPhase::kLifting) << "tick " << k;
    }
  }
  (void)hand.Step(open + Tick(0.15), seen);
  EXPECT_EQ(hand.phase(), HandPhase::kCarrying);
  EXPECT_EQ(hand.release_seen_tick(), open + Tick(0.15));
  EXPECT_NEAR(hand.intended_fraction(), 1.0, 1e-12);
}

TEST(ObjectHand, LetsTheObjectSlipWhenTheCarryNeedsMoreThanItsGrip) {
  ObjectHand::Params p = Params(5.0);
  p.grip_strength_N = 45.0;  // below the 49.05 N weight
  p.slip_s = 0.05;
  ObjectHand hand(p, 1);
  ObjectHand::Seen seen = HeldStill();
  const std::int64_t open = Tick(3.2);
  std::int64_t k = 0;
  for (; k < open + Tick(1.0) && hand.phase() != HandPhase::kSlipped; ++k) {
    seen.jaws_open = k >= open;
    (void)hand.Step(k, seen);
  }
  ASSERT_EQ(hand.phase(), HandPhase::kSlipped);
  // Noticed at open + 150 ms, then 50 ms of demand above the grip.
  EXPECT_EQ(hand.slip_tick(), open + Tick(0.15) + Tick(0.05) - 1);
}

TEST(ObjectHand, IsReproducibleForASeedWithTremor) {
  ObjectHand::Params p = Params(1.0);
  p.tremor.force_std_N = 1.0;
  p.tremor.bandwidth_hz = 10.0;
  ObjectHand a(p, 7), b(p, 7), c(p, 8);
  bool differs = false;
  for (std::int64_t k = 0; k < Tick(2.0); ++k) {
    const Wrench wa = a.Step(k, HeldStill()), wb = b.Step(k, HeldStill()),
                 wc = c.Step(k, HeldStill());
    EXPECT_EQ(wa.force_N, wb.force_N);
    differs = differs || wa.force_N != wc.force_N;
  }
  EXPECT_TRUE(differs);
}

TEST(ObjectHand, RefusesAGripStrengthOfZeroNamingTheField) {
  ObjectHand::Params p = Params(1.0);
  p.grip_strength_N = 0.0;
  try {
    ObjectHand hand(p, 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "grip_strength_N");
  }
}

}  // namespace
}  // namespace clever::op
