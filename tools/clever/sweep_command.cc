#include "sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <thread>

#include "clever/core/data_root.h"
#include "clever/core/directory_lock.h"
#include "clever/core/error.h"
#include "clever/runner/metric_registry.h"
#include "clever/scenario/field_visit.h"
#include "clever/sweep/collect.h"
#include "clever/sweep/local_runner.h"
#include "clever/sweep/sweep_plan.h"

namespace fs = std::filesystem;

namespace clever::cli {

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

std::string SelfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("cannot find the clever executable (/proc/self/exe): " + ec.message());
  return p.string();
}

int DefaultJobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void CheckName(const std::string& what, const std::string& name,
               const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  const std::string hint = scenario::ClosestMatch(name, known);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw InputError(what + " " + name, 0, "",
                   "not in the collected table" +
                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                       "; known: " + list);
}

/// Collects DIR into results.csv/json; prints a summary; returns the number of incomplete rows.
int Collect(const std::string& dir, bool verbose) {
  const sweep::SweepTable t = sweep::CollectSweep(dir);
  sweep::WriteResults(dir, t);
  int finished = 0, passed = 0;
  for (const auto& r : t.rows) {
    finished += r.finished ? 1 : 0;
    passed += r.passed ? 1 : 0;
  }
  if (t.unreadable > 0) {
    std::cerr << "warning: " << t.unreadable
              << " variants have an unreadable summary.json (their failure in results.json): "
                 "counted as not finished; run the sweep again to redo them\n";
  }
  for (std::size_t i = 0; i < t.metrics.size(); ++i) {
    bool any = false;
    for (const auto& r : t.rows) any = any || r.metrics[i].has_value();
    if (!any && finished > 0)
      std::cerr << "warning: metric '" << t.metrics[i] << "' is in no summary.json\n";
  }
  if (verbose) {
    std::cout << "collected " << t.rows.size() << " variants (" << finished << " finished, "
              << t.rows.size() - static_cast<std::size_t>(t.CountIncomplete()) << " complete, "
              << passed << " passed) into " << (fs::path(dir) / "results.csv").string()
              << " and results.json\n";
  }
  return t.CountIncomplete();
}

int RunPlot(const SweepOptions& o) {
  const sweep::SweepTable t = sweep::CollectSweep(o.dir);
  CheckName("--plot", o.plot_metric, t.metrics);
  if (o.plot_x.empty()) throw InputError("--plot " + o.plot_metric, 0, "", "needs --x PARAM");
  CheckName("--x", o.plot_x, t.parameters);
  if (!o.plot_y.empty()) CheckName("--y", o.plot_y, t.parameters);
  const char* env = std::getenv("CLEVER_PLOT_SWEEP");
  const std::string script = env != nullptr ? env : (DataRoot() / "tools" / "plot-sweep").string();
  std::string out = o.plot_out;
  if (out.empty()) {
    std::string stem = "plot_" + o.plot_metric + "_over_" + o.plot_x;
    if (!o.plot_y.empty()) stem += "_" + o.plot_y;
    for (char& c : stem) {
      if (c == '/' || c == ' ') c = '_';
    }
    out = (fs::path(o.dir) / (stem + ".png")).string();
  }
  std::vector<std::string> argv = {script,     (fs::path(o.dir) / "results.csv").string(),
                                   "--metric", o.plot_metric,
                                   "--x",      o.plot_x,
                                   "--out",    out};
  if (!o.plot_y.empty()) {
    argv.emplace_back("--y");
    argv.push_back(o.plot_y);
  }
  std::cout.flush();
  const int rc = std::system(sweep::ShellLine(argv).c_str());
  if (rc != 0) {
    std::cerr << "error: " << script << " failed (status " << rc << ")\n";
    return kExitFailed;
  }
  return kExitOk;
}

/// The sweep's `metrics:` must be metrics a run produces (src/runner/metric_registry.cc).
void CheckSweepMetrics(const sweep::SweepSpec& spec) {
  std::vector<std::string> names;
  for (const runner::MetricInfo& m : runner::Metrics()) names.push_back(m.name);
  for (std::size_t i = 0; i < spec.metrics.size(); ++i) {
    if (runner::FindMetric(spec.metrics[i]) != nullptr) continue;
    const std::string hint = scenario::ClosestMatch(spec.metrics[i], names);
    throw InputError(spec.source_file, 0, "metrics." + std::to_string(i),
                     "'" + spec.metrics[i] + "' is not a metric" +
                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                         "; the metrics are listed by `clever metrics`");
  }
}

int RunSweep(const SweepOptions& o) {
  std::string out = o.out;
  if (out.empty()) out = (fs::path("runs") / "sweeps" / sweep::LoadSweepSpec(o.file).name).string();
  const int jobs = o.jobs > 0 ? o.jobs : DefaultJobs();
  const sweep::SweepPlan plan =
      sweep::MakePlan(o.file, out, SelfExe(), runner::CheckExpectationMetrics);
  CheckSweepMetrics(plan.spec);
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw InputError("--out", 0, "", out + ": exists and is not a directory");
  fs::create_directories(out, ec);
  if (ec)
    throw InputError("--out", 0, "", out + ": cannot create the directory (" + ec.message() + ")");
  // Bad input leaves nothing behind (checked above); then one sweep at a time in a directory
  // (its variants lock their own directories as runs).
  const DirectoryLock lock(out, "--out");
  sweep::WritePlan(plan);
  const std::size_t n = plan.variants.size();

  if (o.emit == "slurm") {
    const std::string script = sweep::EmitSlurm(plan, jobs);
    std::cout << "wrote " << script << ": a job array of " << n << " tasks, at most " << jobs
              << " at a time, logs in " << plan.out_dir << "/slurm/\n"
              << "  submit: sbatch " << sweep::ShellQuote(script) << "   (or sbatch --wait ...)\n"
              << "  then:   clever sweep collect " << sweep::ShellQuote(plan.out_dir) << "\n";
    if (n > 1000)
      std::cout << "  note: Slurm's default MaxArraySize is 1001; raise it in slurm.conf for " << n
                << " tasks\n";
    return kExitOk;
  }
  if (o.emit == "parallel") {
    const std::string jobs_file = sweep::EmitJobList(plan);
    std::cout << "wrote " << jobs_file << ": " << n << " command lines\n"
              << "  run:  parallel --jobs " << jobs << " < " << sweep::ShellQuote(jobs_file)
              << "   (add --sshloginfile FILE to spread over hosts)\n"
              << "  then: clever sweep collect " << sweep::ShellQuote(plan.out_dir) << "\n";
    return kExitOk;
  }

  sweep::LocalOptions lo;
  lo.jobs = jobs;
  lo.progress_bar = isatty(STDOUT_FILENO) != 0;
  const sweep::LocalResult r = sweep::RunLocal(plan, lo, std::cout);
  Collect(plan.out_dir, false);
  std::cout << "sweep " << plan.spec.name << ": " << r.total << " variants: " << r.ran
            << " ran now, " << r.skipped << " already finished, " << r.failed << " failed, "
            << r.not_passed << " with a failed expectation, " << r.not_run << " not run; "
            << std::fixed << std::setprecision(2) << r.wall_time_s << " s\n"
            << std::defaultfloat;
  for (const auto& f : r.failures) std::cout << "  " << f << "\n";
  std::cout << "results: " << plan.out_dir << "/results.csv, results.json\n";
  if (r.interrupted) {
    std::cout << "interrupted: run the same command again to finish the " << r.not_run
              << " remaining variants\n";
    return kExitInterrupted;
  }
  return r.failed > 0 ? kExitFailed : kExitOk;
}

}  // namespace

std::unique_ptr<SweepOptions> AddSweepCommand(CLI::App& app) {
  auto o = std::make_unique<SweepOptions>();
  o->sweep = app.add_subcommand(
      "sweep",
      "run a parameter sweep: every variant a `clever run` of its own, N at a time (resumable), "
      "or emit it for Slurm or GNU parallel");
  o->sweep->require_subcommand(0, 1);
  o->sweep->add_option("SWEEP", o->file, "sweep YAML file (docs/sweeps.md)");
  o->sweep
      ->add_option("--jobs,-j", o->jobs,
                   "variants at a time (default: the number of cores); with --emit slurm, "
                   "the array's % throttle")
      ->check(CLI::Range(1, 100000));
  o->sweep->add_option("--out", o->out, "sweep directory (default runs/sweeps/<name>/)");
  o->sweep
      ->add_option("--emit", o->emit,
                   "write DIR/sweep.sbatch (slurm) or DIR/jobs.txt (parallel) instead of running")
      ->check(CLI::IsMember({"slurm", "parallel"}));
  o->collect = o->sweep->add_subcommand(
      "collect", "tabulate a sweep directory: DIR/results.csv and results.json; optional plot");
  o->collect->add_option("DIR", o->dir, "sweep directory")->required();
  o->collect->add_option("--plot", o->plot_metric, "metric to plot (needs --x)");
  o->collect->add_option("--x", o->plot_x, "parameter on the x axis");
  o->collect->add_option("--y", o->plot_y, "parameter on the y axis: a heatmap");
  o->collect->add_option("--plot-out", o->plot_out,
                         "image file (default DIR/plot_<metric>_over_<x>[_<y>].png)");
  return o;
}

int RunSweepCommand(const SweepOptions& o) {
  try {
    if (o.collect->parsed()) {
      const int incomplete = Collect(o.dir, true);
      if (!o.plot_metric.empty()) {
        const int rc = RunPlot(o);
        if (rc != kExitOk) return rc;
      } else if (!o.plot_x.empty() || !o.plot_y.empty()) {
        throw InputError("--x/--y", 0, "", "need --plot METRIC");
      }
      if (incomplete > 0) {
        std::cout << incomplete << " variants are not complete (see the failure column of "
                  << "results.json)\n";
        return kExitFailed;
      }
      return kExitOk;
    }
    if (o.file.empty()) {
      throw InputError("clever sweep", 0, "", "needs a sweep file (or: clever sweep collect DIR)");
    }
    return RunSweep(o);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error&) {
    throw;  // main tells a path the system cannot use (bad input) from a failure
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace clever::cli
