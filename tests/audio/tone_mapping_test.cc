#include "clever/audio/tone_mapping.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "clever/core/error.h"

namespace clever::audio {
namespace {

TEST(ToneMappingTest, PitchRisesFromLowAtNoSupportToFullAtFullSupport) {
  const ToneMapping m({});
  EXPECT_DOUBLE_EQ(m.PitchHz(0.0), 300.0);
  EXPECT_NEAR(m.PitchHz(0.95), 1200.0, 1e-9);
  // Exponential: half of full support is the geometric mean, one octave up.
  EXPECT_NEAR(m.PitchHz(0.475), 600.0, 1e-9);
  double previous = 0.0;
  for (double s = 0.0; s <= 1.25; s += 0.01) {
    EXPECT_GT(m.PitchHz(s), previous) << s;
    previous = m.PitchHz(s);
  }
}

TEST(ToneMappingTest, PitchIsClampedBelowNoSupportAndAboveMaxFraction) {
  const ToneMapping m({});
  EXPECT_DOUBLE_EQ(m.PitchHz(-0.3), 300.0);
  // 1200 Hz x 4^(0.30 / 0.95) = 1859.11 Hz.
  EXPECT_NEAR(m.PitchHz(1.25), 1859.11, 0.01);
  EXPECT_DOUBLE_EQ(m.PitchHz(3.0), m.PitchHz(1.25));
  EXPECT_DOUBLE_EQ(m.PitchHz(std::nan("")), 300.0);
}

TEST(ToneMappingTest, FullSupportGivesTwoPulsesEachAfterASilenceWithinOnePeriod) {
  const ToneMapping m({});
  const auto e = m.Events(10.0, ToneKind::kFullSupportPulses, 1.0);
  ASSERT_EQ(e.size(), 5u);
  const double times[] = {10.0, 10.05, 10.11, 10.16, 10.22};
  const double amplitudes[] = {0.0, 0.5, 0.0, 0.5, 0.0};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(e[i].t_s, times[i], 1e-12) << i;
    EXPECT_DOUBLE_EQ(e[i].amplitude, amplitudes[i]) << i;
    EXPECT_DOUBLE_EQ(e[i].tone_hz, amplitudes[i] > 0 ? 1200.0 : 0.0) << i;
  }
  EXPECT_NEAR(m.PulsePatternDuration_s(), 0.22, 1e-12);
  EXPECT_LE(m.PulsePatternDuration_s(), 0.25);  // one 4 Hz period
}

TEST(ToneMappingTest, PitchAndSilenceAreOneEventEach) {
  const ToneMapping m({});
  const auto pitch = m.Events(2.5, ToneKind::kPitch, 0.475);
  ASSERT_EQ(pitch.size(), 1u);
  EXPECT_DOUBLE_EQ(pitch[0].t_s, 2.5);
  EXPECT_NEAR(pitch[0].tone_hz, 600.0, 1e-9);
  EXPECT_DOUBLE_EQ(pitch[0].amplitude, 0.5);
  const auto silent = m.Events(2.75, ToneKind::kSilent, 0.475);
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_DOUBLE_EQ(silent[0].amplitude, 0.0);
  EXPECT_DOUBLE_EQ(silent[0].tone_hz, 0.0);
}

TEST(ToneMappingTest, BadParametersAreRejectedWithTheFieldAndTheBound) {
  const auto message = [](const std::function<void(ToneMapping::Params&)>& edit) {
    ToneMapping::Params p;
    edit(p);
    try {
      ToneMapping m(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([](ToneMapping::Params&) {}), "accepted");
  EXPECT_EQ(message([](ToneMapping::Params& p) { p.full_hz = 250.0; }),
            "tone mapping: full_hz (250) must be above low_hz (300): the pitch rises with the "
            "support");
  EXPECT_EQ(message([](ToneMapping::Params& p) { p.amplitude = 1.5; }),
            "tone mapping: amplitude must be in [0.01, 1], got 1.5");
  EXPECT_EQ(message([](ToneMapping::Params& p) { p.max_fraction = 0.9; }),
            "tone mapping: max_fraction (from full_fraction) must be in [0.95, 2], got 0.9");
  EXPECT_EQ(message([](ToneMapping::Params& p) { p.pulse_s = 0.5; }),
            "tone mapping: pulse_s must be in [0.02, 0.2], got 0.5");
}

}  // namespace
}  // namespace clever::audio
