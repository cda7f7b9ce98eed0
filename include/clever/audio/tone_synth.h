#pragma once
/// A phase-continuous sine synthesiser with linear amplitude fades, so that neither a change of
/// pitch nor a start or stop clicks.
///
/// Per sample n: x[n] = a[n] sin(phi[n]), phi[n+1] = phi[n] + 2 pi f / sample_rate (wrapped to
/// [0, 2 pi)); a change of f changes the slope of phi, never its value. The amplitude a moves
/// towards its target by at most 1 / (fade_s sample_rate) per sample (full scale in fade_s). A
/// target of amplitude 0 keeps the frequency that is sounding, so a fade-out ends at the pitch it
/// began; a new frequency set while silent takes effect at once. fade_s = 5 ms: longer than a
/// period of the lowest tone (3.3 ms at 300 Hz), so a fade spreads no broadband click, and short
/// against the 70 ms pulses.
#include <cstddef>
#include <vector>

namespace clever::audio {

class ToneSynth {
 public:
  struct Params {
    int sample_rate_hz = 48000;  ///< what video audio tracks use; 44100 works as well
    double fade_s = 0.005;
    void Validate() const;  ///< Throws InputError naming the field and the bound.
  };

  /// Throws InputError on bad params.
  explicit ToneSynth(const Params& params);

  /// Tone from the next sample on. tone_hz is clamped to [0, 0.45 sample_rate], amplitude to
  /// [0, 1]; non-finite values are taken as silence. Never throws.
  void SetTarget(double tone_hz, double amplitude);
  /// Appends `n` samples to `out`.
  void Render(std::size_t n, std::vector<float>& out);

  [[nodiscard]] double frequency_hz() const { return frequency_hz_; }
  [[nodiscard]] double amplitude() const { return amplitude_; }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  double amplitude_step_ = 0.0;  ///< per sample
  double phase_rad_ = 0.0;
  double frequency_hz_ = 0.0;
  double amplitude_ = 0.0;
  double target_amplitude_ = 0.0;
};

}  // namespace clever::audio
