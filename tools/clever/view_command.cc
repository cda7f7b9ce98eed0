#include "view_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/number_format.h"
#include "clever/runner/metric_registry.h"
#include "clever/scenario/scenario_loader.h"
#include "expectation_plan.h"
#include "run_report.h"
#ifdef CLEVER_WITH_VIEW
#include "clever/render/run_recorder.h"
#include "clever/view/live_window.h"
#include "clever/view/view_session.h"
#endif

namespace clever::cli {
namespace {

namespace fs = std::filesystem;

struct ViewArgs {
  std::string file, out, operator_mode = "off", select, timeline, camera = "follow",
                         quality = "draft", size = "1280x800", screenshot;
  std::vector<std::string> sets;
  double fps = 30.0, slow = 0.2, max_force_N = 60.0, max_torque_Nm = 8.0, screenshot_at_s = 0.0;
  bool quit_at_end = false, paused = false, no_expect = false;
};

#ifdef CLEVER_WITH_VIEW
int RunViewCommand(const ViewArgs& a) {
  // No display: say so before anything else (never hang on a window that cannot open).
  if (const std::string why = view::DisplayProblem(); !why.empty()) {
    std::cerr << "error: clever view: " << why << "\n";
    return 2;
  }
  scenario::Scenario s = scenario::LoadScenario(a.file, a.sets);
  runner::CheckExpectationMetrics(s);
  const ExpectationPlan plan = PlanExpectations(a.file, a.sets, a.no_expect, &s);
  view::ViewOptions o;
  o.out_dir = a.out.empty() ? (fs::path("runs") / s.name).string() : a.out;
  if (a.operator_mode != "off" && a.operator_mode != "keep")
    throw InputError("--operator", 0, "", "'" + a.operator_mode + "': expected off or keep");
  o.keep_operator = a.operator_mode == "keep";
  o.select_body = a.select;
  o.record_timeline = a.timeline;
  o.camera = a.camera;
  o.quality = render::QualityFromName(a.quality);
  static const std::regex kSize("([0-9]{2,4})x([0-9]{2,4})");
  std::smatch m;
  if (!std::regex_match(a.size, m, kSize))
    throw InputError("--size", 0, "", "'" + a.size + "': expected WIDTHxHEIGHT, e.g. 1280x800");
  o.width = std::stoi(m[1].str());
  o.height = std::stoi(m[2].str());
  const auto positive = [](double v, const char* what) {
    if (!(v > 0)) throw InputError(what, 0, "", FormatNumber(v) + ": expected a number > 0");
  };
  positive(a.fps, "--fps");
  positive(a.slow, "--slow");
  positive(a.max_force_N, "--max-force");
  positive(a.max_torque_Nm, "--max-torque");
  o.fps = a.fps;
  o.slow_factor = a.slow;
  o.max_force_N = a.max_force_N;
  o.max_torque_Nm = a.max_torque_Nm;
  o.quit_at_end = a.quit_at_end;
  o.start_paused = a.paused;
  o.screenshot_path = a.screenshot;
  o.screenshot_at_s = a.screenshot_at_s;
  o.scenario_file = a.file;
  o.run.skipped_expectations = plan.skipped;
  o.run.skipped_reason = plan.reason;

  view::ViewReport report;
  try {
    report = view::RunView(s, o, std::cerr);
  } catch (const view::NoDisplayError& e) {
    std::cerr << "error: clever view: " << e.what() << "\n";
    return 2;
  }
  const runner::RunResult& r = report.last_run;
  PrintRunResult(s, r, plan, o.out_dir, std::cout);
  std::cout << "  view: " << report.frames << " frames in " << FormatFixed(report.running_wall_s, 1)
            << " s of running wall time: " << FormatFixed(report.frames_per_s(), 1)
            << " frames/s; real-time factor " << FormatFixed(report.real_time_factor(), 3) << " ("
            << report.catch_ups << " catch-ups); " << report.disturbances << " disturbance(s) ("
            << (fs::path(o.out_dir) / "disturbances.csv").string() << ")\n";
  if (!o.record_timeline.empty()) {
    const std::string abs = fs::absolute(o.record_timeline).lexically_normal().string();
    std::cout << "  timeline: " << o.record_timeline << " (" << report.timeline_rows
              << " rows); replay it headless with\n    clever run " << a.file
              << " --set 'operator.segments=[{start_s: 0, duration_s: 1000000, frame: world, "
                 "shape: recorded, file: "
              << abs << "}]' --set duration_s=" << FormatNumber(r.sim_time_s) << "\n";
  }
  int code = 0;
  if (report.quit_by_user) {
    std::cout << "stopped by the user at t = " << FormatFixed(r.sim_time_s, 3) << " s\n";
  } else {
    code = r.passed ? 0 : 1;
    PrintVerdict(code, std::cout);
  }
  return code;
}
#else
int RunViewCommand(const ViewArgs&) {
  std::cerr << "error: clever view: this clever was built without GLFW (Debian libglfw3-dev; "
               "CMake option CLEVER_WITH_VIEW)\n";
  return 2;
}
#endif

}  // namespace

Command AddViewCommand(CLI::App* app) {
  auto a = std::make_shared<ViewArgs>();
  auto* v = app->add_subcommand(
      "view", "run a scenario live in a window; the mouse pushes the gripper (docs/view.md)");
  v->add_option("FILE", a->file, "scenario YAML file")->required();
  v->add_option("--out", a->out, "output directory (default runs/<scenario>/)");
  v->add_option("--set", a->sets, "override a scenario key: key.path=value (repeatable)");
  v->add_option("--operator", a->operator_mode,
                "off (default): the mouse is the only hand; keep: the scenario's operator plays "
                "and the mouse adds to it");
  v->add_option("--select", a->select, "a body selected from the start, e.g. gripper");
  v->add_option("--record-timeline", a->timeline,
                "write the hand's wrench at the TCP over time (CSV) for a headless replay");
  v->add_option("--camera", a->camera, "follow (default), top or a camera of the model");
  v->add_option("--quality", a->quality, "draft (default), high or best");
  v->add_option("--size", a->size, "window size WIDTHxHEIGHT (default 1280x800)");
  v->add_option("--fps", a->fps, "frames drawn per second at most (default 30)");
  v->add_option("--slow", a->slow, "simulated seconds per second in slow motion (S; default 0.2)");
  v->add_option("--max-force", a->max_force_N,
                "limit of the mouse's force on the gripper, N (default 60)");
  v->add_option("--max-torque", a->max_torque_Nm,
                "limit of its moment about the TCP, N m (default 8)");
  v->add_flag("--quit-at-end", a->quit_at_end, "close the window when the run ends");
  v->add_flag("--paused", a->paused, "start paused");
  v->add_flag("--no-expect", a->no_expect, "evaluate none of the scenario's expectations");
  v->add_option("--screenshot", a->screenshot, "write the window as PNG at --screenshot-at");
  v->add_option("--screenshot-at", a->screenshot_at_s,
                "simulated time of the screenshot, s (default 0)");
  Command c;
  c.app = v;
  c.run = [a] { return RunViewCommand(*a); };
  return c;
}

}  // namespace clever::cli
