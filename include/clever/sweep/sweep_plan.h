#pragma once
/// A sweep made concrete: its variants, the output directory and the exact `clever run` command
/// line of each variant, shared by the local runner and the Slurm and GNU parallel emitters so
/// results are identical wherever they ran.
#include <functional>
#include <string>
#include <vector>

#include "clever/scenario/scenario.h"
#include "clever/sweep/sweep_spec.h"
#include "clever/sweep/variants.h"

namespace clever::sweep {

struct SweepPlan {
  SweepSpec spec;
  std::string out_dir;    ///< absolute
  std::string exe;        ///< absolute path of the clever executable
  std::string base_path;  ///< absolute path of the base scenario
  std::vector<Variant> variants;

  [[nodiscard]] std::string VariantDir(const Variant& v) const;
  /// argv of the variant's run: exe run BASE --out DIR/variant_xxxx --quiet --set ... .
  [[nodiscard]] std::vector<std::string> Command(const Variant& v) const;
};

/// Checks of a loaded scenario beyond the loader's (e.g. runner::CheckExpectationMetrics), run
/// before anything is dispatched; throws InputError.
using ScenarioCheck = std::function<void(const scenario::Scenario&)>;

/// Loads the sweep file, checks the base scenario and every parameter key (by loading the base
/// with the fixed overrides and the first variant's value of that key: an unknown key or a bad
/// path is an InputError located at the parameter's line; `check`, when set, runs on each of
/// these loads), and expands the variants.
SweepPlan MakePlan(const std::string& sweep_file, const std::string& out_dir,
                   const std::string& exe, const ScenarioCheck& check = {});

/// Writes DIR/sweep.json (the plan) and DIR/variant_xxxx/variant.json (its --set assignments and
/// parameters). A variant directory whose variant.json differs from the plan (the sweep file
/// changed) loses its summary.json, so it is run again.
void WritePlan(const SweepPlan& plan);

/// True when the variant's run finished: DIR/variant_xxxx/summary.json exists (the runner
/// writes it last, by rename) and reads as a run's summary (SummaryProblem). The run may still
/// have failed (complete: false) or an expectation may not hold (passed: false); both are results,
/// not reasons to run again. A summary that does not read (corrupt, truncated, of the wrong
/// types) is no result: the variant runs again.
bool VariantFinished(const SweepPlan& plan, const Variant& v);

/// Why the file at `path` is not a run's summary.json ("" when it is): it must be a bounded
/// regular file holding a JSON object with the booleans `complete` and `passed`, and `metrics`,
/// when present, an object.
std::string SummaryProblem(const std::string& path);

/// `word` quoted for a POSIX shell when it needs quoting.
std::string ShellQuote(const std::string& word);
/// The command as one shell line.
std::string ShellLine(const std::vector<std::string>& argv);

/// Writes DIR/jobs.txt, one shell line per variant (for GNU parallel; also used by sweep.sbatch).
std::string EmitJobList(const SweepPlan& plan);
/// Writes DIR/sweep.sbatch (and jobs.txt): a job array, one task per variant, at most
/// `max_parallel` at a time, logs in DIR/slurm/%A_%a.out. Returns the script's path.
std::string EmitSlurm(const SweepPlan& plan, int max_parallel);

}  // namespace clever::sweep
