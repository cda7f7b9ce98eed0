// The discrete Butterworth low-pass (bilinear transform, pre-warped cut-off): DC gain, the -3 dB
// point and the whole magnitude response, the step response against the closed forms, the
// at-rest initialisation and the parameter checks.
#include "clever/sensors/butterworth_low_pass.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::sensors {
namespace {

using ::testing::HasSubstr;

ButterworthLowPass::Params Params(double cutoff_hz, int order, double sample_rate_hz = 1000.0) {
  ButterworthLowPass::Params p;
  p.cutoff_hz = cutoff_hz;
  p.order = order;
  p.sample_rate_hz = sample_rate_hz;
  return p;
}

// Steady-state gain at f_hz: a sine through the filter for 2 s (the transient of a 50 Hz
// Butterworth decays as e^(-0.22 k) per sample or faster: nothing is left after 1 s), then its
// amplitude from the projections on sin and cos over the last second, a whole number of periods.
double MeasuredGain(ButterworthLowPass& f, double f_hz) {
  const double fs = f.params().sample_rate_hz;
  const int n = static_cast<int>(fs);
  double a = 0.0, b = 0.0;
  for (int k = 0; k < 2 * n; ++k) {
    const double w = 2.0 * kPi * f_hz * k / fs;
    const double y = f.Filter(std::sin(w));
    if (k >= n) {
      a += y * std::sin(w);
      b += y * std::cos(w);
    }
  }
  return 2.0 / n * std::hypot(a, b);
}

// The bilinear transform maps f to the analog frequency tan(pi f / fs), and the pre-warp puts f_c
// at tan(pi f_c / fs), so |H(f)| = 1 / sqrt(1 + (tan(pi f/fs) / tan(pi f_c/fs))^(2 order)).
double ClosedFormGain(double f_hz, double fc_hz, int order, double fs_hz) {
  const double r = std::tan(kPi * f_hz / fs_hz) / std::tan(kPi * fc_hz / fs_hz);
  return 1.0 / std::sqrt(1.0 + std::pow(r, 2 * order));
}

TEST(ButterworthLowPass, TheFirstSampleSetsTheFilterAtRestOnIt) {
  for (int order : {1, 2}) {
    ButterworthLowPass f(Params(10.0, order));
    // No start-up transient: a constant input comes out unchanged from the first sample on, up to
    // the rounding of the coefficient sums (measured: 5.3e-15 for order 1, 0 for order 2).
    for (int k = 0; k < 100; ++k) EXPECT_NEAR(f.Filter(-7.5), -7.5, 5e-14) << "order " << order;
  }
}

TEST(ButterworthLowPass, HasUnitGainAtDc) {
  for (int order : {1, 2}) {
    ButterworthLowPass f(Params(5.0, order));
    (void)f.Filter(0.0);
    double y = 0.0;
    // 2 s of a unit step at 5 Hz: the slowest mode decays as e^(-2 pi 5 t / sqrt 2) or faster,
    // below 1e-9 after 1 s. Measured residual: 1.8e-15 (order 1), 3.7e-14 (order 2).
    for (int k = 0; k < 2000; ++k) y = f.Filter(1.0);
    EXPECT_NEAR(y, 1.0, 4e-13) << "order " << order;
  }
}

TEST(ButterworthLowPass, IsThreeDecibelsDownAtTheCutoff) {
  // 50 Hz at 1 kHz: 20 samples per period. Gain 1/sqrt(2) = -3.01 dB for either order
  // (measured residual: 4.4e-16 and 1.0e-15).
  for (int order : {1, 2}) {
    ButterworthLowPass f(Params(50.0, order));
    EXPECT_NEAR(MeasuredGain(f, 50.0), 1.0 / std::sqrt(2.0), 1e-14) << "order " << order;
  }
}

TEST(ButterworthLowPass, MagnitudeFollowsTheClosedFormAcrossTheBand) {
  // 10, 25, 100 and 250 Hz (whole periods in 1 s) through a 50 Hz filter; the roll-off is 20 dB
  // per decade per order (at 250 Hz: 0.21 for order 1, 0.041 for order 2). Largest measured
  // residual: 2.3e-15.
  for (int order : {1, 2}) {
    for (double f_hz : {10.0, 25.0, 100.0, 250.0}) {
      ButterworthLowPass f(Params(50.0, order));
      EXPECT_NEAR(MeasuredGain(f, f_hz), ClosedFormGain(f_hz, 50.0, order, 1000.0), 2e-14)
          << "order " << order << ", " << f_hz << " Hz";
    }
  }
}

TEST(ButterworthLowPass, FirstOrderStepResponseIsTheDiscreteClosedForm) {
  // H(z) = K (1 + z^-1) / ((1 + K) + (K - 1) z^-1), K = tan(pi fc / fs). At rest on 0, then a
  // unit step from sample 1 on: y[1] = K / (1 + K) and y[k] - 1 = ((1 - K) / (1 + K)) (y[k-1] -
  // 1) after, so y[k] = 1 - (1 / (1 + K)) ((1 - K) / (1 + K))^(k - 1). Measured residual over
  // 500 samples: 5.6e-16.
  const double fc = 5.0, fs = 1000.0;
  const double K = std::tan(kPi * fc / fs);
  ButterworthLowPass f(Params(fc, 1, fs));
  EXPECT_EQ(f.Filter(0.0), 0.0);
  for (int k = 1; k <= 500; ++k) {
    const double expected = 1.0 - std::pow((1.0 - K) / (1.0 + K), k - 1) / (1.0 + K);
    ASSERT_NEAR(f.Filter(1.0), expected, 5e-15) << "sample " << k;
  }
}

// The analog step responses, time measured from the middle of the first sample interval (the
// bilinear transform integrates by trapezoids, so a step between samples 0 and 1 acts as if at
// t = T/2):
//   order 1: 1 - e^(-wc t);
//   order 2 (zeta = 1/sqrt 2): 1 - e^(-a t) (cos(a t) + sin(a t)), a = wc / sqrt 2.
double AnalogStep(int order, double wc, double t) {
  if (t <= 0.0) return 0.0;
  if (order == 1) return 1.0 - std::exp(-wc * t);
  const double a = wc / std::sqrt(2.0);
  return 1.0 - std::exp(-a * t) * (std::cos(a * t) + std::sin(a * t));
}

TEST(ButterworthLowPass, StepResponseMatchesTheAnalogPrototype) {
  // 5 Hz at 1 kHz (the F/T low-pass of the calibration scenarios). The bilinear transform is
  // not step-invariant, so the responses differ slightly. Measured largest difference over 1 s:
  // 1.19e-4 for either order (1.5e-2 and 7e-3 without the half-sample shift); tolerance 1.2e-3.
  const double fc = 5.0, fs = 1000.0, T = 1.0 / fs, wc = 2.0 * kPi * fc;
  for (int order : {1, 2}) {
    ButterworthLowPass f(Params(fc, order, fs));
    (void)f.Filter(0.0);
    double worst = 0.0, peak = 0.0;
    for (int k = 1; k <= 1000; ++k) {
      const double y = f.Filter(1.0);
      worst = std::max(worst, std::abs(y - AnalogStep(order, wc, (k - 0.5) * T)));
      peak = std::max(peak, y);
    }
    EXPECT_LT(worst, 1.2e-3) << "order " << order;
    // The second order overshoots by e^-pi = 4.32 % (zeta = 1/sqrt 2); the first never does.
    // Measured peak 1.0432307 against 1.0432139: 1.7e-5; tolerance 2e-4.
    if (order == 2) {
      EXPECT_NEAR(peak, 1.0 + std::exp(-kPi), 2e-4);
    } else {
      EXPECT_LE(peak, 1.0);
    }
  }
}

TEST(ButterworthLowPass, ResetPrimesTheFilterOnTheNextSample) {
  ButterworthLowPass f(Params(5.0, 2));
  (void)f.Filter(0.0);
  for (int k = 0; k < 50; ++k) (void)f.Filter(10.0);  // mid-transient
  f.Reset();
  EXPECT_NEAR(f.Filter(3.0), 3.0, 1e-14);
  EXPECT_NEAR(f.Filter(3.0), 3.0, 1e-14);
}

TEST(ButterworthLowPass, RejectsBadParametersNamingTheField) {
  const auto error_of = [](const ButterworthLowPass::Params& p) -> std::string {
    try {
      const ButterworthLowPass f(p);
    } catch (const InputError& e) {
      return e.key() + ": " + e.what();
    }
    return "";
  };
  // The cut-off must lie below Nyquist (500 Hz at 1 kHz).
  EXPECT_THAT(error_of(Params(500.0, 2)), HasSubstr("cutoff_hz"));
  EXPECT_THAT(error_of(Params(0.0, 2)), HasSubstr("cutoff_hz"));
  EXPECT_THAT(error_of(Params(10.0, 3)), HasSubstr("order"));
  EXPECT_THAT(error_of(Params(10.0, 2, 0.0)), HasSubstr("sample_rate_hz"));
  EXPECT_EQ(error_of(Params(499.0, 1)), "");
}

}  // namespace
}  // namespace clever::sensors
