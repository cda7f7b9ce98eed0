// Solve times of the payload calibration layer.
//   build-calib/bench/calibration_solve_bench
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <vector>

#include "clever/calibration/calibration_poses.h"
#include "clever/calibration/online_payload_estimator.h"
#include "clever/calibration/payload_calibration.h"
#include "clever/core/types.h"

namespace {

using clever::calibration::CalibrationSample;
using clever::calibration::PayloadParams;

Eigen::Matrix3d GripperDown() {
  return Eigen::AngleAxisd(clever::kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

PayloadParams Truth() {
  PayloadParams p;
  p.f_bias_N = {3.2, -4.1, 5.5};
  p.t_bias_Nm = {0.31, -0.22, 0.15};
  p.mass_kg = 3.5;
  p.com_S_m = {0.03, -0.02, 0.14};
  return p;
}

std::vector<CalibrationSample> EightPoseSamples() {
  std::vector<CalibrationSample> samples;
  for (const auto& R :
       clever::calibration::DefaultCalibrationOrientations(GripperDown(), clever::kPi / 2.0, 8)) {
    samples.push_back({R, clever::calibration::PredictReading(Truth(), R)});
  }
  return samples;
}

void BM_CalibratePayload8Poses(benchmark::State& state) {
  const auto samples = EightPoseSamples();
  for (auto _ : state) {
    auto result = clever::calibration::CalibratePayload(samples);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_CalibratePayload8Poses)->Unit(benchmark::kMicrosecond);

void BM_CalibrateMassOnly8Poses(benchmark::State& state) {
  const auto samples = EightPoseSamples();
  const auto bias = clever::calibration::BiasOf(Truth());
  for (auto _ : state) {
    auto result = clever::calibration::CalibrateMassOnly(samples, bias);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_CalibrateMassOnly8Poses)->Unit(benchmark::kMicrosecond);

void BM_OnlineRlsUpdate(benchmark::State& state) {
  clever::calibration::OnlinePayloadEstimator est({}, Truth());
  clever::calibration::OnlinePayloadSample s;
  std::vector<clever::calibration::OnlinePayloadSample> sweep;
  for (int k = 0; k < 64; ++k) {
    s.R_WS =
        GripperDown() *
        Eigen::AngleAxisd(0.02 * k, Eigen::Vector3d(1, 0.5, 0).normalized()).toRotationMatrix();
    s.reading_S = clever::calibration::PredictReading(Truth(), s.R_WS);
    sweep.push_back(s);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = est.Update(sweep[i++ % sweep.size()], false);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_OnlineRlsUpdate)->Unit(benchmark::kNanosecond);

void BM_DefaultCalibrationOrientations(benchmark::State& state) {
  for (auto _ : state) {
    auto set = clever::calibration::DefaultCalibrationOrientations(GripperDown());
    benchmark::DoNotOptimize(set);
  }
}
BENCHMARK(BM_DefaultCalibrationOrientations)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
