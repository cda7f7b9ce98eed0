#include "clever/sweep/local_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

namespace clever::sweep {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Running {
  const Variant* variant = nullptr;
  Clock::time_point start;
};

void OnSigchld(int) {}

/// The last non-empty line of a log, for the failure report.
std::string LastLine(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.empty() ? "(no output)" : last;
}

std::string FormatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

class Progress {
 public:
  Progress(std::ostream& out, bool bar, int total, int skipped)
      : out_(out), bar_(bar), total_(total), done_(skipped), skipped_(skipped) {}

  void Finished(const std::string& name, bool ok, const std::string& what, int running) {
    ++done_;
    if (!ok) ++failed_;
    if (bar_) {
      if (!ok) out_ << "\r\033[K" << name << ": " << what << "\n";
      Draw(running);
    } else {
      out_ << "[" << done_ << "/" << total_ << "] " << name << " " << what << " (" << failed_
           << " failed, " << Rate() << ", ETA " << Eta() << ")\n";
      out_.flush();
    }
  }
  void Message(const std::string& text, int running) {
    if (bar_) out_ << "\r\033[K";
    out_ << text << "\n";
    if (bar_) Draw(running);
    out_.flush();
  }
  void Draw(int running) {
    if (!bar_) return;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    out_ << "\r\033[K[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << done_ << "/"
         << total_ << " done, " << failed_ << " failed, " << running << " running, " << Rate()
         << ", ETA " << Eta();
    out_.flush();
  }
  void End() {
    if (bar_) out_ << "\n";
    out_.flush();
  }

 private:
  [[nodiscard]] double Elapsed() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }
  [[nodiscard]] double PerSecond() const {
    const double e = Elapsed();
    return e > 0 ? (done_ - skipped_) / e : 0.0;
  }
  [[nodiscard]] std::string Rate() const {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.2f/s", PerSecond());
    return buf;
  }
  [[nodiscard]] std::string Eta() const {
    const double r = PerSecond();
    if (done_ == total_) return "0:00";
    return r > 0 ? FormatDuration((total_ - done_) / r) : "?";
  }

  std::ostream& out_;
  bool bar_;
  int total_, done_, skipped_, failed_ = 0;
  Clock::time_point start_ = Clock::now();
};

// The child after fork: its log as stdout and stderr, /dev/null as stdin, then the variant's
// command. Never returns.
[[noreturn]] void ExecVariant(const std::string& log, const std::vector<char*>& argv,
                              const sigset_t& old_mask, pid_t sweep_pid) {
  // Own process group: a terminal's Ctrl-C reaches only the sweep, which forwards it.
  setpgid(0, 0);
  // A sweep killed outright (SIGKILL, no chance to forward) takes its running variants with it
  // instead of leaving them orphaned; the check covers a sweep that died before the prctl.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != sweep_pid) _exit(137);
  sigprocmask(SIG_SETMASK, &old_mask, nullptr);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int null_fd = open("/dev/null", O_RDONLY);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
  }
  if (null_fd >= 0) dup2(null_fd, 0);
  execv(argv[0], argv.data());
  const std::string msg =
      std::string("error: cannot execute ") + argv[0] + ": " + std::strerror(errno) + "\n";
  (void)!write(2, msg.data(), msg.size());
  _exit(127);
}

/// The running variants of one RunLocal call and their bookkeeping into its LocalResult.
class Children {
 public:
  Children(const SweepPlan& plan, const sigset_t& old_mask, Progress& progress, LocalResult& result)
      : plan_(plan), old_mask_(old_mask), progress_(progress), result_(result) {}

  [[nodiscard]] int num_running() const { return static_cast<int>(running_.size()); }
  [[nodiscard]] int interrupts() const { return interrupts_; }

  /// Starts `v` as a child process; false if it cannot fork.
  bool Launch(const Variant& v) {
    const std::vector<std::string> args = plan_.Command(v);
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const std::string dir = plan_.VariantDir(v);
    fs::create_directories(dir);
    const std::string log = (fs::path(dir) / "log.txt").string();
    const pid_t sweep_pid = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
      progress_.Message(v.name + ": cannot fork: " + std::strerror(errno), 0);
      return false;
    }
    if (pid == 0) ExecVariant(log, argv, old_mask_, sweep_pid);
    running_[pid] = Running{&v, Clock::now()};
    return true;
  }

  /// A SIGINT or SIGTERM: the first is forwarded to the children as SIGINT, later ones kill them.
  void Interrupt() {
    ++interrupts_;
    result_.interrupted = true;
    const int forward = interrupts_ == 1 ? SIGINT : SIGKILL;
    for (const auto& [pid, r] : running_) kill(pid, forward);
    progress_.Message(interrupts_ == 1
                          ? "interrupted: stopping " + std::to_string(running_.size()) +
                                " running variants (again to kill them)"
                          : "killing " + std::to_string(running_.size()) + " running variants",
                      num_running());
  }

  /// Records the end of child `pid` (a waitpid `status`); ignores pids that are not ours.
  void Finish(pid_t pid, int status) {
    const auto it = running_.find(pid);
    if (it == running_.end()) return;
    const Variant& v = *it->second.variant;
    const double secs = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running_.erase(it);
    const fs::path dir = plan_.VariantDir(v);
    const fs::path summary = dir / "summary.json";
    if (fs::exists(summary)) {
      FinishWithSummary(v, dir, summary, secs);
    } else {
      FinishWithoutSummary(v, dir, status);
    }
  }

 private:
  // The run wrote its summary: it completed (passed or not) or reports why not.
  void FinishWithSummary(const Variant& v, const fs::path& dir, const fs::path& summary,
                         double secs) {
    char secs_text[32];
    std::snprintf(secs_text, sizeof(secs_text), "%.2f s", secs);
    ++result_.ran;
    bool complete = false, passed = false;
    std::string failure;
    try {
      std::ifstream in(summary);
      const auto j = nlohmann::json::parse(in);
      complete = j.value("complete", false);
      passed = j.value("passed", false);
      failure = j.value("failure", std::string());
    } catch (const std::exception& e) {
      failure = std::string("unreadable summary.json: ") + e.what();
    }
    if (!complete) {
      ++result_.failed;
      const std::string what = "FAILED: the run did not complete: " + failure +
                               " (log: " + (dir / "log.txt").string() + ")";
      result_.failures.push_back(v.name + ": " + what);
      progress_.Finished(v.name, false, what, num_running());
      return;
    }
    if (!passed) ++result_.not_passed;
    progress_.Finished(
        v.name, true,
        std::string(passed ? "passed" : "complete, an expectation failed") + " in " + secs_text,
        num_running());
  }

  // No summary: killed, interrupted, or exited before writing one.
  void FinishWithoutSummary(const Variant& v, const fs::path& dir, int status) {
    std::string how;
    if (WIFSIGNALED(status)) {
      const int sig = WTERMSIG(status);
      if (interrupts_ > 0 && (sig == SIGINT || sig == SIGKILL)) {
        ++result_.not_run;
        progress_.Message(v.name + ": interrupted, will run again next time", num_running());
        return;
      }
      how = "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
    } else {
      how = "exit " + std::to_string(WEXITSTATUS(status));
    }
    ++result_.ran;
    ++result_.failed;
    const std::string what = "FAILED: " + how + ": " + LastLine(dir / "log.txt") +
                             " (log: " + (dir / "log.txt").string() + ")";
    result_.failures.push_back(v.name + ": " + what);
    progress_.Finished(v.name, false, what, num_running());
  }

  const SweepPlan& plan_;
  const sigset_t old_mask_;
  Progress& progress_;
  LocalResult& result_;
  std::map<pid_t, Running> running_;
  int interrupts_ = 0;
};

}  // namespace

LocalResult RunLocal(const SweepPlan& plan, const LocalOptions& options, std::ostream& out) {
  LocalResult result;
  result.total = static_cast<int>(plan.variants.size());
  std::vector<const Variant*> todo;
  for (const auto& v : plan.variants) {
    if (VariantFinished(plan, v)) {
      ++result.skipped;
    } else {
      todo.push_back(&v);
    }
  }
  const auto t0 = Clock::now();
  out << "sweep " << plan.spec.name << ": " << result.total << " variants, " << result.skipped
      << " already finished, " << todo.size() << " to run, " << options.jobs
      << " at a time, outputs in " << plan.out_dir << "\n";
  out.flush();

  // Signals are taken synchronously with sigtimedwait: no handler races with the bookkeeping.
  sigset_t mask, old_mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGCHLD);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  struct sigaction chld {};
  struct sigaction old_chld {};
  chld.sa_handler = OnSigchld;  // a SIGCHLD that is ignored might not stay pending
  sigemptyset(&chld.sa_mask);
  sigaction(SIGCHLD, &chld, &old_chld);
  sigprocmask(SIG_BLOCK, &mask, &old_mask);

  Progress progress(out, options.progress_bar, result.total, result.skipped);
  Children children(plan, old_mask, progress, result);
  std::size_t next = 0;

  const int jobs = std::max(1, options.jobs);
  while (true) {
    while (children.interrupts() == 0 && children.num_running() < jobs && next < todo.size()) {
      children.Launch(*todo[next++]);
    }
    if (children.num_running() == 0) break;
    progress.Draw(children.num_running());
    timespec timeout{};
    timeout.tv_sec = options.progress_bar ? 0 : 5;
    timeout.tv_nsec = options.progress_bar ? 500'000'000 : 0;
    siginfo_t info{};
    const int sig = sigtimedwait(&mask, &info, &timeout);
    if (sig == SIGINT || sig == SIGTERM) children.Interrupt();
    int status = 0;
    pid_t pid;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) children.Finish(pid, status);
  }
  progress.End();
  result.not_run += static_cast<int>(todo.size() - next);

  sigprocmask(SIG_SETMASK, &old_mask, nullptr);
  sigaction(SIGCHLD, &old_chld, nullptr);
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace clever::sweep
