#include "clever/render/audio_mux.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "clever/core/error.h"

namespace clever::render {

namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() > 2000) s = "..." + s.substr(s.size() - 2000);
  return s;
}

}  // namespace

void MuxAudioTrack(const std::string& video_path, const std::string& wav_path,
                   const std::string& out_path, const std::string& ffmpeg) {
  if (out_path == video_path || out_path == wav_path)
    throw RunError("MuxAudioTrack: the output '" + out_path + "' is one of the inputs");
  std::vector<std::string> args = {
      ffmpeg, "-hide_banner", "-nostats", "-loglevel", "error", "-y",    "-i",    video_path,
      "-i",   wav_path,       "-map",     "0:v:0",     "-map",  "1:a:0", "-c:v",  "copy",
      "-c:a", "aac",          "-b:a",     "128k",      "-f",    "mp4",   out_path};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log_path = out_path + ".ffmpeg.log";
  const int log_fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw RunError("MuxAudioTrack: cannot write '" + log_path + "': " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  const int fork_errno = errno;
  close(log_fd);
  if (pid < 0) {
    std::remove(log_path.c_str());
    throw RunError(std::string("MuxAudioTrack: fork: ") + std::strerror(fork_errno));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string messages = ReadAll(log_path);
    std::remove(log_path.c_str());
    std::remove(out_path.c_str());
    throw RunError("MuxAudioTrack: ffmpeg failed (status " + std::to_string(status) + ") muxing '" +
                   wav_path + "' into '" + video_path + "'" +
                   (WIFEXITED(status) && WEXITSTATUS(status) == 127
                        ? " (is ffmpeg installed and in PATH?)"
                        : "") +
                   (messages.empty() ? "" : ": " + messages));
  }
  std::remove(log_path.c_str());
}

}  // namespace clever::render
