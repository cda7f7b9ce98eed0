// The run's audio end to end without the runner: a hand-over's per-tick tone stream (the support
// rising, full support at one tick, confirmation, release) through ToneMapping and AudioTrack into
// a WAV, read back with libsndfile and checked from its samples.
#include "clever/audio/audio_track.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "clever/audio/tone_mapping.h"
#include "clever/audio/wav_writer.h"
#include "clever/core/error.h"

namespace clever::audio {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(CLEVER_BINARY_DIR) / "audio_test_output";
  fs::create_directories(dir);
  return (dir / name).string();
}

struct Wav {
  SF_INFO info{};
  std::vector<float> x;
};

Wav ReadWav(const std::string& path) {
  Wav w;
  SNDFILE* f = sf_open(path.c_str(), SFM_READ, &w.info);
  EXPECT_NE(f, nullptr) << sf_strerror(nullptr);
  if (f == nullptr) return w;
  w.x.resize(static_cast<std::size_t>(w.info.frames * w.info.channels));
  EXPECT_EQ(sf_readf_float(f, w.x.data(), w.info.frames), w.info.frames);
  sf_close(f);
  return w;
}

// A sounding stretch of the envelope: RMS over 2 ms windows x sqrt(2) (the amplitude of a sine)
// above half the tone's amplitude.
struct Burst {
  double begin_s = 0.0, end_s = 0.0;
};

std::vector<Burst> Bursts(const std::vector<float>& x, int fs, double threshold) {
  const std::size_t win = static_cast<std::size_t>(fs / 500);
  std::vector<Burst> out;
  bool on = false;
  for (std::size_t i = 0; i + win <= x.size(); i += win) {
    double sum = 0.0;
    for (std::size_t j = i; j < i + win; ++j) sum += static_cast<double>(x[j]) * x[j];
    const bool loud = std::sqrt(2.0 * sum / static_cast<double>(win)) > threshold;
    const double t = static_cast<double>(i) / fs;
    if (loud && !on) out.push_back({t, t});
    if (loud) out.back().end_s = t + static_cast<double>(win) / fs;
    on = loud;
  }
  return out;
}

double ZeroCrossingHz(const std::vector<float>& x, double from_s, double to_s, int fs) {
  const auto a = static_cast<std::size_t>(from_s * fs), b = static_cast<std::size_t>(to_s * fs);
  long first = -1, last = -1, count = 0;
  for (std::size_t i = a + 1; i < b; ++i) {
    if (x[i - 1] < 0.0f && x[i] >= 0.0f) {
      if (first < 0) first = static_cast<long>(i);
      last = static_cast<long>(i);
      ++count;
    }
  }
  return count < 2 ? 0.0 : static_cast<double>(count - 1) * fs / static_cast<double>(last - first);
}

// What the runner would log per 4 Hz control tick: time, supported fraction, tone kind.
struct TickLog {
  double t_s;
  double support;
  ToneKind tone;
};

// Silent until the worker touches at 1 s, the support rising 0.1 per tick from 0.1 to 0.9, full
// (1.0) from 3.25 s: the pulses at that tick, silence while confirming, released at 3.75 s.
std::vector<TickLog> HandoverLog() {
  std::vector<TickLog> log;
  for (int k = 0; k <= 18; ++k) {
    const double t = 0.25 * k;
    if (t < 1.0) {
      log.push_back({t, 0.0, ToneKind::kSilent});
    } else if (t < 3.25) {
      log.push_back({t, 0.1 * (k - 3), ToneKind::kPitch});
    } else {
      log.push_back(
          {t, t < 3.75 ? 1.0 : 0.0, t == 3.25 ? ToneKind::kFullSupportPulses : ToneKind::kSilent});
    }
  }
  return log;
}

TEST(AudioTrackTest, TheWavHasTheRunsDurationAndSampleRateInMono16Bit) {
  const ToneMapping mapping({});
  AudioTrack track;
  for (const TickLog& row : HandoverLog()) {
    for (const ToneEvent& e : mapping.Events(row.t_s, row.tone, row.support))
      ASSERT_EQ(track.Add(e), AddStatus::kAdded);
  }
  const std::string path = TempPath("handover.wav");
  std::remove(path.c_str());
  track.WriteWav(path, 4.5);
  EXPECT_FALSE(fs::exists(PartialWavPath(path)));
  const Wav w = ReadWav(path);
  EXPECT_EQ(w.info.samplerate, 48000);
  EXPECT_EQ(w.info.channels, 1);
  EXPECT_EQ(w.info.frames, 216000);  // 4.5 s x 48 kHz
  EXPECT_EQ(w.info.format, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
}

TEST(AudioTrackTest, TheTwoPulsesAreWhereTheLogSaysFullSupportBegins) {
  const ToneMapping mapping({});
  AudioTrack track;
  const std::vector<TickLog> log = HandoverLog();
  for (const TickLog& row : log) {
    for (const ToneEvent& e : mapping.Events(row.t_s, row.tone, row.support))
      ASSERT_EQ(track.Add(e), AddStatus::kAdded);
  }
  const std::string path = TempPath("pulses.wav");
  track.WriteWav(path, 4.5);
  const Wav w = ReadWav(path);
  ASSERT_EQ(w.x.size(), 216000u);

  const std::vector<Burst> bursts = Bursts(w.x, 48000, 0.25);
  for (const Burst& b : bursts) std::printf("burst %.3f - %.3f s\n", b.begin_s, b.end_s);
  // The rising tone (1.0 to 3.25 s), then the two pulses, then silence.
  ASSERT_EQ(bursts.size(), 3u);
  // Edges measured within 2 ms (the envelope window) of the events; 6 ms allowed: the window and
  // the 5 ms fade, well short of the 50 ms between the pulses.
  const double tol_s = 0.006;
  EXPECT_NEAR(bursts[0].begin_s, 1.0, tol_s);
  EXPECT_NEAR(bursts[0].end_s, 3.25, tol_s);
  double full_from = -1.0;
  for (const TickLog& row : log) {
    if (row.support >= 0.95) {
      full_from = row.t_s;
      break;
    }
  }
  ASSERT_DOUBLE_EQ(full_from, 3.25);
  EXPECT_NEAR(bursts[1].begin_s, full_from + 0.05, tol_s);
  EXPECT_NEAR(bursts[1].end_s, full_from + 0.11, tol_s);
  EXPECT_NEAR(bursts[2].begin_s, full_from + 0.16, tol_s);
  EXPECT_NEAR(bursts[2].end_s, full_from + 0.22, tol_s);
  // Pulses at the full-support pitch, the rising tone at the mapping's pitch of its tick. Zero
  // crossings on whole samples over 50 ms and 200 ms windows; measured residuals printed.
  const double pulse_hz = ZeroCrossingHz(w.x, full_from + 0.055, full_from + 0.105, 48000);
  const double tone_05_hz = ZeroCrossingHz(w.x, 2.02, 2.23, 48000);
  const double tone_01_hz = ZeroCrossingHz(w.x, 1.02, 1.23, 48000);
  std::printf("pulse %.2f Hz (1200), tone at 0.5 %.2f Hz (%.2f), at 0.1 %.2f Hz (%.2f)\n", pulse_hz,
              tone_05_hz, mapping.PitchHz(0.5), tone_01_hz, mapping.PitchHz(0.1));
  EXPECT_NEAR(pulse_hz, 1200.0, 1.0);                  // one sample in 50 ms: 0.5 Hz of resolution
  EXPECT_NEAR(tone_05_hz, mapping.PitchHz(0.5), 0.3);  // measured 0.02 Hz
  EXPECT_NEAR(tone_01_hz, mapping.PitchHz(0.1), 0.3);
  // No sound after the pulses (confirmation, release).
  const auto after = static_cast<std::size_t>((full_from + 0.23) * 48000);
  EXPECT_EQ(*std::max_element(w.x.begin() + static_cast<long>(after), w.x.end()), 0.0f);
}

TEST(AudioTrackTest, EventsOutOfOrderOrInvalidAreRefusedWithAStatus) {
  AudioTrack track;
  EXPECT_EQ(track.Add({1.0, 440.0, 0.5}), AddStatus::kAdded);
  EXPECT_EQ(track.Add({0.5, 440.0, 0.5}), AddStatus::kOutOfOrder);
  EXPECT_EQ(track.Add({1.0, 880.0, 0.5}), AddStatus::kAdded);  // same time: the last one holds
  EXPECT_EQ(track.Add({2.0, 440.0, 1.5}), AddStatus::kInvalid);
  EXPECT_EQ(track.Add({2.0, 30000.0, 0.5}), AddStatus::kInvalid);
  EXPECT_EQ(track.Add({std::nan(""), 440.0, 0.5}), AddStatus::kInvalid);
  EXPECT_EQ(track.events().size(), 2u);
  EXPECT_STREQ(ToString(AddStatus::kOutOfOrder), "out of order");
  const std::vector<float> x = track.Render(2.0);
  EXPECT_EQ(*std::max_element(x.begin(), x.begin() + 48000), 0.0f);  // silent before the first
  EXPECT_NEAR(ZeroCrossingHz(x, 1.1, 1.9, 48000), 880.0, 2.0);
}

TEST(AudioTrackTest, BadDurationsAndSampleRatesAreRejected) {
  AudioTrack track;
  EXPECT_THAT([&] { (void)track.Render(0.0); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("audio track: duration_s must be in (0, 86400], got 0")));
  EXPECT_THAT([&] { WriteWavMono16(TempPath("x.wav"), {0.0f}, 4000); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::StrEq("WAV: sample rate must be in [8000, 192000] Hz, got 4000")));
}

TEST(AudioTrackTest, AnUnwritablePathIsARunErrorAndLeavesNoFile) {
  const std::string path = TempPath("no_such_dir/out.wav");
  EXPECT_THAT(
      [&] {
        WriteWavMono16(path, {0.0f, 0.5f}, 48000);
      },
      ::testing::ThrowsMessage<RunError>(::testing::HasSubstr("WAV: cannot write")));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(PartialWavPath("a/b.wav"), "a/b.partial.wav");
  EXPECT_EQ(PartialWavPath("a/b"), "a/b.partial");
}

TEST(AudioTrackTest, SamplesAreClippedAndRoundedTo16Bits) {
  const std::string path = TempPath("clip.wav");
  WriteWavMono16(path, {0.0f, 1.0f, -1.0f, 2.0f, -3.0f, 0.5f}, 44100);
  SF_INFO info{};
  SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
  ASSERT_NE(f, nullptr);
  short s[6] = {};
  EXPECT_EQ(sf_read_short(f, s, 6), 6);
  sf_close(f);
  EXPECT_EQ(info.samplerate, 44100);
  const short expected[6] = {0, 32767, -32767, 32767, -32767, 16384};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s[i], expected[i]) << i;
}

}  // namespace
}  // namespace clever::audio
