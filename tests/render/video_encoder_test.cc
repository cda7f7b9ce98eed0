#include "clever/render/video_encoder.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "command.h"

namespace clever::render {
namespace {

namespace fs = std::filesystem;
using testing::RunCommand;
using testing::TempDir;

std::vector<std::uint8_t> Frame(int width, int height, int i) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width * height * 3));
  for (std::size_t k = 0; k < rgb.size(); ++k)
    rgb[k] = static_cast<std::uint8_t>((k / 3 + 4 * i) % 256);
  return rgb;
}

VideoSettings Small() {
  VideoSettings s;
  s.width = 64;
  s.height = 48;
  s.fps = 30;
  return s;
}

TEST(VideoEncoder, TwoSecondsAtThirtyFramesPerSecondGiveSixtyFramesOfTheRightSizeAndDuration) {
  TempDir dir("clever_video");
  const std::string path = dir.File("two_seconds.mp4");
  {
    VideoEncoder video(path, Small());
    for (int i = 0; i < 60; ++i) video.AddFrame(Frame(64, 48, i));
    video.Finish();
    EXPECT_EQ(video.frames_written(), 60);
  }
  const std::string stream = RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height "
      "-of csv=p=0 '" +
      path + "'");
  EXPECT_EQ(stream, "64,48,60\n");
  const double duration_s = std::stod(
      RunCommand("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + path + "'"));
  EXPECT_NEAR(duration_s, 2.0, 0.05);
  EXPECT_FALSE(fs::exists(path + ".ffmpeg.log"));
}

TEST(VideoEncoder, TheFinalNameAppearsOnlyAfterFinish) {
  TempDir dir("clever_video_rename");
  const std::string path = dir.File("out.mp4");
  VideoEncoder video(path, Small());
  for (int i = 0; i < 10; ++i) video.AddFrame(Frame(64, 48, i));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(video.partial_path(), path + ".partial");
  video.Finish();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 0u);
  EXPECT_FALSE(fs::exists(video.partial_path()));
}

TEST(VideoEncoder, DestroyedWithoutFinishLeavesNoFileBehind) {
  TempDir dir("clever_video_abandon");
  const std::string path = dir.File("abandoned.mp4");
  {
    VideoEncoder video(path, Small());
    for (int i = 0; i < 10; ++i) video.AddFrame(Frame(64, 48, i));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fs::exists(path + ".ffmpeg.log"));
}

TEST(VideoEncoder, OddSizesAreRefusedRatherThanRounded) {
  TempDir dir("clever_video_odd");
  VideoSettings s = Small();
  s.width = 65;
  try {
    VideoEncoder video(dir.File("odd.mp4"), s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("65x48"), std::string::npos) << e.what();
  }
}

TEST(VideoEncoder, AFrameOfTheWrongSizeIsRefused) {
  TempDir dir("clever_video_wrong");
  VideoEncoder video(dir.File("wrong.mp4"), Small());
  EXPECT_THROW(video.AddFrame(Frame(32, 48, 0)), InputError);
}

TEST(VideoEncoder, AMissingFfmpegIsReportedByName) {
  TempDir dir("clever_video_missing");
  VideoSettings s = Small();
  s.ffmpeg = "/nonexistent/ffmpeg";
  try {
    VideoEncoder video(dir.File("x.mp4"), s);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run '/nonexistent/ffmpeg'"), std::string::npos)
        << e.what();
  }
}

TEST(VideoEncoder, AFailingFfmpegIsReportedWithItsMessageAndLeavesNoFile) {
  TempDir dir("clever_video_fail");
  const std::string path = dir.File("fail.mp4");
  VideoSettings s = Small();
  s.preset = "no-such-preset";
  try {
    VideoEncoder video(path, s);
    for (int i = 0; i < 200; ++i) video.AddFrame(Frame(64, 48, i));
    video.Finish();
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

/// A stand-in for ffmpeg: a shell script with the given body, made executable.
std::string FakeFfmpeg(const TempDir& dir, const std::string& name, const std::string& body) {
  const std::string path = dir.File(name);
  {
    std::ofstream out(path);
    out << "#!/bin/sh\n" << body << "\n";
  }
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

TEST(VideoEncoder, AnFfmpegThatDiesMidStreamIsReportedWithItsMessageAndLeavesNoFile) {
  TempDir dir("clever_video_dies");
  const std::string path = dir.File("dies.mp4");
  VideoSettings s = Small();
  // Reads two frames' worth, then fails.
  s.ffmpeg =
      FakeFfmpeg(dir, "ffmpeg", "head -c 18432 > /dev/null; echo 'fake: gave up' >&2; exit 3");
  try {
    VideoEncoder video(path, s);
    for (int i = 0; i < 2000; ++i) video.AddFrame(Frame(64, 48, i));
    video.Finish();
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("fake: gave up"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(VideoEncoder, AnFfmpegThatStopsReadingButExitsZeroIsAnErrorNotAShortVideo) {
  TempDir dir("clever_video_short");
  const std::string path = dir.File("short.mp4");
  VideoSettings s = Small();
  s.ffmpeg = FakeFfmpeg(dir, "ffmpeg", "head -c 18432 > /dev/null; exit 0");
  EXPECT_THROW(
      {
        VideoEncoder video(path, s);
        for (int i = 0; i < 2000; ++i) video.AddFrame(Frame(64, 48, i));
        video.Finish();
      },
      RunError);
  EXPECT_FALSE(fs::exists(path));
}

TEST(VideoEncoder, DestroyingItWhileFfmpegIgnoresSigtermAndReadsNothingReturns) {
  TempDir dir("clever_video_stuck");
  VideoSettings s;
  s.width = 640;
  s.height = 480;
  s.ffmpeg = FakeFfmpeg(dir, "ffmpeg", "trap '' TERM; exec sleep 60");
  {
    VideoEncoder video(dir.File("stuck.mp4"), s);
    // Fills the queue and the socket: the writer thread is blocked in send() when this returns.
    for (int i = 0; i < s.max_queued_frames + 1; ++i) video.AddFrame(Frame(640, 480, i));
  }  // the destructor must not wait for the stuck ffmpeg (a hang here times the test out)
  EXPECT_FALSE(fs::exists(dir.File("stuck.mp4")));
  EXPECT_FALSE(fs::exists(dir.File("stuck.mp4.partial")));
}

}  // namespace
}  // namespace clever::render
