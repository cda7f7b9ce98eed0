#pragma once
/// Muxes a WAV as the audio track of an MP4: `ffmpeg -i VIDEO -i WAV -map 0:v:0 -map 1:a:0 -c:v
/// copy -c:a aac -b:a 128k -f mp4 OUT` (exec'd directly, no shell; the video stream is copied, not
/// re-encoded). The audio starts with the video's first frame (both at run time 0). ffmpeg's
/// messages go to OUT.ffmpeg.log, quoted in the exception when it fails, then removed.
#include <string>

namespace clever::render {

/// Writes `out_path` (which must differ from both inputs). Throws clever::RunError when ffmpeg
/// cannot be run or fails (its messages quoted); a partial `out_path` is removed.
void MuxAudioTrack(const std::string& video_path, const std::string& wav_path,
                   const std::string& out_path, const std::string& ffmpeg = "ffmpeg");

}  // namespace clever::render
