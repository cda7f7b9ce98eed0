#pragma once
/// The run's sound: a stream of ToneEvents (per control tick or period, e.g. from ToneMapping),
/// rendered at the end by ToneSynth and written as a WAV (wav_writer.h).
///
/// Events take effect at the sample round(t_s sample_rate); they must come in non-decreasing time
/// (several at one time: the last one holds). Before the first event the track is silent.
#include <string>
#include <vector>

#include "clever/audio/tone_event.h"
#include "clever/audio/tone_synth.h"

namespace clever::audio {

enum class AddStatus {
  kAdded,
  kOutOfOrder,  ///< earlier than the previous event: ignored
  kInvalid  ///< non-finite, negative time, amplitude outside [0, 1] or tone outside [0, 0.45 fs)
};

const char* ToString(AddStatus status);  ///< "added", "out of order", "invalid"

class AudioTrack {
 public:
  /// Throws InputError on bad params.
  explicit AudioTrack(const ToneSynth::Params& params = {});

  /// Adds one event (per-tick code: a status, never an exception).
  [[nodiscard]] AddStatus Add(const ToneEvent& event);
  /// The samples of [0, duration_s): round(duration_s sample_rate) of them. Throws InputError for a
  /// duration that is not finite or outside (0, 86400] s.
  [[nodiscard]] std::vector<float> Render(double duration_s) const;
  /// Render() written by WriteWavMono16 (temporary name, renamed when complete).
  void WriteWav(const std::string& path, double duration_s) const;

  [[nodiscard]] const std::vector<ToneEvent>& events() const { return events_; }
  [[nodiscard]] int sample_rate_hz() const { return params_.sample_rate_hz; }

 private:
  ToneSynth::Params params_;
  std::vector<ToneEvent> events_;
};

}  // namespace clever::audio
