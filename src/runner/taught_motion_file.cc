#include "clever/runner/taught_motion_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/runner/trajectory_log.h"
#include "clever/scenario/field_visit.h"
#include "clever/scenario/yaml_reader.h"
#include "clever/scenario/yaml_writer.h"

namespace clever::runner {
namespace {

using scenario::Range;

// The file's fields: one visit list for reading and writing.
struct WaypointEntry {
  double t_s = 0.0;
  std::string frame;
  Eigen::Vector3d p_FT_m = Eigen::Vector3d::Zero();
  std::vector<double> quat_FT_wxyz = {1.0, 0.0, 0.0, 0.0};
  double gripper_opening_m = 0.0;
  std::string phase;
  std::string source;  // "gui" for a crude move of the GUI; "" (not written) or "led": led
};

struct FramePoseEntry {
  std::string frame;
  Eigen::Vector3d p_WF_m = Eigen::Vector3d::Zero();
  std::vector<double> quat_WF_wxyz = {1.0, 0.0, 0.0, 0.0};
};

struct FileEntry {
  std::string format;
  int version = 0;
  std::vector<double> taught_platform_pose;  // [x_m, y_m, yaw_rad] in W; empty: not given
  std::vector<FramePoseEntry> taught_frames;
  std::vector<WaypointEntry> waypoints;
};

template <class V>
void VisitFields(V& v, FramePoseEntry& e) {
  v.Field("frame", e.frame, "", "an object's frame the waypoints name");
  v.Field("p_WF_m", e.p_WF_m, "m", "where it stood in W when taught", Range(-1000.0, 1000.0));
  v.Field("quat_WF_wxyz", e.quat_WF_wxyz, "", "its orientation then (unit quaternion)",
          Range(-1.0, 1.0));
}

template <class V>
void VisitFields(V& v, WaypointEntry& w) {
  v.Field("t_s", w.t_s, "s", "time since the motion's start", Range(0.0, 1e6));
  v.Field("frame", w.frame, "", "the pose's frame: W or an object's name");
  v.Field("p_FT_m", w.p_FT_m, "m", "TCP position in the frame", Range(-100.0, 100.0));
  v.Field("quat_FT_wxyz", w.quat_FT_wxyz, "", "TCP orientation in the frame (unit quaternion)",
          Range(-1.0, 1.0));
  v.Field("gripper_opening_m", w.gripper_opening_m, "m", "commanded per-finger opening",
          Range(0.0, 1.0));
  v.Field("phase", w.phase, "", "what the worker was doing (approach, grasp, lift ...)");
  // Optional, and written only for the GUI's waypoints, so that a motion taught by leading alone
  // writes the file it wrote before the GUI's moves existed (and older files read as led).
  if (!std::is_same_v<V, scenario::YamlWriter> || !w.source.empty())
    v.Field("source", w.source, "", "optional: gui for a crude move by the GUI; led (default)");
}

template <class V>
void VisitFields(V& v, FileEntry& f) {
  v.Field("format", f.format, "", "must be clever-taught-motion");
  v.Field("version", f.version, "", "file format version (1)", Range(1, 1));
  v.Field("taught_platform_pose", f.taught_platform_pose, "",
          "optional: the platform's pose in W when taught, [x_m, y_m, yaw_rad]",
          Range(-1000, 1000));
  v.Field("taught_frames", f.taught_frames, "", "optional: where the objects stood when taught");
  v.Field("waypoints", f.waypoints, "", "the waypoints in time order");
}

}  // namespace

std::string TaughtMotionYaml(const skills::TaughtMotion& motion, const std::string& comment) {
  FileEntry f;
  f.format = kTaughtMotionFormat;
  f.version = 1;
  if (const auto& p = motion.taught_platform_pose(); p)
    f.taught_platform_pose = {p->x_m, p->y_m, p->phi_rad};
  for (const auto& [frame, X] : motion.taught_frame_poses()) {
    FramePoseEntry e;
    e.frame = frame;
    e.p_WF_m = X.p;
    const Eigen::Quaterniond q(X.R);
    e.quat_WF_wxyz = {q.w(), q.x(), q.y(), q.z()};
    f.taught_frames.push_back(e);
  }
  for (const skills::TaughtWaypoint& w : motion.waypoints()) {
    WaypointEntry e;
    e.t_s = w.t_s;
    e.frame = w.frame;
    e.p_FT_m = w.X_FT.p;
    const Eigen::Quaterniond q(w.X_FT.R);
    e.quat_FT_wxyz = {q.w(), q.x(), q.y(), q.z()};
    e.gripper_opening_m = w.gripper_opening_m;
    e.phase = w.phase;
    if (w.by_gui) e.source = "gui";
    f.waypoints.push_back(e);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  scenario::YamlWriter writer(out);
  writer.WriteStruct(f);
  std::ostringstream text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

void WriteTaughtMotionFile(const std::string& path, const skills::TaughtMotion& motion,
                           const std::string& comment) {
  WriteFileAtomically(path, TaughtMotionYaml(motion, comment));
}

skills::TaughtMotion ReadTaughtMotionFile(const std::string& path) {
  const YAML::Node root = scenario::LoadYamlFile(path);
  if (!root.IsMap()) {
    throw InputError(path, root.Mark().line + 1, "", "a taught-motion file must be a map of keys");
  }
  const scenario::SourceInfo source{path, {}};
  scenario::YamlReader reader(root, source, "");
  FileEntry f;
  VisitFields(reader, f);
  reader.CheckNoUnknownKeys();
  if (f.format != kTaughtMotionFormat) {
    reader.Fail(root["format"], "format",
                "'" + f.format + "' (expected '" + kTaughtMotionFormat + "')");
  }
  skills::TaughtMotion motion;
  if (!f.taught_platform_pose.empty()) {
    if (f.taught_platform_pose.size() != 3)
      reader.Fail(root["taught_platform_pose"], "taught_platform_pose",
                  std::to_string(f.taught_platform_pose.size()) +
                      " numbers (expected 3: x_m, y_m, yaw_rad)");
    motion.SetTaughtPlatformPose(
        {f.taught_platform_pose[0], f.taught_platform_pose[1], f.taught_platform_pose[2]});
  }
  for (std::size_t i = 0; i < f.taught_frames.size(); ++i) {
    const FramePoseEntry& e = f.taught_frames[i];
    const YAML::Node node = root["taught_frames"][i];
    const std::string key = "taught_frames." + std::to_string(i);
    if (e.quat_WF_wxyz.size() != 4) {
      reader.Fail(node["quat_WF_wxyz"], key + ".quat_WF_wxyz",
                  std::to_string(e.quat_WF_wxyz.size()) + " numbers (expected 4: w, x, y, z)");
    }
    const Eigen::Quaterniond q(e.quat_WF_wxyz[0], e.quat_WF_wxyz[1], e.quat_WF_wxyz[2],
                               e.quat_WF_wxyz[3]);
    if (std::abs(q.norm() - 1.0) > 1e-6)
      reader.Fail(node["quat_WF_wxyz"], key + ".quat_WF_wxyz",
                  "not a unit quaternion (expected w, x, y, z of norm 1)");
    if (e.frame.empty() || e.frame == skills::kWorldFrame)
      reader.Fail(node["frame"], key + ".frame", "an object's frame name (not empty, not W)");
    motion.SetTaughtFramePose(e.frame, Transform{q.normalized().toRotationMatrix(), e.p_WF_m});
  }
  for (std::size_t i = 0; i < f.waypoints.size(); ++i) {
    const WaypointEntry& e = f.waypoints[i];
    const YAML::Node node = root["waypoints"][i];
    const std::string key = "waypoints." + std::to_string(i);
    if (e.quat_FT_wxyz.size() != 4) {
      reader.Fail(node["quat_FT_wxyz"], key + ".quat_FT_wxyz",
                  std::to_string(e.quat_FT_wxyz.size()) + " numbers (expected 4: w, x, y, z)");
    }
    const Eigen::Quaterniond q(e.quat_FT_wxyz[0], e.quat_FT_wxyz[1], e.quat_FT_wxyz[2],
                               e.quat_FT_wxyz[3]);
    // Written with 17 digits, a unit quaternion reads back to 1e-15; an edited one to 1e-6 is
    // taken as meant to be unit and normalised.
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      std::ostringstream what;
      what << "norm " << q.norm() << " (expected a unit quaternion w, x, y, z)";
      reader.Fail(node["quat_FT_wxyz"], key + ".quat_FT_wxyz", what.str());
    }
    skills::TaughtWaypoint w;
    w.t_s = e.t_s;
    w.frame = e.frame;
    w.X_FT.p = e.p_FT_m;
    w.X_FT.R = q.normalized().toRotationMatrix();
    w.gripper_opening_m = e.gripper_opening_m;
    w.phase = e.phase;
    if (!e.source.empty() && e.source != "gui" && e.source != "led")
      reader.Fail(node["source"], key + ".source", "'" + e.source + "' (expected gui or led)");
    w.by_gui = e.source == "gui";
    try {
      motion.Append(w);
    } catch (const InputError& err) {
      reader.Fail(node, key, err.what());
    }
  }
  return motion;
}

}  // namespace clever::runner
