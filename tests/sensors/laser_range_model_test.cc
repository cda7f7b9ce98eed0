// The laser range finder's report model: the fan of beams, the line period of the LMS 200's modes,
// range limits as REP 117 values, and noise and dropout statistics against the parameters.
#include "clever/sensors/laser_range_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::sensors {
namespace {

using Params = LaserRangeModel::Params;

TEST(LaserRangeModelParams, AHalfDegreeHalfCircleHas361BeamsFromRightToLeft) {
  Params p;  // 180 deg at 0.5 deg
  EXPECT_EQ(p.RayCount(), 361);
  EXPECT_NEAR(p.RayAngle_rad(0), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(p.RayAngle_rad(180), 0.0, 1e-12);
  EXPECT_NEAR(p.RayAngle_rad(360), 0.5 * kPi, 1e-12);
  p.angular_resolution_deg = 1.0;
  EXPECT_EQ(p.RayCount(), 181);
}

TEST(LaserRangeModelParams, TheLinePeriodIsOneMirrorRevolutionPerDegreeOfInterlacing) {
  Params p;
  p.angular_resolution_deg = 1.0;
  EXPECT_NEAR(p.LinePeriod_s(), 1.0 / 75.0, 1e-12);  // 13.3 ms
  p.angular_resolution_deg = 0.5;
  EXPECT_NEAR(p.LinePeriod_s(), 2.0 / 75.0, 1e-12);  // 26.7 ms
  p.field_of_view_deg = 100.0;
  p.angular_resolution_deg = 0.25;
  EXPECT_NEAR(p.LinePeriod_s(), 4.0 / 75.0, 1e-12);  // 53.3 ms
}

TEST(LaserRangeModelParams, BadFiguresAreRefusedWithTheFieldAndValue) {
  Params p;
  p.angular_resolution_deg = 0.7;  // 180 / 0.7 is not whole
  try {
    p.Validate();
    FAIL() << "0.7 deg accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "laser.angular_resolution_deg");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("got 0.7"));
  }
  p = Params();
  p.max_range_m = 0.05;  // below min_range_m 0.1
  EXPECT_THROW(p.Validate(), InputError);
  p = Params();
  p.dropout_probability = 1.0;
  EXPECT_THROW(p.Validate(), InputError);
  p = Params();
  p.range_sigma_m = -0.001;
  EXPECT_THROW(LaserRangeModel(p, Rng(1, "laser")), InputError);
}

TEST(LaserRangeModel, RangesOutsideTheLimitsAreReportedAsRep117Infinities) {
  LaserRangeModel model(Params(), Rng(1, "laser"));
  const RangeReading none = model.Measure(-1.0);  // mj_ray: nothing hit
  EXPECT_EQ(none.status, RangeStatus::kNoReturn);
  EXPECT_TRUE(std::isinf(none.range_m) && none.range_m > 0);
  const RangeReading far = model.Measure(8.5);  // beyond 8 m
  EXPECT_EQ(far.status, RangeStatus::kNoReturn);
  const RangeReading near = model.Measure(0.05);  // inside 0.1 m
  EXPECT_EQ(near.status, RangeStatus::kTooClose);
  EXPECT_TRUE(std::isinf(near.range_m) && near.range_m < 0);
}

TEST(LaserRangeModel, WithoutNoiseAValidRangeIsTheTrueRangeOnTheMillimetreGrid) {
  Params p;
  p.range_sigma_m = 0.0;
  p.dropout_probability = 0.0;
  LaserRangeModel model(p, Rng(1, "laser"));
  const RangeReading r = model.Measure(2.34567);
  EXPECT_EQ(r.status, RangeStatus::kValid);
  EXPECT_NEAR(r.range_m, 2.346, 1e-12);
  p.range_resolution_m = 0.0;
  p.range_bias_m = 0.015;
  LaserRangeModel exact(p, Rng(1, "laser"));
  EXPECT_NEAR(exact.Measure(2.34567).range_m, 2.36067, 1e-12);
}

TEST(LaserRangeModel, NoiseAndDropoutsMatchTheParametersOverManyBeams) {
  Params p;  // sigma 5 mm, 1 mm grid, 1 % dropouts
  LaserRangeModel model(p, Rng(7, "laser"));
  const int n = 200000;
  const double true_m = 3.0;
  int dropouts = 0;
  double sum = 0.0, sum_sq = 0.0;
  int valid = 0;
  for (int i = 0; i < n; ++i) {
    const RangeReading r = model.Measure(true_m);
    if (r.status == RangeStatus::kDropout) {
      ++dropouts;
      EXPECT_TRUE(std::isnan(r.range_m));
      continue;
    }
    ASSERT_EQ(r.status, RangeStatus::kValid);
    const double e = r.range_m - true_m;
    sum += e;
    sum_sq += e * e;
    ++valid;
  }
  const double mean = sum / valid;
  const double sd = std::sqrt(sum_sq / valid - mean * mean);
  // Standard error of the mean 5 mm / sqrt(198000) = 11 um: allow 5 of them.
  EXPECT_NEAR(mean, 0.0, 5.6e-5);
  // Quantisation on a 1 mm grid adds 1/12 mm^2: sd = sqrt(25 + 1/12) mm = 5.008 mm. Standard
  // error of the sd about sd / sqrt(2 n) = 8 um: allow 5 of them.
  EXPECT_NEAR(sd, std::sqrt(0.005 * 0.005 + 0.001 * 0.001 / 12.0), 4e-5);
  // Binomial: 2000 expected, sd sqrt(n p (1-p)) = 44.5: allow 4.5 sd.
  EXPECT_NEAR(dropouts, 0.01 * n, 200);
}

TEST(LaserRangeModel, TheSameSeedGivesTheSameReportsAndAnotherSeedOthers) {
  LaserRangeModel a(Params(), Rng(3, "laser:scanner3d"));
  LaserRangeModel b(Params(), Rng(3, "laser:scanner3d"));
  LaserRangeModel c(Params(), Rng(4, "laser:scanner3d"));
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = 1.0 + 0.001 * i;
    const RangeReading ra = a.Measure(t), rb = b.Measure(t), rc = c.Measure(t);
    EXPECT_EQ(ra.status, rb.status);
    if (ra.status == RangeStatus::kValid) {
      EXPECT_EQ(ra.range_m, rb.range_m);
    }
    if (ra.status != rc.status || (ra.status == RangeStatus::kValid && ra.range_m != rc.range_m))
      ++differ;
  }
  EXPECT_GT(differ, 500);
}

TEST(LaserRangeModel, ABeamThatSeesNothingStillAdvancesTheNoiseStream) {
  // Two models, one sees nothing on the first beam: the second beam's noise is the same.
  LaserRangeModel a(Params(), Rng(5, "laser"));
  LaserRangeModel b(Params(), Rng(5, "laser"));
  (void)a.Measure(-1.0);
  (void)b.Measure(2.0);
  const RangeReading ra = a.Measure(2.0), rb = b.Measure(2.0);
  EXPECT_EQ(ra.status, rb.status);
  if (ra.status == RangeStatus::kValid) {
    EXPECT_EQ(ra.range_m, rb.range_m);
  }
}

}  // namespace
}  // namespace clever::sensors
