#pragma once
/// The taught-motion file: a skills::TaughtMotion as YAML that a person can read and edit, each
/// waypoint's TCP pose in its named frame (W or an object's), for example
///     format: clever-taught-motion
///     version: 1
///     waypoints:
///       - {t_s: 2, frame: "cup", p_FT_m: [-0.05, 0.02, 0.06], quat_FT_wxyz: [1, 0, 0, 0],
///          gripper_opening_m: 0, phase: "grasp"}
/// Read strictly (unknown keys, wrong types, a time going back, a quaternion that is not one of
/// unit length: errors naming the file, the line and the key); written atomically (a temporary
/// name, then renamed).
#include <string>

#include "clever/skills/taught_motion.h"

namespace clever::runner {

inline constexpr char kTaughtMotionFormat[] = "clever-taught-motion";

/// YAML text of `motion`; `comment` (may be empty) becomes the file's leading comment lines.
std::string TaughtMotionYaml(const skills::TaughtMotion& motion, const std::string& comment);
/// Writes TaughtMotionYaml to `path` atomically.
void WriteTaughtMotionFile(const std::string& path, const skills::TaughtMotion& motion,
                           const std::string& comment);
/// Reads a taught-motion file; clever::InputError naming the file, line and key.
skills::TaughtMotion ReadTaughtMotionFile(const std::string& path);

}  // namespace clever::runner
