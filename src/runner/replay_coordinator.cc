#include "clever/runner/replay_coordinator.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/perception/cloud_file.h"
#include "clever/perception/ply_io.h"
#include "clever/runner/localisation_file.h"
#include "clever/runner/taught_motion_file.h"
#include "clever/scenario/yaml_reader.h"
#include "clever/sim/arm_chain.h"

namespace fs = std::filesystem;

namespace clever::runner {
namespace {

constexpr double kDeg = kPi / 180.0;

skills::ReplayParams ParamsOf(const scenario::Scenario& s, const skills::TaughtMotion& motion) {
  const auto& r = s.replay;
  skills::ReplayParams p;
  p.control_period_s = static_cast<double>(std::max<std::int64_t>(
                           1, TicksOf(1.0 / s.control.f_c_hz, s.timestep_s))) *
                       s.timestep_s;
  for (std::size_t i = 0; i < r.scan.arm_offset_rad.size() && i < 7; ++i)
    p.scan_offset_rad[static_cast<int>(i)] = r.scan.arm_offset_rad[i];
  p.joint_speed_radps = r.joint_speed_radps;
  p.max_tracking_error_m = r.max_tracking_error_m;
  p.max_wait_s = r.max_wait_s;
  p.move_platform = r.move_platform;
  p.platform_speed_mps = r.platform_speed_mps;
  p.min_drive_m = r.min_drive_m;
  p.max_drive_m = r.max_drive_m;
  p.max_turn_deg = r.max_turn_deg;
  p.platform_turn_speed_radps = r.turn_speed_radps;
  for (const std::string& f : motion.frames()) {
    if (f != skills::kWorldFrame) p.object_frame = f;
  }
  p.X_WO_guess.p = Eigen::Vector3d(r.guess[0], r.guess[1], r.guess[2]);
  p.X_WO_guess.R =
      Eigen::AngleAxisd(r.guess[3] * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.localiser.roi_half_size_m = r.roi_half_size_m;
  p.localiser.search_radius_m = r.search_radius_m;
  p.localiser.yaw_hypotheses = r.yaw_hypotheses;
  p.localiser.visible_only = r.visible_only;
  p.localiser.icp.keep_height = r.keep_height;
  p.localiser.recognition.max_mse_m2 = r.max_mse_m2;
  p.localiser.recognition.max_surface_mse_m2 = r.max_surface_mse_m2;
  p.localiser.recognition.min_inlier_fraction = r.min_inlier_fraction;
  p.localiser.use_free_space = r.free_space;
  p.localiser.free_space_tolerance = r.free_space_tolerance;
  p.localiser.check_above_model = r.above_model;
  p.localiser.max_above_model_fraction = r.max_above_model_fraction;
  p.grasp_about_axis = r.grasp_about_axis;
  p.max_feature_turn_deg = r.max_feature_turn_deg;
  p.finger_clearance_m = r.finger_clearance_m;
  p.localiser.seed = s.seed;
  return p;
}

skills::TaughtMotion ReadMotion(const scenario::Scenario& s) {
  skills::TaughtMotion m = ReadTaughtMotionFile(s.replay.taught_path);
  if (m.empty())
    throw InputError(s.replay.taught_path, 0, "waypoints", "the taught motion has no waypoints");
  return m;
}

perception::PointCloud ReadModel(const scenario::Scenario& s) {
  perception::PointCloud model = perception::ReadCloudFile(s.replay.model_path);
  if (model.size() < 10)
    throw InputError(s.replay.model_path, 0, "",
                     std::to_string(model.size()) + " points (expected at least 10 for a model)");
  return model;
}

Transform ReadTruth(const std::string& path, const std::string& body) {
  const YAML::Node root = scenario::LoadYamlFile(path);
  auto vec = [&](const char* key, std::size_t n) {
    const YAML::Node v = root[key];
    if (!v || !v.IsSequence() || v.size() != n)
      throw InputError(path, root.Mark().line + 1, key,
                       "expected a list of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const auto& x : v) out.push_back(x.as<double>());
    return out;
  };
  if (!root["body"] || root["body"].as<std::string>() != body)
    throw InputError(path, 0, "body", "expected the truth body '" + body + "'");
  const auto p = vec("p_BO_m", 3);
  const auto q = vec("quat_BO_wxyz", 4);
  Transform X;
  X.p = Eigen::Vector3d(p[0], p[1], p[2]);
  X.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return X;
}

// The heading of a frame's x axis in W's x-y plane.
double ToolYawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

int BodyOf(const sim::CleverSim& sim, const scenario::Scenario& s, const std::string& body,
           const std::string& key) {
  if (body.empty()) return -1;
  try {
    return sim.BodyId(body);
  } catch (const InputError&) {
    throw InputError(s.source_file, 0, key,
                     "the model '" + sim.model_path() + "' has no body '" + body + "'");
  }
}

std::optional<Transform> ReadTruthOf(const scenario::Scenario& s) {
  if (s.replay.truth_body.empty()) return std::nullopt;
  const std::string sidecar =
      fs::path(s.replay.model_path).replace_extension(".truth.yaml").string();
  if (!fs::is_regular_file(sidecar))
    throw InputError(s.source_file, 0, "replay.truth_body",
                     "the model's truth sidecar '" + sidecar + "' does not exist");
  // Another object of the same make: the model frame sits in it as in the one the sidecar names.
  return ReadTruth(sidecar, s.replay.truth_sidecar_body.empty() ? s.replay.truth_body
                                                                : s.replay.truth_sidecar_body);
}

}  // namespace

ReplayCoordinator::ReplayCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim)
    : rs_(s.replay),
      truth_body_(BodyOf(sim, s, s.replay.truth_body, "replay.truth_body")),
      container_body_(BodyOf(sim, s, s.replay.container_body, "replay.container_body")),
      X_BO_(ReadTruthOf(s)),
      replay_([&] {
        skills::TaughtMotion motion = ReadMotion(s);
        skills::ReplayParams p = ParamsOf(s, motion);
        if (!s.replay.guess_body.empty()) {
          // The hint: the named body's true model frame now, moved by the offset (its height from
          // `guess`). The truth sidecar gives the model frame in the body (the loader requires it).
          const int b = BodyOf(sim, s, s.replay.guess_body, "replay.guess_body");
          const Transform X_WO_true = sim.BodyPose_W(b) * *X_BO_;
          const auto& o = s.replay.guess_offset;
          const double dx = o.size() == 3 ? o[0] : 0.0;
          const double dy = o.size() == 3 ? o[1] : 0.0;
          const double dyaw = o.size() == 3 ? o[2] * kDeg : 0.0;
          const double yaw = ToolYawOf(X_WO_true.R) + dyaw;
          p.X_WO_guess.p =
              Eigen::Vector3d(X_WO_true.p.x() + dx, X_WO_true.p.y() + dy, s.replay.guess[2]);
          p.X_WO_guess.R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
        return skills::Replay(p, std::move(motion), sim::BuildArmChain(sim), ReadModel(s));
      }()) {
  const std::int64_t ct = std::max<std::int64_t>(1, TicksOf(1.0 / s.control.f_c_hz, s.timestep_s));
  const std::int64_t k = TicksOf(rs_.start_s, s.timestep_s);
  start_at_tick_ = (k + ct - 1) / ct * ct;
}

SkillStatus ReplayCoordinator::BeginPeriod(const ControlInput& in, SkillHost& /*host*/,
                                           PeriodClaim& claim) {
  if (!started_ && in.tick >= start_at_tick_ && claim.arm_taken_by == nullptr) {
    replay_.Start(in.q_goal_prev);
    started_ = true;
  }
  claim.has_arm = started_;
  return SkillStatus::Ok();
}

SkillStatus ReplayCoordinator::EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                                         ControlOutput& out) {
  if (!has_arm) return SkillStatus::Ok();
  skills::Replay::Input ri;
  ri.t_s = in.t_s;
  ri.q = in.q;
  ri.q_goal_prev = in.q_goal_prev;
  ri.p_W = in.p_W;
  const skills::Replay::Output ro = replay_.Step(ri);
  if (ro.request_scan) host.RequestHeadScan(name(), rs_.scan);
  out.q_goal = ro.q_goal;
  out.mode = kMode;
  if (ro.gripper_command_m >= 0.0) out.gripper_command_m = ro.gripper_command_m;
  out.v_lin_mps = ro.v_lin_mps;
  out.v_rot_radps = ro.v_rot_radps;
  return SkillStatus::Ok();
}

void ReplayCoordinator::OnHeadScan(const HeadScan& scan, const Pose2& p_W) {
  scan_taken_ = true;
  // The rays of the free space start where the scanner was: the mean of its first and last
  // line's positions is within half its travel during the sweep of every line's (the first's
  // alone is what orients the normals, and stays so without free space).
  const Eigen::Vector3d viewpoint_P =
      rs_.free_space ? Eigen::Vector3d(0.5 * (scan.X_PL_first.p + scan.X_PL_last.p))
                     : scan.viewpoint_P;
  replay_.OnScan(scan.cloud_P, viewpoint_P, p_W);
}

void ReplayCoordinator::WriteOutputs(const std::string& dir) const {
  const auto& loc = replay_.localisation();
  if (!loc) return;
  LocalisationRecord record;
  record.recognised = loc->recognised();
  record.status = perception::ToString(loc->recognition.status);
  record.X_WO = loc->X_SO();
  record.mse_m2 = loc->recognition.icp.mse_m2;
  record.surface_mse_m2 = loc->recognition.icp.surface_mse_m2;
  record.inlier_fraction = loc->recognition.icp.inlier_fraction;
  record.hypotheses = loc->hypotheses;
  WriteLocalisationFile((fs::path(dir) / "localisation.yaml").string(), record);
}

void ReplayCoordinator::AddMetrics(std::map<std::string, double>& m) {
  m["replay_phase"] = static_cast<double>(static_cast<int>(replay_.phase()));
  m["replay_failure"] = static_cast<double>(static_cast<int>(replay_.failure()));
  m["replay_done"] = replay_.phase() == skills::ReplayPhase::kDone ? 1.0 : 0.0;
  m["replay_max_tracking_error_m"] = replay_.max_tracking_error_m();
  m["replay_waited_s"] = replay_.waited_s();
  m["replay_drive_m"] = replay_.object_drive_m();
  m["replay_turn_deg"] = replay_.object_turn_rad() / kDeg;
  m["replay_placement_mismatch_m"] = replay_.placement_mismatch_m();
  m["replay_done_s"] = replay_.done_s();
  const auto& loc = replay_.localisation();
  m["replay_recognised"] = loc && loc->recognised() ? 1.0 : 0.0;
  m["replay_icp_mse_m2"] = loc ? loc->recognition.icp.mse_m2 : -1.0;
  m["replay_icp_surface_mse_m2"] = loc ? loc->recognition.icp.surface_mse_m2 : -1.0;
  m["replay_icp_inlier_fraction"] = loc ? loc->recognition.icp.inlier_fraction : 0.0;
  m["replay_icp_hypotheses"] = loc ? loc->hypotheses : 0.0;
  m["replay_free_space_fraction"] = loc ? loc->free_space_fraction : -1.0;
  m["replay_above_model_fraction"] = loc ? loc->above_model_fraction : -1.0;
  m["replay_grasp_turn_deg"] = replay_.grasp_turn_rad() / kDeg;
  m["replay_grasp_obstacle_points"] = replay_.grasp_obstacle_points();
  if (loc && X_BO_ && X_WB_at_scan_) {
    const Transform X_WO_true = *X_WB_at_scan_ * *X_BO_;
    const Transform& X_WO = loc->X_SO();
    m["localisation_position_error_m"] = (X_WO.p - X_WO_true.p).norm();
    const Eigen::AngleAxisd d(X_WO_true.R.transpose() * X_WO.R);
    m["localisation_angle_error_deg"] = std::abs(d.angle()) / kDeg;
  } else {
    m["localisation_position_error_m"] = -1.0;
    m["localisation_angle_error_deg"] = -1.0;
  }
  if (X_WB_end_ && X_WC_end_ && rs_.container_inside_m.size() == 3) {
    const Eigen::Vector3d p_C = X_WC_end_->inverse() * X_WB_end_->p;
    const bool inside = std::abs(p_C.x()) <= rs_.container_inside_m[0] &&
                        std::abs(p_C.y()) <= rs_.container_inside_m[1] && p_C.z() >= -0.01 &&
                        p_C.z() <= rs_.container_inside_m[2];
    // Upright: the object's z axis within 10 degrees of W's.
    const double tilt_deg = std::acos(std::clamp(X_WB_end_->R(2, 2), -1.0, 1.0)) / kDeg;
    m["object_in_container"] = inside ? 1.0 : 0.0;
    m["object_tilt_deg"] = tilt_deg;
    m["object_upright"] = tilt_deg <= 10.0 ? 1.0 : 0.0;
  }
}

}  // namespace clever::runner
