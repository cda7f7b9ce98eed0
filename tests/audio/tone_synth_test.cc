#include "clever/audio/tone_synth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::audio {
namespace {

double MaxStep(const std::vector<float>& x, std::size_t from = 0) {
  double worst = 0.0;
  for (std::size_t i = from + 1; i < x.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(x[i]) - x[i - 1]));
  return worst;
}

// Frequency from the upward zero crossings of x[from, from + n).
double ZeroCrossingHz(const std::vector<float>& x, std::size_t from, std::size_t n, int fs) {
  int first = -1, last = -1, count = 0;
  for (std::size_t i = from + 1; i < from + n; ++i) {
    if (x[i - 1] < 0.0f && x[i] >= 0.0f) {
      if (first < 0) first = static_cast<int>(i);
      last = static_cast<int>(i);
      ++count;
    }
  }
  return count < 2 ? 0.0 : (count - 1) * static_cast<double>(fs) / (last - first);
}

TEST(ToneSynthTest, PlaysTheRequestedFrequencyAtTheRequestedAmplitude) {
  ToneSynth synth({});
  synth.SetTarget(440.0, 0.5);
  std::vector<float> x;
  synth.Render(48000, x);
  // Measured 440.009 Hz (crossings fall on whole samples) and a peak of 0.5000000.
  EXPECT_NEAR(ZeroCrossingHz(x, 4800, 43200, 48000), 440.0, 0.1);
  const float peak = *std::max_element(x.begin() + 4800, x.end());
  EXPECT_NEAR(peak, 0.5, 1e-5);
}

TEST(ToneSynthTest, ChangesOfPitchStartsAndStopsDoNotClick) {
  // No sample-to-sample step larger than a full-amplitude sine's slope at the highest tone plus
  // one step of the fade: a jump in phase or amplitude would show as a step up to 2 A.
  ToneSynth synth({});
  std::vector<float> x;
  synth.Render(1000, x);
  synth.SetTarget(300.0, 0.5);
  synth.Render(4801, x);
  synth.SetTarget(1200.0, 0.5);
  synth.Render(4799, x);
  synth.SetTarget(450.0, 0.5);
  synth.Render(3333, x);
  synth.SetTarget(0.0, 0.0);
  synth.Render(2000, x);
  synth.SetTarget(1200.0, 0.5);
  synth.Render(1717, x);
  synth.SetTarget(0.0, 0.0);
  synth.Render(2000, x);
  const double bound = 0.5 * 2.0 * kPi * 1200.0 / 48000.0 + 1.0 / (0.005 * 48000.0);
  std::printf("largest step %.5f, bound %.5f\n", MaxStep(x), bound);
  EXPECT_LE(MaxStep(x), bound * 1.001);
  EXPECT_EQ(x.back(), 0.0f);  // faded out within the 2000 samples (240 needed)
}

TEST(ToneSynthTest, FadesTakeFadeSeconds) {
  ToneSynth synth({});
  synth.SetTarget(1000.0, 1.0);
  std::vector<float> x;
  synth.Render(240, x);  // 5 ms at 48 kHz
  EXPECT_LT(std::abs(x[0]), 1e-6);
  EXPECT_NEAR(synth.amplitude(), 1.0, 1e-9);
  synth.SetTarget(0.0, 0.0);
  EXPECT_DOUBLE_EQ(synth.frequency_hz(), 1000.0);  // the fade-out keeps the pitch
  synth.Render(240, x);
  EXPECT_NEAR(synth.amplitude(), 0.0, 1e-9);
}

TEST(ToneSynthTest, NonFiniteTargetsAreSilenceAndTonesAreClampedBelowNyquist) {
  ToneSynth synth({});
  synth.SetTarget(std::nan(""), 0.5);
  std::vector<float> x;
  synth.Render(100, x);
  EXPECT_EQ(*std::max_element(x.begin(), x.end()), 0.0f);
  synth.SetTarget(1e6, 2.0);
  EXPECT_DOUBLE_EQ(synth.frequency_hz(), 0.45 * 48000.0);
}

TEST(ToneSynthTest, BadParametersAreRejectedWithTheFieldAndTheBound) {
  ToneSynth::Params p;
  p.sample_rate_hz = 1000;
  EXPECT_THAT([&] { ToneSynth s(p); },
              ::testing::ThrowsMessage<InputError>(::testing::StrEq(
                  "tone synth: sample_rate_hz must be in [8000, 192000], got 1000")));
  p = {};
  p.fade_s = 0.0;
  EXPECT_THAT([&] { ToneSynth s(p); }, ::testing::ThrowsMessage<InputError>(::testing::StrEq(
                                           "tone synth: fade_s must be in [0.0005, 0.05], got 0")));
}

}  // namespace
}  // namespace clever::audio
