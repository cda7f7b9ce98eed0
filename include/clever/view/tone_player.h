#pragma once
/// The hand-over's tone through the sound card, while `clever view` runs: ALSA's "default" playback
/// device, fed in wall time by the phase-continuous synthesiser of the run's WAV (audio::ToneSynth)
/// with the tone of the simulated instant. Where there is no sound card, or the build has no ALSA
/// (Debian libasound2-dev), Open() says why and gives none: nothing else fails, and the run's
/// audio.wav is written as always.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "clever/audio/tone_synth.h"

namespace clever::view {

class TonePlayer {
 public:
  /// The player on ALSA device `device_name`, or nullptr with `why_not` set (no such device, no
  /// ALSA in the build).
  static std::unique_ptr<TonePlayer> Open(std::string* why_not,
                                          const std::string& device_name = "default");
  ~TonePlayer();
  TonePlayer(const TonePlayer&) = delete;
  TonePlayer& operator=(const TonePlayer&) = delete;

  /// Sounds `tone_hz` at `amplitude` (of full scale; 0: silence) from now on: renders the samples
  /// of the wall time since the last call (at most kMaxChunk_s) and queues them without blocking
  /// (what the device cannot take now is dropped).
  void Play(double tone_hz, double amplitude);
  /// Silence at once (pause, end).
  void Silence();
  /// Samples the device took so far.
  [[nodiscard]] long frames_written() const;

  static constexpr double kMaxChunk_s = 0.1;
  static constexpr int kSampleRate_hz = 48000;

 private:
  struct Device;
  explicit TonePlayer(std::unique_ptr<Device> device);
  std::unique_ptr<Device> device_;
  audio::ToneSynth synth_;
  std::chrono::steady_clock::time_point last_;
  std::vector<float> samples_;
};

}  // namespace clever::view
