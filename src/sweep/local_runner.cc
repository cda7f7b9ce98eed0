#include "clever/sweep/local_runner.h"

#include <fcntl.h>
#include <signal.h>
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
  double Elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double PerSecond() const {
    const double e = Elapsed();
    return e > 0 ? (done_ - skipped_) / e : 0.0;
  }
  std::string Rate() const {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.2f/s", PerSecond());
    return buf;
  }
  std::string Eta() const {
    const double r = PerSecond();
    if (done_ == total_) return "0:00";
    return r > 0 ? FormatDuration((total_ - done_) / r) : "?";
  }

  std::ostream& out_;
  bool bar_;
  int total_, done_, skipped_, failed_ = 0;
  Clock::time_point start_ = Clock::now();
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
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  int interrupts = 0;

  auto launch = [&](const Variant& v) {
    const std::vector<std::string> args = plan.Command(v);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const std::string dir = plan.VariantDir(v);
    fs::create_directories(dir);
    const std::string log = (fs::path(dir) / "log.txt").string();
    const pid_t pid = fork();
    if (pid < 0) {
      progress.Message(v.name + ": cannot fork: " + std::strerror(errno), 0);
      return false;
    }
    if (pid == 0) {
      // Own process group: a terminal's Ctrl-C reaches only the sweep, which forwards it.
      setpgid(0, 0);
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
    running[pid] = Running{&v, Clock::now()};
    return true;
  };

  auto finish = [&](pid_t pid, int status) {
    const auto it = running.find(pid);
    if (it == running.end()) return;
    const Variant& v = *it->second.variant;
    const double secs = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    const fs::path dir = plan.VariantDir(v);
    const fs::path summary = dir / "summary.json";
    char secs_text[32];
    std::snprintf(secs_text, sizeof(secs_text), "%.2f s", secs);
    if (fs::exists(summary)) {
      ++result.ran;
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
        ++result.failed;
        const std::string what = "FAILED: the run did not complete: " + failure +
                                 " (log: " + (dir / "log.txt").string() + ")";
        result.failures.push_back(v.name + ": " + what);
        progress.Finished(v.name, false, what, static_cast<int>(running.size()));
        return;
      }
      if (!passed) ++result.not_passed;
      progress.Finished(
          v.name, true,
          std::string(passed ? "passed" : "complete, an expectation failed") + " in " + secs_text,
          static_cast<int>(running.size()));
      return;
    }
    std::string how;
    if (WIFSIGNALED(status)) {
      const int sig = WTERMSIG(status);
      if (interrupts > 0 && (sig == SIGINT || sig == SIGKILL)) {
        ++result.not_run;
        progress.Message(v.name + ": interrupted, will run again next time",
                         static_cast<int>(running.size()));
        return;
      }
      how = "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
    } else {
      how = "exit " + std::to_string(WEXITSTATUS(status));
    }
    ++result.ran;
    ++result.failed;
    const std::string what = "FAILED: " + how + ": " + LastLine(dir / "log.txt") +
                             " (log: " + (dir / "log.txt").string() + ")";
    result.failures.push_back(v.name + ": " + what);
    progress.Finished(v.name, false, what, static_cast<int>(running.size()));
  };

  const int jobs = std::max(1, options.jobs);
  while (true) {
    while (interrupts == 0 && static_cast<int>(running.size()) < jobs && next < todo.size()) {
      launch(*todo[next++]);
    }
    if (running.empty()) break;
    progress.Draw(static_cast<int>(running.size()));
    timespec timeout{};
    timeout.tv_sec = options.progress_bar ? 0 : 5;
    timeout.tv_nsec = options.progress_bar ? 500'000'000 : 0;
    siginfo_t info{};
    const int sig = sigtimedwait(&mask, &info, &timeout);
    if (sig == SIGINT || sig == SIGTERM) {
      ++interrupts;
      result.interrupted = true;
      const int forward = interrupts == 1 ? SIGINT : SIGKILL;
      for (const auto& [pid, r] : running) kill(pid, forward);
      progress.Message(interrupts == 1
                           ? "interrupted: stopping " + std::to_string(running.size()) +
                                 " running variants (again to kill them)"
                           : "killing " + std::to_string(running.size()) + " running variants",
                       static_cast<int>(running.size()));
    }
    int status = 0;
    pid_t pid;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) finish(pid, status);
  }
  progress.End();
  result.not_run += static_cast<int>(todo.size() - next);

  sigprocmask(SIG_SETMASK, &old_mask, nullptr);
  sigaction(SIGCHLD, &old_chld, nullptr);
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace clever::sweep
