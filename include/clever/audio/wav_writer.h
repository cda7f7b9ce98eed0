#pragma once
/// WAV output through libsndfile: mono, 16-bit PCM.
#include <string>
#include <vector>

namespace clever::audio {

/// Writes `samples` (full scale [-1, 1]; clipped beyond, rounded to 16 bits) to `path` as a mono
/// 16-bit WAV at `sample_rate_hz`. Written under a temporary name (`x.partial.wav` for `x.wav`,
/// else `path.partial`) and renamed to `path` when complete; on failure the partial file is
/// removed. Throws InputError for a sample rate outside [8000, 192000], RunError when the file
/// cannot be written or renamed (libsndfile's message quoted).
void WriteWavMono16(const std::string& path, const std::vector<float>& samples, int sample_rate_hz);

/// The temporary name WriteWavMono16 writes to before renaming.
std::string PartialWavPath(const std::string& path);

}  // namespace clever::audio
