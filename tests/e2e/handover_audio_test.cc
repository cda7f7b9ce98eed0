// End-to-end tests of the hand-over's sound (issue 15): the run's audio.wav (format, duration), the
// tone against the trajectory's `support`, `tone_hz` and `mode` columns (the rising pitch while
// waiting, the two pulses where the log first says confirm), the WAV as the audio track of the
// run's video, and bit-identical outputs for the same scenario and seed. One run of
// handover_slow_ramp.yaml, shortened to 7 s (released at 5.5 s), shared by the tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadColumns;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;
using ::clever::test::Shell;

const std::string kScenario =
    std::string(CLEVER_SOURCE_DIR) + "/scenarios/handover_slow_ramp.yaml --set duration_s=7";

struct Wav {
  int channels = 0, sample_rate = 0, bits = 0;
  std::vector<double> samples;  ///< full scale [-1, 1]
};

std::uint32_t U32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
std::uint16_t U16(const std::string& b, std::size_t at) {
  std::uint16_t v = 0;
  std::memcpy(&v, b.data() + at, 2);
  return v;
}

/// A RIFF/WAVE file's fmt and data chunks (16-bit PCM).
Wav ReadWav(const fs::path& path) {
  const std::string b = ReadFile(path);
  Wav w;
  if (b.size() < 12 || b.compare(0, 4, "RIFF") != 0 || b.compare(8, 4, "WAVE") != 0) return w;
  for (std::size_t at = 12; at + 8 <= b.size();) {
    const std::string id = b.substr(at, 4);
    const std::uint32_t size = U32(b, at + 4);
    if (id == "fmt ") {
      w.channels = U16(b, at + 10);
      w.sample_rate = static_cast<int>(U32(b, at + 12));
      w.bits = U16(b, at + 22);
    } else if (id == "data") {
      for (std::size_t i = 0; i + 1 < size && at + 8 + i + 1 < b.size(); i += 2) {
        std::int16_t s = 0;
        std::memcpy(&s, b.data() + at + 8 + i, 2);
        w.samples.push_back(s / 32768.0);
      }
    }
    at += 8 + size + (size & 1);
  }
  return w;
}

double Rms(const Wav& w, double from_s, double to_s) {
  const auto a = static_cast<std::size_t>(std::lround(from_s * w.sample_rate));
  const auto b = static_cast<std::size_t>(std::lround(to_s * w.sample_rate));
  double sum = 0;
  for (std::size_t i = a; i < b; ++i) sum += w.samples[i] * w.samples[i];
  return std::sqrt(sum / static_cast<double>(b - a));
}

/// The frequency from the sign changes in [from_s, to_s).
double FrequencyHz(const Wav& w, double from_s, double to_s) {
  const auto a = static_cast<std::size_t>(std::lround(from_s * w.sample_rate));
  const auto b = static_cast<std::size_t>(std::lround(to_s * w.sample_rate));
  int changes = 0;
  for (std::size_t i = a + 1; i < b; ++i)
    changes += (w.samples[i - 1] < 0) != (w.samples[i] < 0) ? 1 : 0;
  return changes / (2.0 * (to_s - from_s));
}

class HandoverAudio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(::clever::test::SuiteTempDir("clever_handover_audio_"));
    const auto r = RunClever("run " + kScenario + " --set expect=[] --quiet --out " +
                             Run("a").string() + " --video " + (Run("a") / "video.mp4").string() +
                             " --size 320x240 --quality draft --camera top");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path Run(const std::string& name) { return *dir_ / name; }
  static fs::path* dir_;
};
fs::path* HandoverAudio::dir_ = nullptr;

TEST_F(HandoverAudio, TheRunWritesItsToneAsAMono16Bit48kHzWavLastingTheWholeRun) {
  const Wav w = ReadWav(Run("a") / "audio.wav");
  EXPECT_EQ(w.channels, 1);
  EXPECT_EQ(w.sample_rate, 48000);
  EXPECT_EQ(w.bits, 16);
  EXPECT_EQ(w.samples.size(), 7u * 48000u);  // 7 s simulated
  EXPECT_FALSE(fs::exists(Run("a") / "audio.partial.wav"));
}

// The row at t logs the control tick at t - 0.25 s (the rows come after the physics step, before
// the control tick of their instant). The pulses begin at that tick t0: 50 ms silence, 60 ms at
// 1200 Hz, 50 ms silence, 60 ms at 1200 Hz, then silence (audio/tone_mapping.h). The windows keep
// 10 ms from each edge (5 ms fades).
TEST_F(HandoverAudio, TheTwoPulsesSoundWhereTheLogFirstSaysConfirm) {
  const auto cols = ReadColumns((Run("a") / "trajectory.csv").string());
  const Wav w = ReadWav(Run("a") / "audio.wav");
  const auto& mode = cols.at("mode");
  std::size_t row = 0;
  while (row < mode.size() && mode[row] != 12) ++row;
  ASSERT_LT(row, mode.size()) << "no confirm row";
  const double t0 = cols.at("t")[row] - 0.25;
  EXPECT_LT(Rms(w, t0 + 0.01, t0 + 0.04), 0.01);
  EXPECT_GT(Rms(w, t0 + 0.06, t0 + 0.10), 0.3);  // a sine of amplitude 0.5 has an RMS of 0.354
  EXPECT_NEAR(FrequencyHz(w, t0 + 0.06, t0 + 0.10), 1200, 30);
  EXPECT_LT(Rms(w, t0 + 0.12, t0 + 0.15), 0.01);
  EXPECT_GT(Rms(w, t0 + 0.17, t0 + 0.21), 0.3);
  EXPECT_NEAR(FrequencyHz(w, t0 + 0.17, t0 + 0.21), 1200, 30);
  EXPECT_LT(Rms(w, t0 + 0.23, t0 + 0.25), 0.01);
  // And nowhere else: the rest of the confirmation and everything after the release is silent.
  EXPECT_LT(Rms(w, t0 + 0.25, 7.0), 0.01);
}

// While waiting, the tone of the period that ends at a row is the row's tone_hz, and tone_hz is
// the pitch of the row's support: 300 Hz x 4^(support / 0.95).
TEST_F(HandoverAudio, TheToneRisesWithTheLoggedSupportWhileWaiting) {
  const auto cols = ReadColumns((Run("a") / "trajectory.csv").string());
  const Wav w = ReadWav(Run("a") / "audio.wav");
  int checked = 0;
  double previous_hz = 0;
  for (std::size_t i = 0; i < cols.at("t").size(); ++i) {
    if (cols.at("mode")[i] != 11 || cols.at("support")[i] < 0.1) continue;
    const double t = cols.at("t")[i], hz = cols.at("tone_hz")[i], s = cols.at("support")[i];
    EXPECT_NEAR(hz, 300.0 * std::pow(4.0, s / 0.95), 1e-6 * hz) << "t = " << t;
    EXPECT_NEAR(FrequencyHz(w, t - 0.2, t - 0.01), hz, 0.02 * hz) << "t = " << t;
    EXPECT_GT(hz, previous_hz) << "t = " << t;  // the slow ramp lifts more every period
    previous_hz = hz;
    ++checked;
  }
  EXPECT_GE(checked, 6);  // the 3 s ramp from 10 % to full support
}

TEST_F(HandoverAudio, TheVideoCarriesTheWavAsItsAudioTrack) {
  const std::string video = (Run("a") / "video.mp4").string();
  const auto r = Shell(
      "ffprobe -v error -select_streams a:0 -show_entries stream=codec_name,sample_rate,channels "
      "-of csv=p=0 '" +
      video + "'");
  EXPECT_EQ(r.output, "aac,48000,1\n");
  const double audio_s = std::stod(Shell("ffprobe -v error -select_streams a:0 -show_entries "
                                         "stream=duration -of csv=p=0 '" +
                                         video + "'")
                                       .output);
  EXPECT_NEAR(audio_s, 7.0, 0.05);
}

// `clever render` of the recorded run muxes the run's audio.wav as well: decoded back (AAC, so
// not bit for bit), the re-rendered video sounds the run's tone where the WAV does, the pulses
// included.
TEST_F(HandoverAudio, TheReRenderedRunSoundsAsTheRunItself) {
  const fs::path video = Run("a") / "rerender.mp4";
  const auto r = RunClever("render " + Run("a").string() + " --video " + video.string() +
                           " --size 320x240 --quality draft --camera top");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("audio track"));
  EXPECT_EQ(Shell("ffprobe -v error -select_streams a:0 -show_entries "
                  "stream=codec_name,sample_rate,channels -of csv=p=0 '" +
                  video.string() + "'")
                .output,
            "aac,48000,1\n");
  const fs::path decoded = Run("a") / "rerender_audio.wav";
  ASSERT_EQ(Shell("ffmpeg -v error -y -i '" + video.string() +
                  "' -vn -acodec pcm_s16le -ar 48000 -ac 1 '" + decoded.string() + "'")
                .exit_code,
            0);
  const Wav run = ReadWav(Run("a") / "audio.wav");
  const Wav back = ReadWav(decoded);
  ASSERT_EQ(back.sample_rate, 48000);
  ASSERT_NEAR(static_cast<double>(back.samples.size()), static_cast<double>(run.samples.size()),
              0.05 * 48000);
  // Compared in 0.1 s windows over the run: loud where the WAV is loud, at the same pitch; silent
  // where it is silent.
  int loud = 0;
  for (double t = 0.05; t + 0.1 < 6.9; t += 0.1) {
    const double rms = Rms(run, t, t + 0.1);
    if (rms > 0.3) {
      ++loud;
      EXPECT_GT(Rms(back, t, t + 0.1), 0.25) << "t = " << t;
      EXPECT_NEAR(FrequencyHz(back, t, t + 0.1), FrequencyHz(run, t, t + 0.1),
                  0.03 * FrequencyHz(run, t, t + 0.1))
          << "t = " << t;
    } else if (rms < 0.001 && Rms(run, t - 0.05, t + 0.15) < 0.001) {
      EXPECT_LT(Rms(back, t, t + 0.1), 0.01) << "t = " << t;
    }
  }
  EXPECT_GE(loud, 20);  // the tone while waiting, about 3 s
  // The two pulses, where the log first says confirm (see TheTwoPulsesSound...).
  const auto cols = ReadColumns((Run("a") / "trajectory.csv").string());
  std::size_t row = 0;
  while (row < cols.at("mode").size() && cols.at("mode")[row] != 12) ++row;
  ASSERT_LT(row, cols.at("mode").size());
  const double t0 = cols.at("t")[row] - 0.25;
  EXPECT_GT(Rms(back, t0 + 0.06, t0 + 0.10), 0.25);
  EXPECT_GT(Rms(back, t0 + 0.17, t0 + 0.21), 0.25);
  EXPECT_LT(Rms(back, t0 + 0.12, t0 + 0.15), 0.05);
}

TEST_F(HandoverAudio, TheSameScenarioAndSeedGiveBitIdenticalTrajectoryAndWav) {
  const auto r = RunClever("run " + kScenario + " --set expect=[] --quiet --no-video --out " +
                           Run("b").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(Run("a") / "trajectory.csv"), ReadFile(Run("b") / "trajectory.csv"));
  EXPECT_EQ(ReadFile(Run("a") / "audio.wav"), ReadFile(Run("b") / "audio.wav"));
}

}  // namespace
