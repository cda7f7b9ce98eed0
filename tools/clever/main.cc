// The `clever` command line: a thin shell over clever::scenario and clever::runner.
// Exit codes: 0 all expectations held; 1 the run failed or an expectation failed; 2 bad input.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <system_error>

#include "clever/build_info.h"
#include "clever/core/error.h"
#include "clever/core/number_format.h"
#include "clever/runner/golden.h"
#include "clever/runner/metric_registry.h"
#include "clever/runner/runner.h"
#include "clever/runner/trajectory_log.h"
#include "clever/scenario/scenario_fields.h"
#include "clever/scenario/scenario_loader.h"
#include "expectation_plan.h"
#include "kappa_map_command.h"
#include "localise_command.h"
#include "manipulability_command.h"
#include "model_from_scan_command.h"
#include "progress_line.h"
#include "render_commands.h"
#include "run_plots.h"
#include "run_report.h"
#include "scan_command.h"
#include "settle_command.h"
#include "sweep_command.h"
#include "view_command.h"

namespace fs = std::filesystem;
using namespace clever;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

std::string DefaultOutDir(const scenario::Scenario& s) {
  return (fs::path("runs") / s.name).string();
}

// Every floating-point option of every command takes finite numbers only: CLI11 converts "nan"
// and "inf", and an option whose unset value is NaN would take a given "nan" for "not given".
void RequireFiniteNumbers(CLI::App* app) {
  static const CLI::Validator kFinite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
          return "expected a finite number, got '" + text + "'";
        return "";
      },
      "", "finite");
  for (CLI::Option* opt : app->get_options()) {
    if (opt->get_type_name().rfind("FLOAT", 0) == 0) opt->check(kFinite);
  }
  for (CLI::App* sub : app->get_subcommands({})) RequireFiniteNumbers(sub);
}

runner::Tolerances ParseTolerances(const std::vector<std::string>& specs) {
  runner::Tolerances tol;
  const auto& columns = runner::TrajectoryColumns();
  for (const auto& spec : specs) {
    const auto eq = spec.find('=');
    if (eq == 0)
      throw InputError("--tol " + spec, 0, "", "no column name before '=': expected COLUMN=NUMBER");
    const std::string col = eq == std::string::npos ? "" : spec.substr(0, eq);
    const std::string val = eq == std::string::npos ? spec : spec.substr(eq + 1);
    double v = 0;
    try {
      std::size_t used = 0;
      v = std::stod(val, &used);
      if (used != val.size() || !(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("bad");
    } catch (const std::exception&) {
      throw InputError("--tol " + spec, 0, "",
                       "expected a finite non-negative number or COLUMN=NUMBER");
    }
    if (col.empty()) {
      tol.default_abs = v;
    } else {
      if (std::find(columns.begin(), columns.end(), col) == columns.end()) {
        const std::string hint = scenario::ClosestMatch(col, columns);
        throw InputError("--tol " + spec, 0, "",
                         "no trajectory column '" + col + "'" +
                             (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      tol.per_column[col] = v;
    }
  }
  return tol;
}

// clever run
struct RunArgs {
  std::string file, out;
  std::vector<std::string> sets;
  bool quiet = false;
  bool no_expect = false;
  int plot = 0;  // 0: as the scenario's output.plot says; 1: --plot; -1: --no-plot.
  cli::VideoCliOptions video;
};

CLI::App* AddRunCommand(CLI::App* app, RunArgs* a) {
  auto* run = app->add_subcommand("run", "run a scenario headless and write its outputs");
  run->add_option("FILE", a->file, "scenario YAML file")->required();
  run->add_option("--out", a->out, "output directory (default runs/<scenario>/)");
  run->add_option("--set", a->sets, "override a scenario key: key.path=value (repeatable)");
  run->add_flag("--quiet", a->quiet, "print only failures");
  run->add_flag("--no-expect", a->no_expect,
                "evaluate none of the scenario's expectations (the summary lists them as skipped)");
  auto* plot_on = run->add_flag_callback(
      "--plot", [a] { a->plot = 1; },
      "draw the run's plots (tools/plot) into the output directory, whatever the scenario's "
      "output.plot says");
  run->add_flag_callback(
         "--no-plot", [a] { a->plot = -1; }, "no plots, whatever output.plot says")
      ->excludes(plot_on);
  cli::AddVideoOptions(run, &a->video, /*for_run=*/true);
  return run;
}

int RunScenario(const RunArgs& a) {
  scenario::Scenario s = scenario::LoadScenario(a.file, a.sets);
  runner::CheckExpectationMetrics(s);
  const cli::ExpectationPlan plan = cli::PlanExpectations(a.file, a.sets, a.no_expect, &s);
  const std::string out = a.out.empty() ? DefaultOutDir(s) : a.out;
  runner::RunOptions opt;
  opt.skipped_expectations = plan.skipped;
  opt.skipped_reason = plan.reason;
  opt.out_dir = out;
  opt.quiet = a.quiet;
  const cli::RecordingPtr recording = cli::AttachRecording(a.video, s, &opt);
  cli::ProgressLine progress(!a.quiet);
  opt.on_progress = [&progress](double t_s, double duration_s) {
    progress.Update(t_s, duration_s);
  };
  const runner::RunResult r = runner::Run(s, opt);
  progress.Clear();
  if (!a.quiet || !r.passed) cli::PrintRunResult(s, r, plan, out, std::cout);
  int code = r.passed ? kExitOk : kExitFailed;
  if (recording) code = cli::ReportRecording(*recording, r, a.quiet, code);
  const bool plot = a.plot == 0 ? s.output.plot : a.plot > 0;
  if (plot && fs::exists(fs::path(out) / "trajectory.csv")) {
    try {
      const std::string written = cli::PlotRun(out);
      if (!a.quiet) std::cout << "  plots: " << written << " (and .svg)\n";
    } catch (const std::exception& e) {
      std::cerr << "error: plots: " << e.what() << "\n";
      code = kExitFailed;
    }
  }
  if (!a.quiet || code != kExitOk) cli::PrintVerdict(code, std::cout);
  return code;
}

// clever validate
struct ValidateArgs {
  std::string file;
  std::vector<std::string> sets;
};

CLI::App* AddValidateCommand(CLI::App* app, ValidateArgs* a) {
  auto* validate =
      app->add_subcommand("validate", "check a scenario file and its model without running it");
  validate->add_option("FILE", a->file, "scenario YAML file")->required();
  validate->add_option("--set", a->sets, "override a scenario key: key.path=value (repeatable)");
  return validate;
}

int ValidateScenario(const ValidateArgs& a) {
  const scenario::Scenario s = scenario::LoadScenario(a.file, a.sets);
  runner::CheckExpectationMetrics(s);
  // Loading the model resolves every name the runner needs.
  runner::RunOptions opt;
  opt.write_outputs = false;
  scenario::Scenario probe = s;
  probe.duration_s = s.timestep_s;  // one step: builds every component without running the scenario
  probe.expect.clear();
  runner::Run(probe, opt);
  std::cout << a.file << ": ok (scenario " << s.name << ", model " << s.model_path << ")\n";
  return kExitOk;
}

// clever check
struct CheckArgs {
  std::string file, golden, out;
  std::vector<std::string> tols, sets;
  bool update = false;
};

CLI::App* AddCheckCommand(CLI::App* app, CheckArgs* a) {
  auto* check = app->add_subcommand(
      "check", "rerun a scenario and compare its trajectory with a golden file");
  check->add_option("FILE", a->file, "scenario YAML file")->required();
  check->add_option("--golden", a->golden, "golden trajectory CSV")->required();
  check->add_option(
      "--tol", a->tols,
      "absolute tolerance: NUMBER for all columns, or COLUMN=NUMBER (repeatable); default 1e-6");
  check->add_option("--set", a->sets, "override a scenario key: key.path=value (repeatable)");
  check->add_option("--out", a->out,
                    "output directory of the rerun (default runs/<scenario>-check/)");
  check->add_flag(
      "--update", a->update,
      "write the rerun's trajectory as the new golden file, after showing what changed");
  return check;
}

// --update: shows what changed against the old golden file, then replaces it with `traj`.
int UpdateGolden(const CheckArgs& a, const runner::GoldenComparison& c, const std::string& traj) {
  std::cout << "changes against the old golden file (largest |diff| per column):\n";
  if (c.changes.empty() && c.messages.empty())
    std::cout << "  none: the trajectories are identical\n";
  for (const auto& ch : c.changes) {
    std::cout << "  " << ch.column << ": " << FormatNumber(ch.max_abs_diff) << " at t = " << ch.at_t
              << " s\n";
  }
  fs::create_directories(
      fs::path(a.golden).parent_path().empty() ? fs::path(".") : fs::path(a.golden).parent_path());
  fs::copy_file(traj, a.golden, fs::copy_options::overwrite_existing);
  std::cout << "golden file " << a.golden << " updated\n";
  return kExitOk;
}

int CheckScenario(const CheckArgs& a) {
  const runner::Tolerances tol = ParseTolerances(a.tols);
  const runner::CsvTable golden =
      a.update && !fs::exists(a.golden) ? runner::CsvTable{} : runner::ReadCsv(a.golden);
  const scenario::Scenario s = scenario::LoadScenario(a.file, a.sets);
  runner::CheckExpectationMetrics(s);
  const std::string out = a.out.empty() ? DefaultOutDir(s) + "-check" : a.out;
  runner::RunOptions opt;
  opt.out_dir = out;
  const runner::RunResult r = runner::Run(s, opt);
  if (!r.complete) {
    cli::PrintRunResult(s, r, {}, out, std::cout);
    cli::PrintVerdict(kExitFailed, std::cout);
    return kExitFailed;
  }
  const std::string traj = (fs::path(out) / "trajectory.csv").string();
  const runner::CsvTable run_table = runner::ReadCsv(traj);
  const runner::GoldenComparison c = runner::CompareTrajectories(golden, run_table, tol);
  for (const auto& m : c.messages) std::cout << "  " << m << "\n";
  if (a.update) return UpdateGolden(a, c, traj);
  if (c.equal_within_tolerance) {
    std::cout << s.name << ": trajectory matches " << a.golden << " (" << run_table.rows.size()
              << " rows)\nPASSED\n";
    return kExitOk;
  }
  std::cout << s.name << ": trajectory diverges from " << a.golden << "\n";
  if (!c.first_divergence.empty())
    std::cout << "  first divergence: " << c.first_divergence << "\n";
  std::cout << "FAILED\n";
  return kExitFailed;
}

// Parses the command line and runs the chosen command; main() turns what it throws into exit codes.
int Main(int argc, char** argv) {
  CLI::App app{
      "clever: simulation testbed for tactile human-robot interaction with the mobile manipulator "
      "Clever"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print the version and exit");

  RunArgs run_args;
  auto* run = AddRunCommand(&app, &run_args);

  // render
  cli::RenderCliOptions render_opts;
  auto* render_cmd = cli::AddRenderCommand(&app, &render_opts);

  ValidateArgs validate_args;
  auto* validate = AddValidateCommand(&app, &validate_args);

  CheckArgs check_args;
  auto* check = AddCheckCommand(&app, &check_args);

  // sweep, sweep collect (tools/clever/sweep_command.cc)
  const auto sweep_cmd = cli::AddSweepCommand(app);

  // manipulability (tools/clever/manipulability_command.cc)
  cli::ManipulabilityOptions manip_opts;
  auto* manip_cmd = cli::AddManipulabilityCommand(&app, &manip_opts);

  // kappa-map (tools/clever/kappa_map_command.cc)
  cli::KappaMapOptions kappa_opts;
  auto* kappa_cmd = cli::AddKappaMapCommand(&app, &kappa_opts);

  // scan, model-from-scan, localise, settle (tools/clever/<name>_command.cc)
  const cli::Command own_option_cmds[] = {
      cli::AddScanCommand(&app), cli::AddModelFromScanCommand(&app), cli::AddLocaliseCommand(&app),
      cli::AddSettleCommand(&app), cli::AddViewCommand(&app)};

  // schema
  auto* schema = app.add_subcommand(
      "schema", "print every scenario key with type, unit, default and bounds (Markdown)");
  // metrics
  auto* metrics_cmd = app.add_subcommand(
      "metrics", "print every summary metric `expect:` can name, with unit and meaning (Markdown)");

  RequireFiniteNumbers(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  if (show_version) {
    std::cout << "clever " << CLEVER_VERSION_STRING << " (MuJoCo " << mj_versionString() << ")\n";
    return kExitOk;
  }

  if (*run) return RunScenario(run_args);
  if (*render_cmd) return cli::RunRenderCommand(render_opts);
  if (*validate) return ValidateScenario(validate_args);
  if (*check) return CheckScenario(check_args);
  if (sweep_cmd->selected()) return cli::RunSweepCommand(*sweep_cmd);
  if (*kappa_cmd) return cli::RunKappaMap(kappa_opts);
  if (*manip_cmd) return cli::RunManipulability(manip_opts);
  for (const cli::Command& c : own_option_cmds) {
    if (c.app->parsed()) return c.run();
  }
  if (*schema) {
    std::cout << scenario::ScenarioSchemaMarkdown();
    return kExitOk;
  }
  if (*metrics_cmd) {
    std::cout << runner::MetricsMarkdown();
    return kExitOk;
  }
  std::cout << app.help();
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the system cannot use at all (given on the command line, or made from one: a run
    // directory's files) is bad input; any other file-system failure is a failed run.
    const std::error_code c = e.code();
    const bool bad_path = c == std::errc::filename_too_long ||
                          c == std::errc::too_many_symbolic_link_levels ||
                          c == std::errc::not_a_directory || c == std::errc::invalid_argument;
    std::cerr << "error: " << e.path1().string() << ": "
              << (bad_path ? "the path cannot be used: " : "") << c.message() << "\n";
    return bad_path ? kExitBadInput : kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailed;
  }
}
