#pragma once
/// Teaching by compliant motion (paper section 5): while the operator leads the gripper with the
/// force guidance, the tool's pose is recorded once per control period, relative to the object
/// (located by its model's frame) in the phases that act on it, in W in the others (the container
/// stands where it stood). The result is a TaughtMotion, written as a file a person can read and
/// edit (runner/taught_motion_file.h). MuJoCo-free.
#include <string>
#include <vector>

#include "clever/core/types.h"
#include "clever/skills/taught_motion.h"

namespace clever::skills {

struct TeachingParams {
  std::string object_frame = "cup";
  std::vector<std::string> object_phases = {"approach", "grasp", "lift"};
  /// clever::InputError naming the field.
  void Validate() const;
};

class Teaching {
 public:
  explicit Teaching(TeachingParams params);

  /// The object's frame in W (the model's frame, from the scan the model was cut from). Needed
  /// before the first Record of an object phase.
  void SetObjectPose(const Transform& X_WO);
  [[nodiscard]] bool has_object_pose() const { return has_object_; }
  /// The platform's pose (odometry) while teaching, kept in the motion.
  void SetPlatformPose(const Pose2& p_W);
  [[nodiscard]] const Transform& X_WO() const { return X_WO_; }

  /// One waypoint: the tool at X_WT, `t_s` after the recording began, the jaws commanded to
  /// `gripper_opening_m`, in `phase`, by a crude move of the GUI when `by_gui` (else led).
  /// clever::InputError for an object phase before SetObjectPose, or what TaughtMotion::Append
  /// refuses.
  void Record(double t_s, const Transform& X_WT, double gripper_opening_m, const std::string& phase,
              bool by_gui = false);

  [[nodiscard]] bool IsObjectPhase(const std::string& phase) const;
  [[nodiscard]] const TaughtMotion& motion() const { return motion_; }

 private:
  TeachingParams params_;
  Transform X_WO_;
  bool has_object_ = false;
  TaughtMotion motion_;
};

}  // namespace clever::skills
