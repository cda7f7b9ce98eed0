#pragma once
/// One change of the run's tone: from `t_s` on (run time, s) play `tone_hz` at `amplitude` (of full
/// scale, [0, 1]) until the next event. Silence is amplitude 0 (tone_hz 0 by convention: the
/// synthesiser fades out at the frequency it was playing).
namespace clever::audio {

struct ToneEvent {
  double t_s = 0.0;
  double tone_hz = 0.0;
  double amplitude = 0.0;
};

}  // namespace clever::audio
