// Cost of the simulated laser scans against physics steps on the factory hall scene:
//   1. a bare mj_step from the home keyframe,
//   2. one scan line of the head scanner (site scanner3d, 361 beams at 0.5 deg) and of the
//      platform laser (site laser), cast at the home state,
//   3. one full 3D sweep as Clever takes it (sensors::HeadSweepPlan defaults: 81 lines over 2.6 s
//      of tilt motion): the run with its lines against the same run of CleverSim::Step() alone.
// Prints each time (thread CPU time), best of N interleaved repeats, and the ratios.
// Usage: scan_bench [MODEL.xml] [--repeats N]
#include <mujoco/mujoco.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "clever/sensors/head_sweep_plan.h"
#include "clever/sensors/laser_range_model.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/laser_scanner.h"
#include "clever/sim/mujoco_handles.h"

namespace {

/// Thread CPU time: on a shared, loaded machine it is much steadier than wall time.
struct ThreadClock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};
using Clock = ThreadClock;
using clever::sensors::HeadSweepPlan;
using clever::sensors::LaserRangeModel;

double Seconds(Clock::time_point t0) { return Clock::now() - t0; }

double BareStep_s(const std::string& path, int nstep) {
  clever::sim::ModelPtr m = clever::sim::LoadModel(path);
  clever::sim::DataPtr d(mj_makeData(m.get()));
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
  if (key >= 0) mj_resetDataKeyframe(m.get(), d.get(), key);
  const auto t0 = Clock::now();
  for (int i = 0; i < nstep; ++i) mj_step(m.get(), d.get());
  return Seconds(t0) / nstep;
}

double Line_s(const std::string& path, const std::string& site, int nline) {
  clever::sim::CleverSim sim(path, 0.0);
  sim.Reset(clever::Pose2{}, nullptr);
  clever::sim::LaserScanner scanner(sim.model(), site, LaserRangeModel::Params(), 1);
  clever::sim::ScanLine line;
  scanner.Scan(sim.data(), &line);  // grow the buffers
  const auto t0 = Clock::now();
  std::size_t points = 0;
  for (int i = 0; i < nline; ++i) {
    scanner.Scan(sim.data(), &line);
    points += line.points_W.size();
  }
  const double s = Seconds(t0) / nline;
  if (points == 0) std::cerr << "warning: " << site << " saw nothing\n";
  return s;
}

struct SweepTimes {
  double with_lines_s = 0.0;
  double steps_only_s = 0.0;
  double lines_only_s = 0.0;  ///< time inside LaserScanner::Scan
  int ticks = 0;
  double dt_s = 0.0;
  int lines = 0;
  std::size_t points = 0;
};

SweepTimes Sweep(const std::string& path) {
  SweepTimes t;
  for (const bool scan : {false, true}) {
    clever::sim::CleverSim sim(path, 0.0);
    sim.Reset(clever::Pose2{}, nullptr);
    const mjModel* m = sim.model();
    const int tilt_act = clever::sim::RequireId(m, mjOBJ_ACTUATOR, "tilt_act", path);
    const HeadSweepPlan plan = HeadSweepPlan::Create(HeadSweepPlan::Params(), m->opt.timestep);
    clever::sim::LaserScanner head(m, "scanner3d", LaserRangeModel::Params(), 1);
    std::vector<clever::sim::ScanLine> lines(plan.lines().size());
    double in_scan_s = 0.0;
    const auto t0 = Clock::now();
    for (int i = 0; i < plan.duration_ticks(); ++i) {
      sim.mutable_data()->ctrl[tilt_act] = plan.GoalAtTick_rad(i);
      sim.Step();
      const int k = plan.LineAtTick(i);
      if (scan && k >= 0) {
        const auto ts = Clock::now();
        head.Scan(sim.data(), &lines[static_cast<std::size_t>(k)]);
        in_scan_s += Seconds(ts);
      }
    }
    const double total_s = Seconds(t0);
    if (scan) {
      t.with_lines_s = total_s;
      t.lines_only_s = in_scan_s;
      t.lines = static_cast<int>(lines.size());
      t.points = clever::sim::PointsW(lines).size();
    } else {
      t.steps_only_s = total_s;
    }
    t.ticks = plan.duration_ticks();
    t.dt_s = m->opt.timestep;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(CLEVER_SOURCE_DIR) + "/models/scenes/factory_hall.xml";
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::stoi(argv[++i]));
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: scan_bench [MODEL.xml] [--repeats N]\n";
      return 0;
    } else {
      path = a;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  double step_s = inf, head_line_s = inf, laser_line_s = inf;
  SweepTimes best;
  best.with_lines_s = best.steps_only_s = best.lines_only_s = inf;
  for (int r = 0; r < repeats; ++r) {
    step_s = std::min(step_s, BareStep_s(path, 5000));
    head_line_s = std::min(head_line_s, Line_s(path, "scanner3d", 2000));
    laser_line_s = std::min(laser_line_s, Line_s(path, "laser", 2000));
    const SweepTimes s = Sweep(path);
    best.with_lines_s = std::min(best.with_lines_s, s.with_lines_s);
    best.steps_only_s = std::min(best.steps_only_s, s.steps_only_s);
    best.lines_only_s = std::min(best.lines_only_s, s.lines_only_s);
    best.ticks = s.ticks;
    best.dt_s = s.dt_s;
    best.lines = s.lines;
    best.points = s.points;
  }
  std::printf("model %s, best of %d\n", path.c_str(), repeats);
  std::printf("bare mj_step                         %8.1f us\n", step_s * 1e6);
  std::printf("scan line, scanner3d (361 beams)     %8.1f us  = %5.2f mj_step\n", head_line_s * 1e6,
              head_line_s / step_s);
  std::printf("scan line, laser (361 beams)         %8.1f us  = %5.2f mj_step\n",
              laser_line_s * 1e6, laser_line_s / step_s);
  std::printf("3D sweep: %d lines, %zu points, %d ticks (%.2f s simulated)\n", best.lines,
              best.points, best.ticks, best.ticks * best.dt_s);
  std::printf("  its %d lines                       %8.2f ms  = %5.1f mj_step\n", best.lines,
              best.lines_only_s * 1e3, best.lines_only_s / step_s);
  std::printf("  CleverSim::Step x %d               %8.2f ms\n", best.ticks,
              best.steps_only_s * 1e3);
  std::printf("  the same with the lines            %8.2f ms  (%+.1f %% for the scan)\n",
              best.with_lines_s * 1e3, 100.0 * (best.with_lines_s / best.steps_only_s - 1.0));
  return 0;
}
