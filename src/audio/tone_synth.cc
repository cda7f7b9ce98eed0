#include "clever/audio/tone_synth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::audio {

void ToneSynth::Params::Validate() const {
  if (!(sample_rate_hz >= 8000 && sample_rate_hz <= 192000)) {
    throw InputError("tone synth: sample_rate_hz must be in [8000, 192000], got " +
                     std::to_string(sample_rate_hz));
  }
  if (!(fade_s >= 0.0005 && fade_s <= 0.05)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.4g", fade_s);
    throw InputError(std::string("tone synth: fade_s must be in [0.0005, 0.05], got ") + buf);
  }
}

ToneSynth::ToneSynth(const Params& params) : params_(params) {
  params_.Validate();
  amplitude_step_ = 1.0 / (params_.fade_s * params_.sample_rate_hz);
}

void ToneSynth::SetTarget(double tone_hz, double amplitude) {
  if (!std::isfinite(tone_hz) || !std::isfinite(amplitude)) {
    target_amplitude_ = 0.0;
    return;
  }
  target_amplitude_ = std::clamp(amplitude, 0.0, 1.0);
  if (target_amplitude_ == 0.0) return;  // fade out at the pitch that is sounding
  frequency_hz_ = std::clamp(tone_hz, 0.0, 0.45 * params_.sample_rate_hz);
}

void ToneSynth::Render(std::size_t n, std::vector<float>& out) {
  const double two_pi = 2.0 * kPi;
  const double dphi = two_pi * frequency_hz_ / params_.sample_rate_hz;
  out.reserve(out.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(static_cast<float>(amplitude_ * std::sin(phase_rad_)));
    phase_rad_ += dphi;
    if (phase_rad_ >= two_pi) phase_rad_ -= two_pi;
    if (amplitude_ < target_amplitude_) {
      amplitude_ = std::min(target_amplitude_, amplitude_ + amplitude_step_);
    } else if (amplitude_ > target_amplitude_) {
      amplitude_ = std::max(target_amplitude_, amplitude_ - amplitude_step_);
    }
  }
}

}  // namespace clever::audio
