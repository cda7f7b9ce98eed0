#pragma once
/// Recognition as in the paper's section 5: after ICP has converged, the mean square error between
/// the model and the scene decides whether the scene object is of the model's type (and then its
/// pose is X_SM). Two errors are checked: point to point, and along the scene's surface normals
/// when the scene has them. A minimum inlier fraction guards against a model that only touches the
/// scene at a few points (a low MSE over a handful of matches says nothing).
#include "clever/perception/icp.h"

namespace clever::perception {

struct RecognitionParams {
  /// Recognised when both mean square errors of the kept matches are at most their thresholds:
  /// the point-to-point MSE (IcpResult::mse_m2) and, when the scene has normals, the surface MSE
  /// (the point-to-plane residual, IcpResult::surface_mse_m2). The point-to-point MSE also counts
  /// where the two scans' samples fall, so a larger cup scores close to the same one (1.1 times
  /// the threshold); the surface MSE ignores how far apart the matches lie along the surface, so a
  /// cup laid on a block's flat face scores closer to the cup than point to point (the workpiece
  /// 4.7 times the cup, where point to point tells them apart 17 to 1). Measured in
  /// tests/perception/recognition_test.cc (synthetic scans, 5 mm range noise) and
  /// tests/e2e/perception_cli_test.cc (the factory hall's cup and workpiece through the CLI):
  ///                          point-to-point   surface
  ///   the same cup           1.46e-5          4.17e-6    (synthetic)
  ///   the same cup           1.72e-5          4.80e-6    (factory hall)
  ///   a cup 1.5 times larger 3.3e-5           1.88e-5    (synthetic)
  ///   a box of the cup's size 5.59e-5         3.35e-5    (synthetic)
  ///   the workpiece block    2.89e-4          2.24e-5    (factory hall)
  /// Each threshold sits near the geometric mean of the same cup and the nearest other shape it
  /// must reject; every case other than the cup fails one of the two by a factor of 1.9 or more.
  /// Both scale with the range noise's variance.
  double max_mse_m2 = 3e-5;
  double max_surface_mse_m2 = 9e-6;
  /// ... and at least this fraction of the model's points found a kept match (there: 0.81 for the
  /// same cup, 0.54 for the box, 0.70 for the larger cup; 0.90 for the factory hall's cup).
  double min_inlier_fraction = 0.5;

  /// clever::InputError naming the field and its bounds.
  void Validate() const;
};

enum class RecognitionStatus {
  kRecognised,
  kMseAboveThreshold,
  kSurfaceMseAboveThreshold,
  kTooFewInliers,
  kSceneAboveModel,  ///< the scene rises above the fitted model (localiser.h, above_model.h)
  kAlignmentFailed,  ///< the ICP result is not usable (see its status)
};

const char* ToString(RecognitionStatus status);

struct Recognition {
  RecognitionStatus status = RecognitionStatus::kAlignmentFailed;
  IcpResult icp;
  [[nodiscard]] bool recognised() const { return status == RecognitionStatus::kRecognised; }
};

[[nodiscard]] Recognition Recognise(const IcpResult& icp, const RecognitionParams& params);

}  // namespace clever::perception
