#include "clever/audio/audio_track.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "clever/audio/wav_writer.h"
#include "clever/core/error.h"

namespace clever::audio {

const char* ToString(AddStatus status) {
  switch (status) {
    case AddStatus::kAdded:
      return "added";
    case AddStatus::kOutOfOrder:
      return "out of order";
    case AddStatus::kInvalid:
      return "invalid";
  }
  return "?";
}

AudioTrack::AudioTrack(const ToneSynth::Params& params) : params_(params) { params_.Validate(); }

AddStatus AudioTrack::Add(const ToneEvent& e) {
  const double nyquist_margin_hz = 0.45 * params_.sample_rate_hz;
  if (!std::isfinite(e.t_s) || !std::isfinite(e.tone_hz) || !std::isfinite(e.amplitude) ||
      e.t_s < 0.0 || e.amplitude < 0.0 || e.amplitude > 1.0 || e.tone_hz < 0.0 ||
      e.tone_hz >= nyquist_margin_hz) {
    return AddStatus::kInvalid;
  }
  if (!events_.empty() && e.t_s < events_.back().t_s) return AddStatus::kOutOfOrder;
  events_.push_back(e);
  return AddStatus::kAdded;
}

std::vector<float> AudioTrack::Render(double duration_s) const {
  if (!(std::isfinite(duration_s) && duration_s > 0.0 && duration_s <= 86400.0)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.4g", duration_s);
    throw InputError(std::string("audio track: duration_s must be in (0, 86400], got ") + buf);
  }
  const double fs = params_.sample_rate_hz;
  const auto total = static_cast<std::size_t>(std::llround(duration_s * fs));
  std::vector<float> out;
  out.reserve(total);
  ToneSynth synth(params_);
  for (const ToneEvent& e : events_) {
    const auto at = std::min(total, static_cast<std::size_t>(std::llround(e.t_s * fs)));
    if (at > out.size()) synth.Render(at - out.size(), out);
    synth.SetTarget(e.tone_hz, e.amplitude);
  }
  if (total > out.size()) synth.Render(total - out.size(), out);
  return out;
}

void AudioTrack::WriteWav(const std::string& path, double duration_s) const {
  WriteWavMono16(path, Render(duration_s), params_.sample_rate_hz);
}

}  // namespace clever::audio
