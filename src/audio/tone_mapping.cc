#include "clever/audio/tone_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "clever/core/error.h"

namespace clever::audio {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", x);
  return buf;
}

void CheckIn(double value, double lo, double hi, const char* name) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(std::string("tone mapping: ") + name + " must be in [" + Num(lo) + ", " +
                     Num(hi) + "], got " + Num(value));
  }
}

}  // namespace

void ToneMapping::Params::Validate() const {
  CheckIn(low_hz, 50.0, 5000.0, "low_hz");
  CheckIn(full_hz, 50.0, 8000.0, "full_hz");
  if (!(full_hz > low_hz)) {
    throw InputError("tone mapping: full_hz (" + Num(full_hz) + ") must be above low_hz (" +
                     Num(low_hz) + "): the pitch rises with the support");
  }
  CheckIn(full_fraction, 0.5, 1.0, "full_fraction");
  CheckIn(max_fraction, full_fraction, 2.0, "max_fraction (from full_fraction)");
  CheckIn(amplitude, 0.01, 1.0, "amplitude");
  CheckIn(pulse_s, 0.02, 0.2, "pulse_s");
  CheckIn(gap_s, 0.02, 0.2, "gap_s");
}

ToneMapping::ToneMapping(const Params& params) : params_(params) { params_.Validate(); }

double ToneMapping::PitchHz(double supported_fraction) const {
  const double s = std::isfinite(supported_fraction)
                       ? std::clamp(supported_fraction, 0.0, params_.max_fraction)
                       : 0.0;
  return params_.low_hz * std::pow(params_.full_hz / params_.low_hz, s / params_.full_fraction);
}

std::vector<ToneEvent> ToneMapping::Events(double t_s, ToneKind kind,
                                           double supported_fraction) const {
  const double a = params_.amplitude;
  switch (kind) {
    case ToneKind::kSilent:
      return {{t_s, 0.0, 0.0}};
    case ToneKind::kPitch:
      return {{t_s, PitchHz(supported_fraction), a}};
    case ToneKind::kFullSupportPulses: {
      const double f = params_.full_hz, on = params_.pulse_s, gap = params_.gap_s;
      return {{t_s, 0.0, 0.0},
              {t_s + gap, f, a},
              {t_s + gap + on, 0.0, 0.0},
              {t_s + 2 * gap + on, f, a},
              {t_s + 2 * (gap + on), 0.0, 0.0}};
    }
  }
  return {{t_s, 0.0, 0.0}};
}

}  // namespace clever::audio
