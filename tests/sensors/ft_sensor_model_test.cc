#include "clever/sensors/ft_sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {

Wrench MakeWrench(double fx, double fy, double fz, double tx, double ty, double tz) {
  Wrench w;
  w.force_N = Eigen::Vector3d(fx, fy, fz);
  w.torque_Nm = Eigen::Vector3d(tx, ty, tz);
  return w;
}

// Amplitude of the steady-state response of `f_hz` on channel fx, by projecting the output on sin
// and cos over a whole number of periods (exact for a pure sinusoid, unlike picking the peak
// between samples).
double SteadyStateGain(FtSensorModel& sensor, double f_hz, double fs_hz) {
  const int per_period = static_cast<int>(std::lround(fs_hz / f_hz));
  const int settle = 50 * per_period, measure = 20 * per_period;
  double s = 0.0, c = 0.0;
  for (int k = 0; k < settle + measure; ++k) {
    const double phase = 2.0 * kPi * f_hz * k / fs_hz;
    const double y = sensor.Measure(MakeWrench(std::sin(phase), 0, 0, 0, 0, 0)).force_N.x();
    if (k >= settle) {
      s += y * std::sin(phase);
      c += y * std::cos(phase);
    }
  }
  return 2.0 / measure * std::hypot(s, c);
}

TEST(FtSensorModel, WithoutBiasNoiseOrFilterReturnsTheIdealWrench) {
  FtSensorModel sensor(FtSensorModel::Params{}, 1);
  const Wrench out = sensor.Measure(MakeWrench(1, -2, 3, 0.1, -0.2, 0.3));
  EXPECT_EQ(out.force_N, Eigen::Vector3d(1, -2, 3));
  EXPECT_EQ(out.torque_Nm, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_FALSE(sensor.saturated());
}

TEST(FtSensorModel, AddsTheBiasPerAxis) {
  FtSensorModel::Params p;
  p.bias_force_N = Eigen::Vector3d(0.5, -1.0, 2.0);
  p.bias_torque_Nm = Eigen::Vector3d(0.01, 0.02, -0.03);
  FtSensorModel sensor(p, 1);
  const Wrench out = sensor.Measure(MakeWrench(1, 1, 1, 1, 1, 1));
  EXPECT_DOUBLE_EQ(out.force_N.x(), 1.5);
  EXPECT_DOUBLE_EQ(out.force_N.y(), 0.0);
  EXPECT_DOUBLE_EQ(out.force_N.z(), 3.0);
  EXPECT_DOUBLE_EQ(out.torque_Nm.x(), 1.01);
  EXPECT_DOUBLE_EQ(out.torque_Nm.y(), 1.02);
  EXPECT_DOUBLE_EQ(out.torque_Nm.z(), 0.97);
}

TEST(FtSensorModel, NoiseHasZeroMeanAndTheRequestedStdOnEveryAxis) {
  FtSensorModel::Params p;
  p.noise_force_N = 0.5;
  p.noise_torque_Nm = 0.02;
  FtSensorModel sensor(p, 42);
  const int n = 40000;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sum2 = sum;
  for (int i = 0; i < n; ++i) {
    const Wrench w = sensor.Measure(MakeWrench(10, 10, 10, 1, 1, 1));
    Eigen::Matrix<double, 6, 1> e;
    e << w.force_N - Eigen::Vector3d::Constant(10), w.torque_Nm - Eigen::Vector3d::Constant(1);
    sum += e;
    sum2 += e.cwiseProduct(e);
  }
  for (int a = 0; a < 6; ++a) {
    const double sd = a < 3 ? 0.5 : 0.02;
    const double mean = sum[a] / n, std = std::sqrt(sum2[a] / n - mean * mean);
    // Standard errors: mean sd/sqrt(n) = 0.005 sd, std sd/sqrt(2n) = 0.0035 sd; allow about 5 of
    // them.
    EXPECT_NEAR(mean, 0.0, 0.025 * sd) << "axis " << a;
    EXPECT_NEAR(std, sd, 0.02 * sd) << "axis " << a;
  }
}

TEST(FtSensorModel, TheSameSeedGivesTheSameNoiseAndAnotherSeedDifferentNoise) {
  FtSensorModel::Params p;
  p.noise_force_N = 1.0;
  FtSensorModel a(p, 7), b(p, 7), c(p, 8);
  // A passed-in Rng with the default stream name draws the same numbers as the seed constructor.
  FtSensorModel d(p, Rng(7, "ft_noise"));
  for (int i = 0; i < 10; ++i) {
    const double fa = a.Measure(Wrench{}).force_N.x();
    EXPECT_EQ(fa, b.Measure(Wrench{}).force_N.x());
    EXPECT_NE(fa, c.Measure(Wrench{}).force_N.x());
    EXPECT_EQ(fa, d.Measure(Wrench{}).force_N.x());
  }
}

TEST(FtSensorModel, ClampsEachAxisAtItsRangeAndReportsSaturation) {
  FtSensorModel::Params p;
  p.range_force_N = 100.0;
  p.range_torque_Nm = 5.0;
  FtSensorModel sensor(p, 1);
  const Wrench out = sensor.Measure(MakeWrench(150, -120, 50, -7, 1, 0));
  EXPECT_EQ(out.force_N, Eigen::Vector3d(100, -100, 50));
  EXPECT_EQ(out.torque_Nm, Eigen::Vector3d(-5, 1, 0));
  EXPECT_TRUE(sensor.saturated());
  // The flag belongs to the last sample only.
  sensor.Measure(MakeWrench(99, 0, 0, 0, 0, 4.9));
  EXPECT_FALSE(sensor.saturated());
  sensor.Measure(MakeWrench(0, 0, 0, 0, 0, 5.1));
  EXPECT_TRUE(sensor.saturated());
}

TEST(FtSensorModel, SaturatesBeforeTheLowPassSoTheFilteredStepSettlesAtTheRange) {
  FtSensorModel::Params p;
  p.range_force_N = 100.0;
  p.lowpass_cutoff_hz = 20.0;
  FtSensorModel sensor(p, 1);
  sensor.Measure(Wrench{});  // primes the filter at zero
  double fx = 0.0;
  for (int k = 0; k < 1000; ++k) {
    fx = sensor.Measure(MakeWrench(300, 0, 0, 0, 0, 0)).force_N.x();
    EXPECT_TRUE(sensor.saturated());
  }
  // After 1 s = 20 time constants of a 20 Hz filter the output sits on the clipped value, not on
  // 300.
  EXPECT_NEAR(fx, 100.0, 1e-6);
}

TEST(FtSensorModel, LowPassHasUnitGainAtDcAndStartsAtRest) {
  FtSensorModel::Params p;
  p.lowpass_cutoff_hz = 5.0;
  FtSensorModel sensor(p, 1);
  // Primed on the first sample: a constant input comes out unchanged from the start.
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(sensor.Measure(MakeWrench(3, 0, 0, 0, 0, -2)).force_N.x(), 3, 1e-12);
}

TEST(FtSensorModel, LowPassOfEitherOrderIsMinus3dBAtTheCutoff) {
  for (int order : {1, 2}) {
    FtSensorModel::Params p;
    p.lowpass_cutoff_hz = 10.0;
    p.lowpass_order = order;
    FtSensorModel sensor(p, 1);
    // Bilinear transform with the cutoff pre-warped: |H(fc)| = 1/sqrt(2) exactly.
    EXPECT_NEAR(SteadyStateGain(sensor, 10.0, 1000.0), 1.0 / std::sqrt(2.0), 1e-4)
        << "order " << order;
  }
}

TEST(FtSensorModel, LowPassAttenuatesADecadeAboveTheCutoffAsAButterworthOfItsOrder) {
  // The bilinear map sends f to the analog frequency tan(pi f/fs)/tan(pi fc/fs) in units of fc:
  // tan(pi 100/1000)/tan(pi 10/1000) = 0.324920/0.031426 = 10.339. Butterworth |H| = 1/sqrt(1 +
  // W^(2n)): order 1: 1/sqrt(1 + 10.339^2) = 0.09627; order 2: 1/sqrt(1 + 10.339^4) = 0.009354.
  const double W = std::tan(kPi * 0.1) / std::tan(kPi * 0.01);
  for (int order : {1, 2}) {
    FtSensorModel::Params p;
    p.lowpass_cutoff_hz = 10.0;
    p.lowpass_order = order;
    FtSensorModel sensor(p, 1);
    const double expected = 1.0 / std::sqrt(1.0 + std::pow(W, 2 * order));
    EXPECT_NEAR(SteadyStateGain(sensor, 100.0, 1000.0), expected, 1e-6) << "order " << order;
  }
}

TEST(FtSensorModel, ResetForgetsTheFilterHistory) {
  FtSensorModel::Params p;
  p.lowpass_cutoff_hz = 5.0;
  FtSensorModel sensor(p, 1);
  sensor.Measure(MakeWrench(10, 0, 0, 0, 0, 0));
  sensor.Reset();
  EXPECT_NEAR(sensor.Measure(MakeWrench(-4, 0, 0, 0, 0, 0)).force_N.x(), -4.0, 1e-12);
}

void ExpectRejected(const FtSensorModel::Params& p, const std::string& field) {
  try {
    p.Validate();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), field);
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(FtSensorModel, ValidateNamesTheOffendingFieldAndItsBound) {
  FtSensorModel::Params p;
  p.noise_force_N = -0.1;
  ExpectRejected(p, "noise_force_N");
  p = {};
  p.range_torque_Nm = 0.0;
  ExpectRejected(p, "range_torque_Nm");
  p = {};
  p.lowpass_cutoff_hz = 600.0;  // above 500 Hz = half of 1 kHz
  ExpectRejected(p, "lowpass_cutoff_hz");
  try {
    p.Validate();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("500"), std::string::npos) << e.what();
  }
  p = {};
  p.lowpass_order = 3;
  ExpectRejected(p, "lowpass_order");
  p = {};
  p.sample_rate_hz = 0.0;
  ExpectRejected(p, "sample_rate_hz");
  EXPECT_THROW(FtSensorModel(p, 1), InputError);
}

}  // namespace
}  // namespace clever::sensors
