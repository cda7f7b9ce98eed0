#include "clever/audio/wav_writer.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "clever/core/error.h"

namespace clever::audio {

std::string PartialWavPath(const std::string& path) {
  const std::string ext = ".wav";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size()) + ".partial.wav";
  return path + ".partial";
}

void WriteWavMono16(const std::string& path, const std::vector<float>& samples,
                    int sample_rate_hz) {
  if (!(sample_rate_hz >= 8000 && sample_rate_hz <= 192000)) {
    throw InputError("WAV: sample rate must be in [8000, 192000] Hz, got " +
                     std::to_string(sample_rate_hz));
  }
  std::vector<short> pcm(samples.size());
  std::transform(samples.begin(), samples.end(), pcm.begin(), [](float x) {
    const double clipped = std::isfinite(x) ? std::clamp(static_cast<double>(x), -1.0, 1.0) : 0.0;
    return static_cast<short>(std::lround(clipped * 32767.0));
  });

  const std::string partial = PartialWavPath(path);
  SF_INFO info{};
  info.samplerate = sample_rate_hz;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open(partial.c_str(), SFM_WRITE, &info);
  if (file == nullptr) {
    throw RunError("WAV: cannot write '" + partial + "': " + sf_strerror(nullptr));
  }
  const auto count = static_cast<sf_count_t>(pcm.size());
  const sf_count_t written = sf_write_short(file, pcm.data(), count);
  const std::string write_error = written == count ? "" : sf_strerror(file);
  const int close_status = sf_close(file);
  if (written != count || close_status != 0) {
    std::remove(partial.c_str());
    throw RunError("WAV: error writing '" + partial +
                   "': " + (write_error.empty() ? sf_error_number(close_status) : write_error));
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw RunError("WAV: cannot rename '" + partial + "' to '" + path + "'");
  }
}

}  // namespace clever::audio
