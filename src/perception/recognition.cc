#include "clever/perception/recognition.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "clever/core/error.h"

namespace clever::perception {

void RecognitionParams::Validate() const {
  for (const auto& [name, value] :
       {std::pair{"max_mse_m2", max_mse_m2}, std::pair{"max_surface_mse_m2", max_surface_mse_m2}}) {
    if (!(std::isfinite(value) && value > 0.0)) {
      std::ostringstream msg;
      msg << "recognition: " << name << " = " << value << " (expected > 0)";
      throw InputError(msg.str());
    }
  }
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction <= 1.0)) {
    std::ostringstream msg;
    msg << "recognition: min_inlier_fraction = " << min_inlier_fraction << " (expected in [0, 1])";
    throw InputError(msg.str());
  }
}

const char* ToString(RecognitionStatus status) {
  switch (status) {
    case RecognitionStatus::kRecognised:
      return "recognised";
    case RecognitionStatus::kMseAboveThreshold:
      return "mse_above_threshold";
    case RecognitionStatus::kSurfaceMseAboveThreshold:
      return "surface_mse_above_threshold";
    case RecognitionStatus::kTooFewInliers:
      return "too_few_inliers";
    case RecognitionStatus::kSceneAboveModel:
      return "scene_above_model";
    case RecognitionStatus::kAlignmentFailed:
      return "alignment_failed";
  }
  return "unknown";
}

Recognition Recognise(const IcpResult& icp, const RecognitionParams& params) {
  Recognition r;
  r.icp = icp;
  if (!icp.usable()) {
    r.status = RecognitionStatus::kAlignmentFailed;
  } else if (icp.inlier_fraction < params.min_inlier_fraction) {
    r.status = RecognitionStatus::kTooFewInliers;
  } else if (icp.mse_m2 > params.max_mse_m2) {
    r.status = RecognitionStatus::kMseAboveThreshold;
  } else if (icp.surface_mse_m2 > params.max_surface_mse_m2) {  // -1 without scene normals
    r.status = RecognitionStatus::kSurfaceMseAboveThreshold;
  } else {
    r.status = RecognitionStatus::kRecognised;
  }
  return r;
}

}  // namespace clever::perception
