#include "clever/calibration/payload_calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "calibration_test_util.h"
#include "clever/calibration/calibration_poses.h"
#include "clever/core/error.h"

namespace clever::calibration {
namespace {

using ::testing::AllOf;
using testing::AveragedSamples;
using testing::ExactSamples;
using testing::GripperDownHome;
using ::testing::HasSubstr;
using testing::Payload;
using testing::Rot;
using ::testing::ThrowsMessage;

const Eigen::Vector3d kWorldUp(0, 0, 1);

TEST(PayloadCalibration, ExactReadingsFromTheDefaultPosesGiveExactParameters) {
  const PayloadParams truth = Payload(2.7, {0.031, -0.018, 0.142});
  const auto result =
      CalibratePayload(ExactSamples(truth, DefaultCalibrationOrientations(GripperDownHome())));
  EXPECT_NEAR(result.estimate.mass_kg, truth.mass_kg, 1e-9);
  EXPECT_NEAR((result.estimate.com_S_m - truth.com_S_m).norm(), 0.0, 1e-9);
  EXPECT_NEAR((result.estimate.f_bias_N - truth.f_bias_N).norm(), 0.0, 1e-9);
  EXPECT_NEAR((result.estimate.t_bias_Nm - truth.t_bias_Nm).norm(), 0.0, 1e-9);
  EXPECT_NEAR(result.rms_force_residual_N, 0.0, 1e-9);
  EXPECT_NEAR(result.rms_torque_residual_Nm, 0.0, 1e-9);
  EXPECT_EQ(result.residuals_S.size(), 6u);
}

TEST(PayloadCalibration,
     NoisyAveragedReadingsGiveMassWithinOnePercentAndCogWithinThreeMillimetres) {
  // Raw noise 0.5 N / 0.02 N m, 200 readings averaged per pose: 0.035 N / 0.0014 N m per component.
  // The spec's tolerances, max(1%, 20 g) and 3 mm, are far above what this noise gives (printed
  // below).
  struct Case {
    double mass_kg;
    Eigen::Vector3d com_S_m;
  };
  const Case cases[] = {{0.5, {0.02, -0.015, 0.09}},
                        {0.9, {-0.01, 0.02, 0.11}},
                        {2.0, {0.04, 0.03, 0.15}},
                        {5.0, {-0.05, 0.02, 0.18}},
                        {10.0, {0.03, -0.06, 0.2}}};
  struct PoseSet {
    const char* name;
    std::vector<Eigen::Matrix3d> orientations;
  };
  const PoseSet pose_sets[] = {
      {"default 6 poses, 90 deg", DefaultCalibrationOrientations(GripperDownHome())},
      {"8 poses, 60 deg", DefaultCalibrationOrientations(GripperDownHome(), kPi / 3.0, 8)},
      {"4 poses, 45 deg", DefaultCalibrationOrientations(GripperDownHome(), kPi / 4.0, 4)}};
  for (const PoseSet& set : pose_sets) {
    double worst_mass_err_kg = 0.0, worst_cog_err_m = 0.0;
    for (const Case& c : cases) {
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        Rng rng(seed, "calibration_noise");
        const PayloadParams truth = Payload(c.mass_kg, c.com_S_m);
        const auto result =
            CalibratePayload(AveragedSamples(truth, set.orientations, 200, 0.5, 0.02, rng));
        const double mass_err_kg = std::abs(result.estimate.mass_kg - truth.mass_kg);
        const double cog_err_m = (result.estimate.com_S_m - truth.com_S_m).norm();
        EXPECT_LE(mass_err_kg, std::max(0.01 * truth.mass_kg, 0.020))
            << set.name << ", mass " << c.mass_kg << " kg, seed " << seed;
        EXPECT_LE(cog_err_m, 0.003) << set.name << ", mass " << c.mass_kg << " kg, seed " << seed;
        worst_mass_err_kg = std::max(worst_mass_err_kg, mass_err_kg);
        worst_cog_err_m = std::max(worst_cog_err_m, cog_err_m);
      }
    }
    std::printf(
        "%s (cond %.2f): worst mass error %.2f g, worst CoG error %.3f mm over 0.5-10 kg, 5 "
        "seeds\n",
        set.name, ConditionOfPoseSet(set.orientations).Worst(), worst_mass_err_kg * 1e3,
        worst_cog_err_m * 1e3);
  }
}

TEST(PayloadCalibration, ResidualsArePerSampleAndPointAtTheDisturbedOne) {
  const PayloadParams truth = Payload(1.5, {0.0, 0.02, 0.1});
  auto samples =
      ExactSamples(truth, DefaultCalibrationOrientations(GripperDownHome(), kPi / 2.0, 8));
  samples[3].reading_S.force_N.x() += 5.0;  // someone leaned on the gripper at pose 3
  const auto result = CalibratePayload(samples);
  ASSERT_EQ(result.residuals_S.size(), 8u);
  int worst = 0;
  for (int i = 0; i < 8; ++i) {
    if (result.residuals_S[i].force_N.norm() > result.residuals_S[worst].force_N.norm()) worst = i;
  }
  EXPECT_EQ(worst, 3);
  EXPECT_GT(result.rms_force_residual_N, 1.0);
}

TEST(PayloadCalibration, FewerThanThreeOrientationsAreRefusedWithHowManyToAdd) {
  const PayloadParams truth = Payload(1.0, {0, 0, 0.1});
  const auto two =
      ExactSamples(truth, {GripperDownHome(), GripperDownHome() * Rot(1.0, {1, 0, 0})});
  EXPECT_THAT(
      [&] { (void)CalibratePayload(two); },
      ThrowsMessage<InputError>(HasSubstr("needs at least 3 orientations, got 2: add 1 more with a "
                                          "different gravity direction in the sensor frame")));
}

TEST(PayloadCalibration, OrientationsTurnedOnlyAboutTheVerticalAreRefusedBecauseMassAndBiasMix) {
  // A turn about the world vertical leaves gravity in S unchanged: f = f_bias - m g d has one d, so
  // f_bias and m cannot be separated.
  std::vector<Eigen::Matrix3d> yaws;
  for (int k = 0; k < 4; ++k) yaws.push_back(Rot(k * kPi / 2.0, kWorldUp) * GripperDownHome());
  const auto samples = ExactSamples(Payload(1.0, {0, 0, 0.1}), yaws);
  EXPECT_THAT([&] { (void)CalibratePayload(samples); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("the 4 orientations keep gravity within 0.0 deg of one "
                                  "direction in the sensor frame, (0.000, 0.000, 1.000)"),
                        HasSubstr("mass cannot be told from the force bias"),
                        HasSubstr("add an orientation that tilts the gravity direction"))));
}

TEST(PayloadCalibration, ThreeOrientationsWithOnlyTwoGravityDirectionsAreRefusedAsOnePlane) {
  // Home (gravity +z_S) and a 90 deg tilt about S's x (gravity Rx(-90 deg) z = +y_S), the second
  // one also yawed about the world vertical: only two distinct gravity directions, so m c_S along
  // their difference (0, -1, 1)/sqrt(2) is free; the plane of y_S and z_S has normal x_S.
  const Eigen::Matrix3d tilted = GripperDownHome() * Rot(kPi / 2.0, {1, 0, 0});
  const auto samples = ExactSamples(Payload(1.0, {0, 0, 0.1}),
                                    {GripperDownHome(), tilted, Rot(0.8, kWorldUp) * tilted});
  EXPECT_THAT([&] { (void)CalibratePayload(samples); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("the 3 orientations leave gravity in one plane in the "
                                  "sensor frame (normal (1.000, 0.000, 0.000))"),
                        HasSubstr("torque design matrix condition number"),
                        HasSubstr("add an orientation with the gravity direction out of "
                                  "that plane"))));
}

TEST(PayloadCalibration, ATiltAboutOneSensorAxisOnlyIsEnoughWhenItSpreadsFar) {
  // Gravity directions z, y, -z, -y of S lie on one great circle but not on one line of directions:
  // the torque rows still fix m c_S (differences of directions span the plane), so this set is
  // accepted.
  std::vector<Eigen::Matrix3d> tilts;
  for (int k = 0; k < 4; ++k) tilts.push_back(GripperDownHome() * Rot(k * kPi / 2.0, {1, 0, 0}));
  const PayloadParams truth = Payload(1.0, {0.01, 0.02, 0.1});
  const auto result = CalibratePayload(ExactSamples(truth, tilts));
  std::printf("great-circle set: force cond %.3f, torque cond %.3f\n",
              result.force_condition_number, result.torque_condition_number);
  EXPECT_NEAR((result.estimate.com_S_m - truth.com_S_m).norm(), 0.0, 1e-9);
}

TEST(PayloadCalibration, ReadingsInTheOppositeSignConventionAreRefused) {
  auto samples = ExactSamples(Payload(1.0, {0, 0, 0.1}, SensorBias{}),
                              DefaultCalibrationOrientations(GripperDownHome()));
  for (auto& s : samples) {
    s.reading_S.force_N = -s.reading_S.force_N;
    s.reading_S.torque_Nm = -s.reading_S.torque_Nm;
  }
  EXPECT_THAT([&] { (void)CalibratePayload(samples); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("estimated mass -1 kg"), HasSubstr("opposite sign convention"))));
}

TEST(PayloadCalibration, ANonRotationIsRefusedWithItsIndex) {
  auto samples =
      ExactSamples(Payload(1.0, {0, 0, 0.1}), DefaultCalibrationOrientations(GripperDownHome()));
  samples[2].R_WS(0, 0) = 2.0;
  EXPECT_THAT([&] { (void)CalibratePayload(samples); },
              ThrowsMessage<InputError>(HasSubstr("calibration sample 2: R_WS is not a rotation")));
}

TEST(MassOnlyCalibration, KeepsTheBiasOfTheLastFullCalibrationAndFindsTheGraspedPayload) {
  Rng rng(11, "mass_only");
  const PayloadParams gripper = Payload(0.9, {0.0, 0.0, 0.06});
  const auto full = CalibratePayload(AveragedSamples(
      gripper, DefaultCalibrationOrientations(GripperDownHome()), 200, 0.5, 0.02, rng));
  // Grasp 3 kg with its CoG 0.16 m out along z and 2 cm off-axis: combined m = 3.9 kg,
  // c = (0.9 (0, 0, 0.06) + 3 (0.02, 0, 0.16)) / 3.9 = (0.01538, 0, 0.13692) m.
  const PayloadParams loaded = Payload(3.9, {0.06 / 3.9, 0.0, (0.054 + 0.48) / 3.9});
  const auto few = DefaultCalibrationOrientations(GripperDownHome(), kPi / 4.0, 3);
  const auto result =
      CalibrateMassOnly(AveragedSamples(loaded, few, 200, 0.5, 0.02, rng), BiasOf(full.estimate));
  EXPECT_EQ(result.estimate.f_bias_N, full.estimate.f_bias_N);
  EXPECT_EQ(result.estimate.t_bias_Nm, full.estimate.t_bias_Nm);
  const double mass_err_kg = std::abs(result.estimate.mass_kg - loaded.mass_kg);
  const double cog_err_m = (result.estimate.com_S_m - loaded.com_S_m).norm();
  std::printf(
      "mass-only from 3 poses at 45 deg: mass error %.2f g, CoG error %.3f mm (torque cond %.2f)\n",
      mass_err_kg * 1e3, cog_err_m * 1e3, result.torque_condition_number);
  EXPECT_LE(mass_err_kg, std::max(0.01 * loaded.mass_kg, 0.020));
  EXPECT_LE(cog_err_m, 0.003);
}

TEST(MassOnlyCalibration, TwoNonParallelGravityDirectionsAreTheMinimumAndSolveExactly) {
  const PayloadParams truth = Payload(4.2, {0.02, -0.03, 0.17});
  const auto samples =
      ExactSamples(truth, {GripperDownHome(), GripperDownHome() * Rot(kPi / 2.0, {1, 0, 0})});
  const auto result = CalibrateMassOnly(samples, BiasOf(truth));
  // Gravity along z_S and y_S: sum of [d]x^T [d]x = (I - z z^T) + (I - y y^T) = diag(2, 1, 1), cond
  // sqrt(2).
  EXPECT_NEAR(result.torque_condition_number, std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(result.estimate.mass_kg, truth.mass_kg, 1e-9);
  EXPECT_NEAR((result.estimate.com_S_m - truth.com_S_m).norm(), 0.0, 1e-9);
}

TEST(MassOnlyCalibration, OneOrientationIsRefusedWithTheMinimum) {
  const PayloadParams truth = Payload(1.0, {0, 0, 0.1});
  EXPECT_THAT(
      [&] { (void)CalibrateMassOnly(ExactSamples(truth, {GripperDownHome()}), BiasOf(truth)); },
      ThrowsMessage<InputError>(HasSubstr("needs at least 2 orientations with non-parallel gravity "
                                          "directions in the sensor frame, got 1")));
}

TEST(MassOnlyCalibration, ParallelGravityDirectionsAreRefused) {
  const PayloadParams truth = Payload(1.0, {0, 0, 0.1});
  const auto samples =
      ExactSamples(truth, {GripperDownHome(), Rot(1.2, kWorldUp) * GripperDownHome()});
  EXPECT_THAT([&] { (void)CalibrateMassOnly(samples, BiasOf(truth)); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("keep gravity within 0.0 deg of (0.000, 0.000, 1.000)"),
                        HasSubstr("centre of gravity along that axis is undetermined"))));
}

}  // namespace
}  // namespace clever::calibration
