#pragma once
/// Encodes RGB frames to an H.264 MP4 by piping them to an `ffmpeg` child process.
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace clever::render {

struct VideoSettings {
  int width = 640;   ///< Must be even (yuv420p): odd sizes are refused, not rounded.
  int height = 480;  ///< Must be even.
  int fps = 30;
  int fps_den = 1;  ///< The frame rate is fps / fps_den frames/s, e.g. 1000/33 for one every 33 ms.
  int crf = 23;
  std::string preset = "veryfast";
  std::string ffmpeg = "ffmpeg";  ///< Program name (looked up in PATH) or path.
};

/// Runs `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS[/DEN] -i - -c:v libx264 -preset P -pix_fmt
/// yuv420p -crf C -f mp4 PATH.partial` (exec'd directly, no shell) and streams frames to its
/// standard input. Finish() waits for ffmpeg, checks its exit status and renames PATH.partial to
/// PATH, so a file at PATH is always complete. Destroyed without Finish(), it stops ffmpeg and
/// removes PATH.partial. ffmpeg's messages go to PATH.ffmpeg.log, quoted in the exception when
/// ffmpeg fails, then removed.
class VideoEncoder {
 public:
  /// Throws clever::InputError for odd or non-positive sizes or fps, std::runtime_error when ffmpeg
  /// cannot be started (e.g. not installed).
  VideoEncoder(std::string path, const VideoSettings& settings);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Appends one frame of width*height*3 bytes, top row first. Throws clever::InputError for a
  /// wrong size, clever::RunError when ffmpeg has stopped (its messages quoted).
  void AddFrame(const std::vector<std::uint8_t>& rgb_top_down);

  /// Ends the stream, waits for ffmpeg and moves the file into place. Throws clever::RunError when
  /// ffmpeg fails. Further calls do nothing.
  void Finish();

  int frames_written() const { return frames_; }
  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_path_; }

 private:
  /// Closes the pipe, waits for ffmpeg and returns its wait status.
  int CloseAndWait();
  [[noreturn]] void ThrowFfmpegFailed(const std::string& what, int wait_status);

  std::string path_;
  std::string partial_path_;
  std::string log_path_;
  VideoSettings settings_;
  int pipe_fd_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace clever::render
