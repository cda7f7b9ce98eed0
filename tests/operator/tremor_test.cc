#include "clever/operator/tremor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clever/operator/virtual_operator.h"
#include "operator_test_util.h"

namespace clever::op {
namespace {

constexpr double kDt = 0.001;

Tremor::Params Params(double force_std_N, double torque_std_Nm, double bandwidth_hz) {
  Tremor::Params p;
  p.force_std_N = force_std_N;
  p.torque_std_Nm = torque_std_Nm;
  p.bandwidth_hz = bandwidth_hz;
  return p;
}

TEST(Tremor, IsReproducibleForASeedAndDifferentForAnother) {
  Tremor a(Params(1.0, 0.1, 5.0), kDt, Rng(3, "tremor"));
  Tremor b(Params(1.0, 0.1, 5.0), kDt, Rng(3, "tremor"));
  Tremor c(Params(1.0, 0.1, 5.0), kDt, Rng(4, "tremor"));
  bool any_different = false;
  for (int k = 0; k < 100; ++k) {
    const Wrench wa = a.Step(), wb = b.Step(), wc = c.Step();
    EXPECT_EQ(wa.force_N, wb.force_N);
    EXPECT_EQ(wa.torque_Nm, wb.torque_Nm);
    any_different = any_different || wa.force_N != wc.force_N;
  }
  EXPECT_TRUE(any_different);
}

TEST(Tremor, HasTheRequestedStdAndBandwidthOnEveryAxis) {
  // Band-limited noise with pole a = exp(-2 pi 5 Hz 1 ms) = 0.9691: the autocorrelation at lag tau
  // is exp(-2 pi f_b tau), so at tau = 1/(2 pi f_b) = 31.8 ms (32 ticks) it is exp(-32/31.83) =
  // 0.366. 400 s of samples: about n (1 - a)/(1 + a) = 6300 independent ones, so the std's standard
  // error is about 1/sqrt(2 * 6300) = 0.9 %; tolerances 4 % on the std (4 standard errors; measured
  // residual up to 1.1 %), 0.06 on the correlation (measured residual up to 0.007) and 0.1 sd on
  // the mean (measured 0.015).
  const double sd_force = 2.0, sd_torque = 0.3, f_b = 5.0;
  Tremor tremor(Params(sd_force, sd_torque, f_b), kDt, Rng(11, "tremor"));
  const int n = 400000, lag = 32;
  std::vector<Eigen::Matrix<double, 6, 1>> y(n);
  for (int k = 0; k < n; ++k) {
    const Wrench w = tremor.Step();
    y[static_cast<std::size_t>(k)] << w.force_N, w.torque_Nm;
  }
  const double expected_corr = std::exp(-2.0 * kPi * f_b * lag * kDt);
  for (int i = 0; i < 6; ++i) {
    double sum = 0, sum2 = 0, cross = 0;
    for (int k = 0; k < n; ++k) {
      const double v = y[static_cast<std::size_t>(k)][i];
      sum += v;
      sum2 += v * v;
      if (k >= lag) cross += v * y[static_cast<std::size_t>(k - lag)][i];
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    const double corr = (cross / (n - lag) - mean * mean) / var;
    const double sd = i < 3 ? sd_force : sd_torque;
    EXPECT_NEAR(std::sqrt(var), sd, 0.04 * sd) << "axis " << i;
    EXPECT_NEAR(mean, 0.0, 0.1 * sd) << "axis " << i;
    EXPECT_NEAR(corr, expected_corr, 0.06) << "axis " << i;
  }
}

TEST(Tremor, AppliesOnlyWhileTheHandIsOnTheGripper) {
  VirtualOperator::Params p;
  p.dt_s = kDt;
  p.tremor = Params(1.0, 0.1, 5.0);
  Segment s;
  s.start_s = 0.010;
  s.duration_s = 0.010;  // ticks [10, 20)
  s.shape = ConstantShape{testing::MakeWrench(5, 0, 0)};
  p.timeline.segments = {s};
  VirtualOperator op(p, 9);
  Tremor reference(p.tremor, kDt,
                   Rng(9, "tremor"));  // the operator draws its tremor from this stream
  for (std::int64_t k = 0; k < 30; ++k) {
    const Wrench w = op.Step(k, testing::AtRest());
    const Wrench t = reference.Step();
    if (k >= 10 && k < 20) {
      EXPECT_TRUE(w.force_N.isApprox(t.force_N + Eigen::Vector3d(5, 0, 0), 1e-12)) << "tick " << k;
      EXPECT_EQ(w.torque_Nm, t.torque_Nm);
    } else {
      EXPECT_EQ(w.force_N, Eigen::Vector3d::Zero()) << "tick " << k;
    }
  }
}

}  // namespace
}  // namespace clever::op
