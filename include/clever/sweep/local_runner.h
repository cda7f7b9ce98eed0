#pragma once
/// Running a sweep's variants on this machine, each as its own `clever run` process, N at a time.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "clever/sweep/sweep_plan.h"

namespace clever::sweep {

struct LocalOptions {
  int jobs = 1;               ///< processes at a time
  bool progress_bar = false;  ///< redraw one line (a terminal); else one plain line per variant
};

struct LocalResult {
  int total = 0;
  int skipped = 0;     ///< already finished before this invocation
  int ran = 0;         ///< ended in this invocation (finished or failed, not interrupted)
  int failed = 0;      ///< did not finish (signal, exit 2) or finished with complete: false
  int not_passed = 0;  ///< finished and complete, but an expectation failed
  int not_run = 0;     ///< left out because of an interruption
  bool interrupted = false;
  double wall_time_s = 0;
  std::vector<std::string> failures;  ///< "variant_0003: exit 2: error: ..."
};

/// Runs the unfinished variants of `plan` (WritePlan must have been called). SIGINT and SIGTERM
/// are forwarded to the running children, which are waited for; a second one kills them. A
/// variant's stdout and stderr go to its log.txt.
LocalResult RunLocal(const SweepPlan& plan, const LocalOptions& options, std::ostream& out);

}  // namespace clever::sweep
