#pragma once
/// Encodes RGB frames to an H.264 MP4 by piping them to an `ffmpeg` child process.
#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace clever::render {

struct VideoSettings {
  int width = 640;   ///< Must be even (yuv420p): odd sizes are refused, not rounded.
  int height = 480;  ///< Must be even.
  int fps = 30;
  int fps_den = 1;  ///< The frame rate is fps / fps_den frames/s, e.g. 1000/33 for one every 33 ms.
  int crf = 23;
  std::string preset = "veryfast";
  /// Encoder threads (`-threads`); 0 lets ffmpeg choose (about 1.5 per core), which on a small
  /// machine competes with the software rasteriser for every core.
  int threads = 0;
  /// Frames AddFrame may hand over before it waits: a writer thread sends them to ffmpeg, so the
  /// next frame renders while ffmpeg reads and encodes (ffmpeg reads its input between frames it
  /// encodes; a direct send blocks the renderer for the whole encode).
  int max_queued_frames = 3;
  std::string ffmpeg = "ffmpeg";  ///< Program name (looked up in PATH) or path.
};

/// Runs `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS[/DEN] -i - -c:v libx264 -preset P -pix_fmt
/// yuv420p -crf C -f mp4 PATH.partial` (exec'd directly, no shell) and streams frames to its
/// standard input. Finish() waits for ffmpeg, checks its exit status and renames PATH.partial to
/// PATH, so a file at PATH is always complete. Destroyed without Finish(), it stops ffmpeg and
/// removes PATH.partial. ffmpeg's messages go to PATH.ffmpeg.log, quoted in the exception when
/// ffmpeg fails, then removed. Frames are sent by a writer thread (see
/// VideoSettings::max_queued_frames); a failure it meets is thrown by the next AddFrame or Finish.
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

  [[nodiscard]] int frames_written() const { return frames_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& partial_path() const { return partial_path_; }

 private:
  /// Closes the pipe, waits for ffmpeg and returns its wait status.
  int CloseAndWait();
  [[noreturn]] void ThrowFfmpegFailed(const std::string& what, int wait_status);
  /// Sends queued frames until the queue is closed and empty, or a send fails.
  void WriterLoop();
  /// Closes the queue and joins the writer thread; returns whether every frame was sent.
  bool StopWriter();

  std::string path_;
  std::string partial_path_;
  std::string log_path_;
  VideoSettings settings_;
  int pipe_fd_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
  bool finished_ = false;

  std::mutex mutex_;
  std::condition_variable queue_changed_;
  std::deque<std::vector<std::uint8_t>> queue_;   ///< guarded by mutex_
  std::vector<std::vector<std::uint8_t>> spare_;  ///< sent frames' buffers, reused; mutex_
  bool closing_ = false;                          ///< mutex_
  bool send_failed_ = false;                      ///< mutex_
  int frames_sent_ = 0;                           ///< mutex_
  std::thread writer_;
};

}  // namespace clever::render
