#include "clever/sensors/wheel_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {

WheelOdometry::Params Nominal() {
  WheelOdometry::Params p;
  p.wheel_radius_m = 0.1;
  p.track_m = 0.5;
  p.update_period_s = 0.01;
  return p;
}

// Drives the odometry through `steps` updates from encoder angles 0 to (q_left, q_right), evenly.
void Drive(WheelOdometry& odo, double q_left_rad, double q_right_rad, int steps) {
  odo.Update(0.0, 0.0);
  for (int k = 1; k <= steps; ++k) odo.Update(q_left_rad * k / steps, q_right_rad * k / steps);
}

TEST(WheelOdometry, EqualWheelAnglesDriveAStraightLineAlongTheHeading) {
  WheelOdometry odo(Nominal(), Pose2{1.0, 2.0, 0.3});
  // 10 rad on a 0.1 m wheel is 1 m along phi = 0.3: (1 + cos 0.3, 2 + sin 0.3).
  Drive(odo, 10.0, 10.0, 100);
  EXPECT_NEAR(odo.pose().x_m, 1.0 + std::cos(0.3), 1e-12);
  EXPECT_NEAR(odo.pose().y_m, 2.0 + std::sin(0.3), 1e-12);
  EXPECT_NEAR(odo.pose().phi_rad, 0.3, 1e-12);
  // Each update moved 0.01 m in 0.01 s.
  EXPECT_NEAR(odo.v_lin_mps(), 1.0, 1e-12);
  EXPECT_NEAR(odo.v_rot_radps(), 0.0, 1e-12);
}

TEST(WheelOdometry, OppositeWheelAnglesTurnOnTheSpot) {
  WheelOdometry odo(Nominal());
  // dphi = (d_r - d_l)/track = 2 r q / track; a quarter turn needs q = (pi/2) 0.5 / 0.2 = 3.927
  // rad.
  const double q = (kPi / 2) * 0.5 / (2 * 0.1);
  Drive(odo, -q, q, 50);
  EXPECT_NEAR(odo.pose().x_m, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().y_m, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().phi_rad, kPi / 2, 1e-12);
  // (pi/2) / (50 updates of 0.01 s) = pi rad/s.
  EXPECT_NEAR(odo.v_rot_radps(), kPi, 1e-9);
  EXPECT_NEAR(odo.v_lin_mps(), 0.0, 1e-12);
}

TEST(WheelOdometry, ArcIntegrationFollowsACircleExactlyEvenWithCoarseUpdates) {
  // A circle of radius R = 2 m, counter-clockwise, centre at (0, R): after turning theta the pose
  // is (R sin theta, R (1 - cos theta), theta). Wheel travel: d_l = (R - b/2) theta, d_r = (R +
  // b/2) theta.
  const double R = 2.0, b = 0.5, r = 0.1;
  for (int steps : {4, 1000}) {
    WheelOdometry odo(Nominal());
    const double theta = kPi / 2;
    Drive(odo, (R - b / 2) * theta / r, (R + b / 2) * theta / r, steps);
    EXPECT_NEAR(odo.pose().x_m, R, 1e-12) << steps << " steps";
    EXPECT_NEAR(odo.pose().y_m, R, 1e-12) << steps << " steps";
    EXPECT_NEAR(odo.pose().phi_rad, theta, 1e-12) << steps << " steps";
    // v = R w; with 1000 updates of 0.01 s: w = (pi/2)/10 s.
    if (steps == 1000) {
      EXPECT_NEAR(odo.v_rot_radps(), theta / 10.0, 1e-9);
      EXPECT_NEAR(odo.v_lin_mps(), R * theta / 10.0, 1e-9);
    }
  }
  // A full circle comes back to the start, heading wrapped to 0.
  WheelOdometry odo(Nominal());
  Drive(odo, (R - b / 2) * 2 * kPi / r, (R + b / 2) * 2 * kPi / r, 37);
  EXPECT_NEAR(odo.pose().x_m, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().y_m, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().phi_rad, 0.0, 1e-12);
}

TEST(WheelOdometry, ARightWheelScaleMakesAStraightRunDriftLeftOnAnArc) {
  WheelOdometry::Params p = Nominal();
  p.right_scale = 1.01;
  WheelOdometry odo(p);
  // True motion: 1 m straight (10 rad on both wheels). Believed: d_l = 1, d_r = 1.01, so
  // ds = 1.005 m, phi = 0.01/0.5 = 0.02 rad on an arc of radius rho = 1.005/0.02 = 50.25 m:
  // x = rho sin 0.02 = 1.004933, y = rho (1 - cos 0.02) = 0.010050.
  Drive(odo, 10.0, 10.0, 200);
  const double rho = 1.005 / 0.02;
  EXPECT_NEAR(odo.pose().phi_rad, 0.02, 1e-12);
  EXPECT_NEAR(odo.pose().x_m, rho * std::sin(0.02), 1e-12);
  EXPECT_NEAR(odo.pose().y_m, rho * (1 - std::cos(0.02)), 1e-12);
}

TEST(WheelOdometry, QuantizesReadingsToWholeEncoderCounts) {
  WheelOdometry::Params p = Nominal();
  p.encoder_resolution_rad = 0.01;
  WheelOdometry odo(p);
  odo.Update(0.0, 0.0);
  odo.Update(0.0095, 0.0095);  // below one count: nothing moves
  EXPECT_EQ(odo.pose().x_m, 0.0);
  odo.Update(0.0275, 0.0275);  // two whole counts: 0.02 rad * 0.1 m = 2 mm
  EXPECT_NEAR(odo.pose().x_m, 0.002, 1e-15);
  // The error never exceeds one count of travel: drive 1 m in 997 uneven steps, x within r * res =
  // 1 mm.
  WheelOdometry smooth(p);
  Drive(smooth, 10.0031, 10.0031, 997);
  EXPECT_NEAR(smooth.pose().x_m, 1.00031, 0.1 * 0.01);
  EXPECT_LT(smooth.pose().x_m, 1.00031);  // floor() truncates
}

TEST(WheelOdometry, ResetSetsThePoseAndRelatchesTheEncoders) {
  WheelOdometry odo(Nominal());
  Drive(odo, 5.0, 7.0, 10);
  odo.Reset(Pose2{3.0, -1.0, 4.0});
  EXPECT_NEAR(odo.pose().phi_rad, 4.0 - 2 * kPi, 1e-12);  // wrapped
  odo.Update(123.0, -45.0);                               // latched: no jump
  EXPECT_EQ(odo.pose().x_m, 3.0);
  EXPECT_EQ(odo.pose().y_m, -1.0);
  EXPECT_EQ(odo.v_lin_mps(), 0.0);
  odo.Update(124.0, -44.0);  // then 0.1 m forward along 4 - 2 pi
  EXPECT_NEAR(odo.pose().x_m, 3.0 + 0.1 * std::cos(4.0), 1e-12);
  EXPECT_NEAR(odo.pose().y_m, -1.0 + 0.1 * std::sin(4.0), 1e-12);
}

TEST(WheelOdometry, ValidateNamesTheOffendingField) {
  WheelOdometry::Params p = Nominal();
  p.track_m = 0.0;
  try {
    WheelOdometry odo(p);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "track_m");
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  }
  p = Nominal();
  p.encoder_resolution_rad = -1e-3;
  EXPECT_THROW(p.Validate(), InputError);
  p = Nominal();
  p.left_scale = 0.0;
  EXPECT_THROW(p.Validate(), InputError);
}

}  // namespace
}  // namespace clever::sensors
