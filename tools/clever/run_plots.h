#pragma once
// `clever run --plot`: draws a run's plots with tools/plot (Python, matplotlib), as a child
// process without a shell.
#include <string>

namespace clever::cli {

/// Runs `<source root>/tools/plot RUN_DIR --format png,svg`; its messages go to stderr. Returns
/// the PNG paths written (RUN_DIR/plot_xy.png first) or throws std::runtime_error naming the
/// command and its exit status.
std::string PlotRun(const std::string& run_dir);

}  // namespace clever::cli
