#pragma once
/// Recognition as in the paper's section 5: after ICP has converged, the mean square error between
/// the model and the scene decides whether the scene object is of the model's type (and then its
/// pose is X_SM). A minimum inlier fraction guards against a model that only touches the scene at a
/// few points (a low MSE over a handful of matches says nothing).
#include "clever/perception/icp.h"

namespace clever::perception {

struct RecognitionParams {
  /// Recognised when the ICP's MSE is at most this. The default is for 5 mm range noise (it scales
  /// with the noise variance): measured in tests/perception/recognition_test.cc, the same cup gave
  /// 1.46e-5, a box 2.96e-5 and a cup 1.5 times larger 3.28e-5 m^2.
  double max_mse_m2 = 2.1e-5;
  /// ... and at least this fraction of the model's points found a kept match (there: 0.81 for the
  /// same cup, 0.61 for the box, 0.70 for the larger cup).
  double min_inlier_fraction = 0.5;

  /// clever::InputError naming the field and its bounds.
  void Validate() const;
};

enum class RecognitionStatus {
  kRecognised,
  kMseAboveThreshold,
  kTooFewInliers,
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
