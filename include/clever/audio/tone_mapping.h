#pragma once
/// The hand-over's acoustic feedback (paper section 6: "a tone is produced which height increases
/// until a certain level at which two short tone pulses are generated, indicating that the user is
/// now supporting the full weight of the object").
///
/// Pitch: exponential in the supported fraction s, from low_hz at s = 0 to full_hz at s =
/// full_fraction,
///     tone_hz(s) = low_hz (full_hz / low_hz)^(clamp(s, 0, max_fraction) / full_fraction),
/// because pitch is heard logarithmically: equal steps of support are equal musical intervals. The
/// defaults, 300 -> 1200 Hz, span two octaves in the range where hearing is most sensitive and a
/// factory's low-frequency noise does not mask it; 0.1 of support is a step of about 2.5 semitones,
/// easy to hear. Above full support the same law goes on up to max_fraction (1.25: 1859 Hz), so a
/// worker who pushes the object up hears a tone above the pulses' pitch and lifts less.
///
/// Full support: two pulses of pulse_s at full_hz, each after a silence of gap_s (60 ms and 50 ms:
/// 220 ms in all, within one 250 ms control period; the first silence sets the pulses apart from
/// the rising tone before them, and 60 ms beeps are heard as "beep-beep", not as a tone), then
/// silence while the robot confirms.
#include <vector>

#include "clever/audio/tone_event.h"

namespace clever::audio {

/// What to play this period (the hand-over skill's HandoverTone).
enum class ToneKind { kSilent, kPitch, kFullSupportPulses };

class ToneMapping {
 public:
  struct Params {
    double low_hz = 300.0;
    double full_hz = 1200.0;
    double full_fraction = 0.95;  ///< the hand-over's full_on_fraction
    double max_fraction = 1.25;
    double amplitude = 0.5;  ///< -6 dB of full scale: room for the fades, no clipping
    double pulse_s = 0.06;
    double gap_s = 0.05;
    void Validate() const;  ///< Throws InputError naming the field and the bound.
  };

  /// Throws InputError on bad params.
  explicit ToneMapping(const Params& params);

  [[nodiscard]] double PitchHz(double supported_fraction) const;
  /// The events of a period beginning at t_s: one for silence or pitch, five for the pulses (off,
  /// on, off, on, off). Pulses fit in a period when PulsePatternDuration_s() <= the period.
  [[nodiscard]] std::vector<ToneEvent> Events(double t_s, ToneKind kind,
                                              double supported_fraction) const;
  [[nodiscard]] double PulsePatternDuration_s() const {
    return 2.0 * (params_.pulse_s + params_.gap_s);
  }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace clever::audio
