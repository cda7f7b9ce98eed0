#pragma once
// `clever sweep SWEEP.yaml [--jobs N] [--out DIR] [--emit slurm|parallel]` and
// `clever sweep collect DIR [--plot METRIC --x PARAM [--y PARAM]]` (docs/sweeps.md).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace clever::cli {

struct SweepOptions {
  CLI::App* sweep = nullptr;
  CLI::App* collect = nullptr;
  std::string file;
  int jobs = 0;  // 0: the number of cores
  std::string out;
  std::string emit;
  std::string dir;
  std::string plot_metric, plot_x, plot_y, plot_out;

  [[nodiscard]] bool selected() const { return sweep != nullptr && sweep->parsed(); }
};

/// Adds the `sweep` subcommand, with its `collect` subcommand, to `app`.
std::unique_ptr<SweepOptions> AddSweepCommand(CLI::App& app);

/// Runs it. Exit codes: 0 every variant completed (expectations may have failed: see the table);
/// 1 a variant did not complete (crash, bad value, physics failure); 2 bad input; 130
/// interrupted.
int RunSweepCommand(const SweepOptions& options);

}  // namespace clever::cli
