#include "clever/skills/teaching.h"

#include <algorithm>
#include <utility>

#include "clever/core/error.h"

namespace clever::skills {

void TeachingParams::Validate() const {
  if (object_frame.empty() || object_frame == kWorldFrame)
    throw InputError("teaching: object_frame (expected a name other than W)");
}

Teaching::Teaching(TeachingParams params) : params_(std::move(params)) { params_.Validate(); }

void Teaching::SetObjectPose(const Transform& X_WO) {
  X_WO_ = X_WO;
  has_object_ = true;
  motion_.SetTaughtFramePose(params_.object_frame, X_WO);
}

void Teaching::SetPlatformPose(const Pose2& p_W) { motion_.SetTaughtPlatformPose(p_W); }

bool Teaching::IsObjectPhase(const std::string& phase) const {
  return std::find(params_.object_phases.begin(), params_.object_phases.end(), phase) !=
         params_.object_phases.end();
}

void Teaching::Record(double t_s, const Transform& X_WT, double gripper_opening_m,
                      const std::string& phase, bool by_gui) {
  TaughtWaypoint w;
  if (IsObjectPhase(phase)) {
    if (!has_object_) {
      throw InputError("teaching: phase '" + phase + "' is relative to '" + params_.object_frame +
                       "', whose pose is not known yet");
    }
    w = TaughtMotion::Relative(t_s, params_.object_frame, X_WO_, X_WT, gripper_opening_m, phase);
  } else {
    w = TaughtMotion::Relative(t_s, kWorldFrame, Transform{}, X_WT, gripper_opening_m, phase);
  }
  w.by_gui = by_gui;
  motion_.Append(w);
}

}  // namespace clever::skills
