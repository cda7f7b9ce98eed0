#include "scan_command.h"

#include <mujoco/mujoco.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "clever/core/error.h"
#include "clever/core/number_list.h"
#include "clever/perception/pcd_io.h"
#include "clever/perception/ply_io.h"
#include "clever/perception/point_cloud.h"
#include "clever/perception/scan_info.h"
#include "clever/scenario/scenario_loader.h"
#include "clever/sensors/head_sweep_plan.h"
#include "clever/sensors/laser_range_model.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/head_sweep.h"

namespace clever::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = kPi / 180.0;

std::string UtcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Transform BodyPose(const mjData* d, int body) {
  Transform X;
  for (int r = 0; r < 3; ++r) {
    X.p[r] = d->xpos[3 * body + r];
    for (int c = 0; c < 3; ++c) X.R(r, c) = d->xmat[9 * body + 3 * r + c];
  }
  return X;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Command AddScanCommand(CLI::App* app) {
  auto o = std::make_shared<ScanOptions>();
  auto* cmd = app->add_subcommand(
      "scan",
      "take a 3D scan of a scene with the head's laser scanner swept by the tilt joint; writes "
      "DIR/scan.ply, scan.pcd (points in W) and scan.json (poses, settings, seed, true object "
      "poses)");
  cmd->add_option("SCENE_OR_SCENARIO", o->input, "model (.xml) or scenario (.yaml)")->required();
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->add_option("--seed", o->seed, "seed of the scanner noise (default 1, or the scenario's)");
  cmd->add_option("--resolution-deg", o->resolution_deg,
                  "angle between beams, deg (LMS 200: 1, 0.5, 0.25; default 0.5)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tilt-step-deg", o->tilt_step_deg,
                  "tilt between consecutive lines, deg (default 0.25)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--field-deg", o->field_deg,
                  "field of view, deg (default 180, or 100 below 0.5 deg resolution)");
  cmd->add_option("--tilt-start-deg", o->tilt_start_deg, "tilt of the first line, deg (+ down)");
  cmd->add_option("--tilt-end-deg", o->tilt_end_deg, "tilt of the last line, deg");
  cmd->add_option("--base", o->base,
                  "platform pose x,y,yaw in W (m, m, deg) to scan from (default: the scenario's "
                  "initial pose, or the origin)");
  return {cmd, [cmd, o] { return RunScan(*o, cmd->count("--seed") > 0); }};
}

int RunScan(const ScanOptions& o, bool seed_given) {
  std::string model_path = o.input;
  Pose2 base_W;
  std::vector<double> arm_q;
  std::uint64_t seed = o.seed;
  if (EndsWith(o.input, ".yaml") || EndsWith(o.input, ".yml")) {
    const scenario::Scenario s = scenario::LoadScenario(o.input);
    model_path = s.model_path;
    base_W = {s.initial.base_x_m, s.initial.base_y_m, s.initial.base_yaw_rad};
    arm_q = s.initial.arm_q_rad;
    if (!seed_given) seed = s.seed;
  } else if (!EndsWith(o.input, ".xml")) {
    throw InputError(o.input + ": expected a model (.xml) or a scenario (.yaml)");
  }
  if (!o.base.empty()) {
    const std::vector<double> b =
        ParseNumberList(o.base, 3, "--base", " (expected x,y,yaw: metres and degrees in W)");
    base_W = {b[0], b[1], b[2] * kDeg};
  }
  sim::CleverSim sim(model_path, 0.0);
  if (arm_q.empty()) {
    sim.Reset(base_W, nullptr);
  } else {
    if (arm_q.size() != sim::ArmVector::RowsAtCompileTime) {
      throw InputError(o.input + ": initial.arm_q_rad has " + std::to_string(arm_q.size()) +
                       " values (expected 7)");
    }
    const sim::ArmVector q = Eigen::Map<const sim::ArmVector>(arm_q.data());
    sim.Reset(base_W, &q);
  }

  sensors::LaserRangeModel::Params scanner;
  scanner.angular_resolution_deg = o.resolution_deg;
  scanner.field_of_view_deg = o.field_deg > 0.0 ? o.field_deg : o.resolution_deg < 0.5 ? 100 : 180;
  scanner.Validate();
  sensors::HeadSweepPlan::Params sweep;
  sweep.start_rad = o.tilt_start_deg * kDeg;
  sweep.end_rad = o.tilt_end_deg * kDeg;
  sweep.step_per_line_rad = o.tilt_step_deg * kDeg;
  sweep.line_period_s = scanner.LinePeriod_s();
  const sensors::HeadSweepPlan plan =
      sensors::HeadSweepPlan::Create(sweep, sim.model()->opt.timestep);

  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  // True poses of the free bodies at the end of the sweep (they rest; the sweep moves the head).
  perception::ScanInfo info;
  std::map<int, std::string> free_bodies;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    const int b = m->jnt_bodyid[j];
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name == nullptr) continue;
    free_bodies[b] = name;
  }
  const sim::HeadSweep taken = sim::TakeHeadSweep(&sim, plan, scanner, seed);
  for (const auto& [b, name] : free_bodies) info.X_W_objects[name] = BodyPose(d, b);

  std::vector<Eigen::Vector3d> points_W;
  std::map<std::string, int> points_on;
  for (const sim::ScanLine& line : taken.lines) {
    for (std::size_t j = 0; j < line.points_W.size(); ++j) {
      points_W.push_back(line.points_W[j]);
      const int g = line.geom_id[static_cast<std::size_t>(line.point_beam[j])];
      const int b = g >= 0 ? m->geom_bodyid[g] : -1;
      const auto it = free_bodies.find(b);
      if (it != free_bodies.end()) ++points_on[it->second];
    }
  }
  if (taken.lines.empty()) throw InputError("scan: the sweep has no lines");
  const perception::PointCloud cloud("W", std::move(points_W));
  fs::create_directories(o.out);
  const std::string ply = (fs::path(o.out) / "scan.ply").string();
  perception::WritePly(ply, cloud);
  perception::WritePcd((fs::path(o.out) / "scan.pcd").string(), cloud);

  info.cloud_file = "scan.ply";
  info.frame = "W";
  info.points = cloud.size();
  info.scene = fs::absolute(model_path).lexically_normal().string();
  info.seed = seed;
  info.written_utc = UtcNow();
  info.t_first_line_s = taken.lines.front().t_s;
  info.t_last_line_s = taken.lines.back().t_s;
  info.X_W_scanner_first = taken.lines.front().X_WL;
  info.X_W_scanner_last = taken.lines.back().X_WL;
  info.X_WP = taken.lines.front().X_WP;
  const Eigen::Vector3d x_P = info.X_WP.R.col(0);
  info.platform_pose_W = {info.X_WP.p.x(), info.X_WP.p.y(), std::atan2(x_P.y(), x_P.x())};
  info.scanner = {
      {"field_of_view_deg", scanner.field_of_view_deg},
      {"angular_resolution_deg", scanner.angular_resolution_deg},
      {"mirror_rate_hz", scanner.mirror_rate_hz},
      {"line_period_s", scanner.LinePeriod_s()},
      {"min_range_m", scanner.min_range_m},
      {"max_range_m", scanner.max_range_m},
      {"range_sigma_m", scanner.range_sigma_m},
      {"range_bias_m", scanner.range_bias_m},
      {"range_resolution_m", scanner.range_resolution_m},
      {"dropout_probability", scanner.dropout_probability},
      {"tilt_start_rad", sweep.start_rad},
      {"tilt_end_rad", sweep.end_rad},
      {"tilt_step_per_line_rad", sweep.step_per_line_rad},
      {"tilt_rate_radps", plan.rate_radps()},
      {"lines", static_cast<double>(taken.lines.size())},
  };
  perception::WriteScanInfo((fs::path(o.out) / "scan.json").string(), info);

  std::cout << "scan of " << model_path << ": " << taken.lines.size() << " lines of "
            << scanner.RayCount() << " beams (" << scanner.angular_resolution_deg << " deg, tilt "
            << o.tilt_step_deg << " deg per line), " << cloud.size() << " points, seed " << seed
            << "\n";
  for (const auto& [name, n] : points_on) std::cout << "  " << name << ": " << n << " points\n";
  std::cout << "  wrote " << ply << ", scan.pcd, scan.json\n";
  return 0;
}

}  // namespace clever::cli
