#include "clever/view/tone_player.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>

#ifdef CLEVER_VIEW_ALSA
#include <alsa/asoundlib.h>
#endif

namespace clever::view {

namespace {
audio::ToneSynth::Params SynthParams() {
  audio::ToneSynth::Params p;
  p.sample_rate_hz = TonePlayer::kSampleRate_hz;
  return p;
}
}  // namespace

#ifdef CLEVER_VIEW_ALSA
namespace {
/// ALSA prints its configuration errors (no card 0, ...) on stderr itself; the reason Open() gives
/// is the one message.
void QuietAlsa(const char* /*file*/, int /*line*/, const char* /*function*/, int /*err*/,
               const char* /*fmt*/, ...) {}
}  // namespace

struct TonePlayer::Device {
  snd_pcm_t* pcm = nullptr;
  ~Device() {
    if (pcm != nullptr) {
      snd_pcm_drop(pcm);
      snd_pcm_close(pcm);
    }
  }
  Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  void Write(const std::vector<float>& samples) {
    std::vector<std::int16_t> pcm16(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
      pcm16[i] =
          static_cast<std::int16_t>(std::lround(32767.0 * std::clamp(samples[i], -1.0f, 1.0f)));
    snd_pcm_sframes_t n = snd_pcm_writei(pcm, pcm16.data(), pcm16.size());
    if (n == -EPIPE) {  // an underrun (a pause): start the stream again
      snd_pcm_prepare(pcm);
      n = snd_pcm_writei(pcm, pcm16.data(), pcm16.size());
    }
    if (n >= 0) written += n;  // -EAGAIN (the device's buffer is full): these are dropped
  }
  long written = 0;
};

std::unique_ptr<TonePlayer> TonePlayer::Open(std::string* why_not, const std::string& device_name) {
  snd_lib_error_set_handler(QuietAlsa);
  auto device = std::make_unique<Device>();
  int err =
      snd_pcm_open(&device->pcm, device_name.c_str(), SND_PCM_STREAM_PLAYBACK, SND_PCM_NONBLOCK);
  if (err < 0) {
    device->pcm = nullptr;
    *why_not = "no sound card (ALSA '" + device_name + "': " + snd_strerror(err) + ")";
    return nullptr;
  }
  err = snd_pcm_set_params(device->pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1,
                           kSampleRate_hz, 1, 100000);  // mono, 48 kHz, 100 ms latency
  if (err < 0) {
    *why_not = std::string("the sound card refused 48 kHz mono (ALSA: ") + snd_strerror(err) + ")";
    return nullptr;
  }
  // 50 ms of silence first, so that the stream runs that far ahead of the wall-clock chunks.
  device->Write(std::vector<float>(static_cast<std::size_t>(kSampleRate_hz / 20), 0.0f));
  return std::unique_ptr<TonePlayer>(new TonePlayer(std::move(device)));
}
#else
struct TonePlayer::Device {
  void Write(const std::vector<float>&) {}
  long written = 0;
};

std::unique_ptr<TonePlayer> TonePlayer::Open(std::string* why_not,
                                             const std::string& /*device_name*/) {
  *why_not = "this clever was built without ALSA (Debian libasound2-dev)";
  return nullptr;
}
#endif

TonePlayer::TonePlayer(std::unique_ptr<Device> device)
    : device_(std::move(device)), synth_(SynthParams()), last_(std::chrono::steady_clock::now()) {}

TonePlayer::~TonePlayer() = default;

void TonePlayer::Play(double tone_hz, double amplitude) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s =
      std::min(std::chrono::duration<double>(now - last_).count(), kMaxChunk_s);
  last_ = now;
  synth_.SetTarget(tone_hz, amplitude);
  const auto n = static_cast<std::size_t>(std::lround(elapsed_s * kSampleRate_hz));
  if (n == 0) return;
  samples_.clear();
  synth_.Render(n, samples_);
  device_->Write(samples_);
}

void TonePlayer::Silence() { Play(0.0, 0.0); }

long TonePlayer::frames_written() const { return device_->written; }

}  // namespace clever::view
