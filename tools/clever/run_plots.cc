#include "run_plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "clever/core/data_root.h"

extern char** environ;

namespace clever::cli {

std::string PlotRun(const std::string& run_dir) {
  const std::string tool = (DataRoot() / "tools" / "plot").string();
  std::vector<std::string> args = {tool, run_dir, "--format", "png,svg"};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // The plot tool lists what it wrote; the run prints its own summary of that.
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int e = posix_spawn(&pid, tool.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (e != 0) throw std::runtime_error("cannot run " + tool + ": " + std::strerror(e));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error("waiting for " + tool + ": " + std::strerror(errno));
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(tool + " " + run_dir + " failed (" +
                             (WIFEXITED(status)
                                  ? "exit status " + std::to_string(WEXITSTATUS(status))
                                  : "signal " + std::to_string(WTERMSIG(status))) +
                             ")");
  }
  const std::filesystem::path dir(run_dir);
  return (dir / "plot_xy.png").string() + ", " + (dir / "plot_wrench.png").string() + ", " +
         (dir / "plot_kappa.png").string();
}

}  // namespace clever::cli
