#include "clever/render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "clever/core/error.h"

namespace clever::render {
namespace {

std::string ReadTail(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string DescribeStatus(int wait_status) {
  if (WIFEXITED(wait_status)) return "exit status " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) return "signal " + std::to_string(WTERMSIG(wait_status));
  return "wait status " + std::to_string(wait_status);
}

}  // namespace

VideoEncoder::VideoEncoder(std::string path, const VideoSettings& settings)
    : path_(std::move(path)), settings_(settings) {
  const std::string size = std::to_string(settings.width) + "x" + std::to_string(settings.height);
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 != 0 ||
      settings.height % 2 != 0) {
    throw InputError("VideoEncoder: frame size " + size +
                     " is not allowed; H.264 in yuv420p needs a positive, even width and height");
  }
  if (settings.fps <= 0 || settings.fps_den <= 0) {
    throw InputError("VideoEncoder: fps is " + std::to_string(settings.fps) + "/" +
                     std::to_string(settings.fps_den) + ", expected > 0");
  }
  const std::string rate =
      std::to_string(settings.fps) +
      (settings.fps_den == 1 ? std::string() : "/" + std::to_string(settings.fps_den));
  if (path_.empty()) throw InputError("VideoEncoder: empty output path");
  partial_path_ = path_ + ".partial";
  log_path_ = path_ + ".ffmpeg.log";

  std::vector<std::string> args = {settings.ffmpeg,
                                   "-hide_banner",
                                   "-nostats",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-r",
                                   rate,
                                   "-i",
                                   "-",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   settings.preset,
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-crf",
                                   std::to_string(settings.crf),
                                   "-threads",
                                   std::to_string(settings.threads),
                                   "-f",
                                   "mp4",
                                   partial_path_};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // A socket pair instead of a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE without
  // SIGPIPE, so no process-wide signal handling is needed.
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw std::runtime_error(std::string("VideoEncoder: socketpair: ") + std::strerror(errno));
  }
  int exec_error[2];  // the child reports a failed exec through this close-on-exec pipe
  if (pipe2(exec_error, O_CLOEXEC) != 0) {
    close(sv[0]);
    close(sv[1]);
    throw std::runtime_error(std::string("VideoEncoder: pipe2: ") + std::strerror(errno));
  }
  const int log_fd = open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    const int e = errno;
    close(sv[0]);
    close(sv[1]);
    close(exec_error[0]);
    close(exec_error[1]);
    throw InputError("VideoEncoder: cannot write next to '" + path_ + "': " + std::strerror(e));
  }

  pid_ = fork();
  if (pid_ == 0) {  // child: only async-signal-safe calls until exec
    dup2(sv[1], STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    execvp(argv[0], argv.data());
    const int e = errno;
    if (write(exec_error[1], &e, sizeof(e)) < 0) _exit(127);
    _exit(127);
  }
  const int fork_errno = errno;
  close(sv[1]);
  close(log_fd);
  close(exec_error[1]);
  if (pid_ < 0) {
    close(sv[0]);
    close(exec_error[0]);
    throw std::runtime_error(std::string("VideoEncoder: fork: ") + std::strerror(fork_errno));
  }
  pipe_fd_ = sv[0];
  int child_errno = 0;
  ssize_t n;
  do {
    n = read(exec_error[0], &child_errno, sizeof(child_errno));
  } while (n < 0 && errno == EINTR);
  close(exec_error[0]);
  if (n == static_cast<ssize_t>(
               sizeof(child_errno))) {  // exec failed; a successful exec closes the pipe
    CloseAndWait();
    std::remove(log_path_.c_str());
    throw std::runtime_error("VideoEncoder: cannot run '" + settings.ffmpeg +
                             "': " + std::strerror(child_errno) +
                             (child_errno == ENOENT ? " (is ffmpeg installed and in PATH?)" : ""));
  }
  if (settings_.max_queued_frames < 1) settings_.max_queued_frames = 1;
  try {
    writer_ = std::thread([this] { WriterLoop(); });
  } catch (...) {
    kill(pid_, SIGKILL);
    CloseAndWait();
    std::remove(partial_path_.c_str());
    std::remove(log_path_.c_str());
    throw;
  }
}

void VideoEncoder::WriterLoop() {
  for (;;) {
    std::vector<std::uint8_t> frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      queue_changed_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, everything sent
      frame.swap(queue_.front());
      queue_.pop_front();
    }
    queue_changed_.notify_all();
    const std::uint8_t* p = frame.data();
    std::size_t left = frame.size();
    bool ok = true;
    while (left > 0) {
      const ssize_t n = send(pipe_fd_, p, left, MSG_NOSIGNAL);
      if (n < 0) {
        if (errno == EINTR) continue;
        ok = false;
        break;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!ok) {
        send_failed_ = true;
        queue_.clear();
      } else {
        ++frames_sent_;
        spare_.push_back(std::move(frame));
      }
    }
    queue_changed_.notify_all();
    if (!ok) return;
  }
}

bool VideoEncoder::StopWriter() {
  if (writer_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
    }
    queue_changed_.notify_all();
    writer_.join();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return !send_failed_;
}

VideoEncoder::~VideoEncoder() {
  if (finished_) return;
  // The file is thrown away: wake a send blocked on a full socket at once (EPIPE) and stop ffmpeg
  // without letting it flush what it holds.
  if (pipe_fd_ >= 0) shutdown(pipe_fd_, SHUT_RDWR);
  if (pid_ > 0) kill(pid_, SIGKILL);
  StopWriter();
  CloseAndWait();
  std::remove(partial_path_.c_str());
  std::remove(log_path_.c_str());
}

int VideoEncoder::CloseAndWait() {
  if (pipe_fd_ >= 0) {
    close(pipe_fd_);
    pipe_fd_ = -1;
  }
  int status = 0;
  if (pid_ > 0) {
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  return status;
}

void VideoEncoder::ThrowFfmpegFailed(const std::string& what, int wait_status) {
  const std::string log = ReadTail(log_path_, 800);
  finished_ = true;  // nothing left to clean up but the files
  std::remove(partial_path_.c_str());
  std::remove(log_path_.c_str());
  throw RunError("VideoEncoder: ffmpeg " + what + " writing '" + path_ + "' (" +
                 DescribeStatus(wait_status) + ")" + (log.empty() ? std::string() : ": " + log));
}

void VideoEncoder::AddFrame(const std::vector<std::uint8_t>& rgb_top_down) {
  const std::size_t expected =
      static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height) * 3;
  if (rgb_top_down.size() != expected) {
    throw InputError("VideoEncoder::AddFrame: frame has " + std::to_string(rgb_top_down.size()) +
                     " bytes, expected " + std::to_string(expected) + " for " +
                     std::to_string(settings_.width) + "x" + std::to_string(settings_.height) +
                     " RGB");
  }
  if (finished_ || pipe_fd_ < 0) throw RunError("VideoEncoder::AddFrame after Finish()");
  {
    std::unique_lock<std::mutex> lock(mutex_);
    queue_changed_.wait(lock, [this] {
      return send_failed_ || static_cast<int>(queue_.size()) < settings_.max_queued_frames;
    });
    if (!send_failed_) {
      std::vector<std::uint8_t> frame;
      if (!spare_.empty()) {
        frame.swap(spare_.back());
        spare_.pop_back();
      }
      frame.assign(rgb_top_down.begin(), rgb_top_down.end());
      queue_.push_back(std::move(frame));
    }
  }
  bool failed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    failed = send_failed_;
  }
  if (failed) {
    int sent;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sent = frames_sent_;
    }
    StopWriter();
    const int status = CloseAndWait();
    ThrowFfmpegFailed("stopped at frame " + std::to_string(sent), status);
  }
  queue_changed_.notify_all();
  ++frames_;
}

void VideoEncoder::Finish() {
  if (finished_) return;
  const bool all_sent = StopWriter();
  const int status = CloseAndWait();
  if (!all_sent && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    ThrowFfmpegFailed("stopped reading after " + std::to_string(frames_sent_) + " of " +
                          std::to_string(frames_) + " frames",
                      status);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ThrowFfmpegFailed("failed", status);
  finished_ = true;
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    std::remove(partial_path_.c_str());
    throw RunError("VideoEncoder: cannot rename '" + partial_path_ + "' to '" + path_ +
                   "': " + std::strerror(e));
  }
  std::remove(log_path_.c_str());
}

}  // namespace clever::render
