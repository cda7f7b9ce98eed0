#include "clever/runner/teach_coordinator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "clever/control/dls_ik.h"
#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/core/number_format.h"
#include "clever/perception/ply_io.h"
#include "clever/runner/taught_motion_file.h"
#include "clever/sim/arm_chain.h"
#include "clever/skills/replay.h"

namespace fs = std::filesystem;

namespace clever::runner {
namespace {

skills::TeachingParams TeachingParamsOf(const scenario::TeachSettings& t) {
  skills::TeachingParams p;
  p.object_frame = t.object_frame;
  p.object_phases = t.object_phases;
  return p;
}

ArmVector OffsetsOf(const std::vector<double>& v) {
  ArmVector q = ArmVector::Zero();
  for (std::size_t i = 0; i < v.size() && i < 7; ++i) q[static_cast<int>(i)] = v[i];
  return q;
}

std::string PoseYaml(const Transform& X, const std::string& p_key, const std::string& q_key) {
  const Eigen::Quaterniond q(X.R);
  std::ostringstream o;
  o.precision(17);
  o << p_key << ": [" << X.p.x() << ", " << X.p.y() << ", " << X.p.z() << "]\n"
    << q_key << ": [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]\n";
  return o.str();
}

}  // namespace

TeachCoordinator::TeachCoordinator(const scenario::Scenario& s, const sim::CleverSim& sim)
    : ts_(s.teach),
      dt_s_(s.timestep_s),
      control_ticks_(std::max<std::int64_t>(1, TicksOf(1.0 / s.control.f_c_hz, s.timestep_s))),
      max_opening_m_(sim.geometry().gripper_max_opening_m),
      chain_(sim::BuildArmChain(sim)),
      teaching_(TeachingParamsOf(s.teach)),
      opening_cmd_m_(s.initial.gripper_opening_m),
      qd_max_radps_(s.arm_bridge.bridge.qd_max_radps) {
  if (!ts_.truth_body.empty()) {
    try {
      truth_body_ = sim.BodyId(ts_.truth_body);
    } catch (const InputError&) {
      throw InputError(s.source_file, 0, "teach.truth_body",
                       "the model '" + sim.model_path() + "' has no body '" + ts_.truth_body + "'");
    }
  }
  const std::int64_t k = TicksOf(ts_.start_s, dt_s_);
  start_at_tick_ = (k + control_ticks_ - 1) / control_ticks_ * control_ticks_;
}

void TeachCoordinator::OnEvent(std::int64_t /*tick*/, const scenario::Event& event) {
  switch (event.action) {
    case scenario::EventAction::kCloseGripper:
      opening_cmd_m_ = 0.0;
      break;
    case scenario::EventAction::kOpenGripper:
      opening_cmd_m_ = max_opening_m_;
      break;
    case scenario::EventAction::kSetGripper:
      opening_cmd_m_ = event.value;
      break;
    default:
      break;
  }
}

ArmVector TeachCoordinator::StepTowards(const ArmVector& goal, const ArmVector& target) const {
  const double max_step = ts_.scan.joint_speed_radps * static_cast<double>(control_ticks_) * dt_s_;
  const ArmVector d = target - goal;
  const double largest = d.cwiseAbs().maxCoeff();
  if (largest <= max_step) return target;
  return goal + d * (max_step / largest);
}

Transform TeachCoordinator::ToolPose_W(const ControlInput& in) const {
  return ToolPoseAt_W(in.q, in.p_W);
}

Transform TeachCoordinator::ToolPoseAt_W(const ArmVector& q, const Pose2& p_W) const {
  return skills::Replay::PlatformPose(p_W) * chain_.ForwardKinematics(Eigen::VectorXd(q));
}

std::string TeachCoordinator::StartGuiMove(const ControlInput& in) {
  const scenario::GuiWaypoint& g = ts_.gui_waypoints[gui_next_];
  const std::string key = "teach.gui_waypoints." + std::to_string(gui_next_);
  const ArmVector q0 = in.q_goal_prev;
  ArmVector q_goal = ArmVector::Zero();
  if (!g.q_rad.empty()) {
    q_goal = OffsetsOf(g.q_rad);
    X_WT_gui_goal_ = ToolPoseAt_W(q_goal, in.p_W);
  } else {
    // The GUI sets the tool's position and heading; its tilt stays as it is (pointing down).
    const Transform X_WT_now = ToolPoseAt_W(q0, in.p_W);
    X_WT_gui_goal_.p = Eigen::Vector3d(g.tool_W[0], g.tool_W[1], g.tool_W[2]);
    const double turn_rad = WrapAngle(g.tool_W[3] - ToolYaw_rad(X_WT_now.R));
    X_WT_gui_goal_.R =
        Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_WT_now.R;
    control::DlsIk::Params ikp;
    ikp.max_iterations = 400;
    ikp.max_joint_step_rad = 6.0;  // the whole move's goal at once; the GuiMove paces it
    ikp.q_pref_rad = Eigen::VectorXd(q0);
    ikp.elbow_joint = 3;
    const control::DlsIk ik(chain_, ikp);
    const Transform X_PT = skills::Replay::PlatformPose(in.p_W).inverse() * X_WT_gui_goal_;
    const control::DlsIk::Result r = ik.Solve(X_PT, Eigen::VectorXd(q0));
    if (r.position_error_m > 1e-3 || r.orientation_error_rad > 0.01) {
      std::ostringstream why;
      why << key << ": the goal (" << FormatNumber(g.tool_W[0]) << ", " << FormatNumber(g.tool_W[1])
          << ", " << FormatNumber(g.tool_W[2])
          << ") m is out of the arm's reach from its posture at t = " << FormatNumber(in.t_s)
          << " s (IK ends " << FormatQuantity(r.position_error_m, "m") << " and "
          << FormatQuantity(r.orientation_error_rad, "rad") << " from it)";
      return why.str();
    }
    q_goal = r.q;
  }
  gui_move_.emplace(q0, q_goal, g.duration_s, qd_max_radps_,
                    static_cast<double>(control_ticks_) * dt_s_);
  gui_period_ = 0;
  return "";
}

SkillStatus TeachCoordinator::BeginPeriod(const ControlInput& in, SkillHost& /*host*/,
                                          PeriodClaim& claim) {
  if (stage_ == Stage::kWaiting && in.tick >= start_at_tick_ && claim.arm_taken_by == nullptr) {
    q_start_ = in.q_goal_prev;
    goal_ = q_start_;
    q_scan_ = q_start_ + OffsetsOf(ts_.scan.arm_offset_rad);
    stage_ = Stage::kToScanPose;
  }
  // Back at the start posture: the controllers take over from here.
  if (stage_ == Stage::kBack && goal_ == q_start_ &&
      (in.q - q_start_).cwiseAbs().maxCoeff() <= 0.005) {
    stage_ = Stage::kLeading;
    claim.released_arm = true;
  }
  // A crude move of the GUI is done one period after its last goal (the bridge has carried the
  // arm there): how far the TCP is from the goal, then the arm goes back to the guidance.
  if (stage_ == Stage::kGui && gui_period_ > gui_move_->periods()) {
    const double error_m = (ToolPose_W(in).p - X_WT_gui_goal_.p).norm();
    gui_max_error_m_ = std::max(gui_max_error_m_, error_m);
    if (error_m > ts_.gui_waypoints[gui_next_].tolerance_m) ++gui_off_goal_;
    ++gui_done_;
    ++gui_next_;
    gui_move_.reset();
    stage_ = Stage::kLeading;
    claim.released_arm = true;
  }
  if (stage_ == Stage::kLeading && gui_next_ < ts_.gui_waypoints.size() &&
      in.t_s + 1e-9 >= ts_.gui_waypoints[gui_next_].at_s && claim.arm_taken_by == nullptr) {
    if (std::string why = StartGuiMove(in); !why.empty()) return SkillStatus::Fail(why);
    stage_ = Stage::kGui;
    claim.released_arm = false;
  }
  claim.has_arm = stage_ == Stage::kToScanPose || stage_ == Stage::kScanning ||
                  stage_ == Stage::kBack || stage_ == Stage::kGui;
  return SkillStatus::Ok();
}

SkillStatus TeachCoordinator::EndPeriod(const ControlInput& in, bool has_arm, SkillHost& host,
                                        ControlOutput& out) {
  if (!failure_.empty()) return SkillStatus::Fail(failure_);
  if (has_arm) {
    switch (stage_) {
      case Stage::kToScanPose:
        goal_ = StepTowards(goal_, q_scan_);
        if (goal_ == q_scan_ && (in.q - q_scan_).cwiseAbs().maxCoeff() <= 0.005) {
          stage_ = Stage::kScanning;
          pending_scan_t_s_ = in.t_s;
          host.RequestHeadScan(name(), ts_.scan);
        }
        break;
      case Stage::kBack:
        goal_ = StepTowards(goal_, q_start_);
        break;
      case Stage::kGui: {
        ++gui_period_;
        const ArmVector next = gui_move_->GoalAt(gui_period_);
        gui_max_joint_step_rad_ =
            std::max(gui_max_joint_step_rad_, (next - in.q_goal_prev).cwiseAbs().maxCoeff());
        goal_ = next;
        break;
      }
      default:
        break;
    }
    out.q_goal = goal_;
    out.mode = kMode;
  }
  // Recording: from the first phase mark to end_s, once per control period.
  const double t0 = ts_.phases.front().at_s;
  if (in.t_s + 1e-9 < t0 || (ts_.end_s > 0.0 && in.t_s > ts_.end_s + 1e-9))
    return SkillStatus::Ok();
  if (stage_ != Stage::kLeading && stage_ != Stage::kGui) {
    std::ostringstream why;
    why << "teach: the recording begins at t = " << FormatNumber(t0)
        << " s (teach.phases.0.at_s) before the model was scanned and the arm given back ("
        << (model_ ? "back at its posture" : "scanning") << "); start the phases later";
    return SkillStatus::Fail(why.str());
  }
  const bool by_gui = stage_ == Stage::kGui;
  std::string phase = ts_.phases.front().phase;
  if (by_gui) {
    phase = ts_.gui_waypoints[gui_next_].phase;
  } else {
    for (const auto& m : ts_.phases) {
      if (m.at_s <= in.t_s + 1e-9) phase = m.phase;
    }
  }
  teaching_.Record(in.t_s - t0, ToolPose_W(in), opening_cmd_m_, phase, by_gui);
  return SkillStatus::Ok();
}

void TeachCoordinator::OnHeadScan(const HeadScan& scan, const Pose2& p_W) {
  if (stage_ != Stage::kScanning) return;
  const Transform X_WP = skills::Replay::PlatformPose(p_W);
  const perception::PointCloud cloud_W = scan.cloud_P.Transformed(X_WP, "W");
  perception::ObjectModelParams mp;
  mp.box.min_B_m = Eigen::Vector3d(ts_.crop_m[0], ts_.crop_m[1], ts_.crop_m[2]);
  mp.box.max_B_m = Eigen::Vector3d(ts_.crop_m[3], ts_.crop_m[4], ts_.crop_m[5]);
  try {
    model_ = perception::MakeObjectModel(cloud_W, X_WP * scan.viewpoint_P, mp);
  } catch (const InputError& e) {
    failure_ =
        std::string("teach: the object's model could not be cut from the scan (teach.crop_m): ") +
        e.what();
    return;
  }
  teaching_.SetObjectPose(model_->X_FO);
  teaching_.SetPlatformPose(p_W);
  scan_done_s_ = scan.t_last_s;
  stage_ = Stage::kBack;
}

void TeachCoordinator::AddMetrics(std::map<std::string, double>& metrics) {
  metrics["teach_scanned"] = model_ ? 1.0 : 0.0;
  metrics["teach_model_points"] = model_ ? static_cast<double>(model_->model_O.size()) : 0.0;
  metrics["teach_waypoints"] = static_cast<double>(teaching_.motion().waypoints().size());
  metrics["teach_duration_s"] = teaching_.motion().empty() ? 0.0 : teaching_.motion().duration_s();
  if (!ts_.gui_waypoints.empty()) {
    std::size_t by_gui = 0;
    for (const auto& w : teaching_.motion().waypoints()) by_gui += w.by_gui ? 1 : 0;
    metrics["teach_gui_moves_done"] = gui_done_;
    metrics["teach_gui_moves_missing"] = static_cast<double>(ts_.gui_waypoints.size()) - gui_done_;
    metrics["teach_gui_max_error_m"] = gui_max_error_m_;
    metrics["teach_gui_moves_off_goal"] = gui_off_goal_;
    metrics["teach_gui_max_joint_speed_radps"] =
        gui_max_joint_step_rad_ / (static_cast<double>(control_ticks_) * dt_s_);
    metrics["teach_gui_waypoints"] = static_cast<double>(by_gui);
  }
}

std::string TeachCoordinator::Problem() const {
  if (!model_)
    return "teach: nothing was taught: the object's model was not scanned by the end of the run";
  if (teaching_.motion().empty())
    return "teach: nothing was taught: no waypoint recorded (teach.phases begin after the run "
           "ends)";
  return "";
}

void TeachCoordinator::WriteOutputs(const std::string& dir,
                                    const std::string& scenario_file) const {
  if (const std::string why = Problem(); !why.empty()) throw RunError(why);
  const Eigen::Vector3d& p = model_->X_FO.p;
  std::ostringstream comment;
  comment << (ts_.gui_waypoints.empty()
                  ? "Taught by compliant motion in "
                  : "Taught by crude moves of the GUI (source: gui) and compliant motion in ")
          << fs::path(scenario_file).filename().string() << ". Frame '" << ts_.object_frame
          << "': the model's frame O (model.ply), found at (" << FormatNumber(p.x()) << ", "
          << FormatNumber(p.y()) << ", " << FormatNumber(p.z()) << ") m in W when taught.";
  WriteTaughtMotionFile((fs::path(dir) / "taught.yaml").string(), teaching_.motion(),
                        comment.str());
  perception::WritePly((fs::path(dir) / "model.ply").string(), model_->model_O);
  if (truth_body_ >= 0 && X_WB_at_scan_) {
    // Ground truth for evaluation only: where O sits in the object's body frame.
    const Transform X_BO = X_WB_at_scan_->inverse() * model_->X_FO;
    std::string text =
        "# Ground truth for evaluation only (never read by the robot): the model\n"
        "# frame O's pose in the object's MJCF body at the scan.\nbody: " +
        ts_.truth_body + "\n";
    text += PoseYaml(X_BO, "p_BO_m", "quat_BO_wxyz");
    WriteFileAtomically((fs::path(dir) / "model.truth.yaml").string(), text);
  }
}

}  // namespace clever::runner
