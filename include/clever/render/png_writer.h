#pragma once
/// Writes RGB frames as numbered PNG stills (`DIR/frame_00000.png`, ...), without any library.
#include <cstdint>
#include <string>
#include <vector>

namespace clever::render {

/// PNG files are written by our own minimal encoder: 8-bit RGB, no filtering, deflate "stored"
/// blocks (uncompressed: about width*height*3 bytes a file, 0.9 MB at 640x480), so no zlib, Pillow
/// or process is needed. Each file is written to NAME.partial and renamed, so a PNG that exists is
/// complete. When a still is due is the caller's business (count ticks; see `--every`).
class PngWriter {
 public:
  /// Creates `directory` (and parents) when missing. Throws clever::InputError when it cannot.
  PngWriter(std::string directory, int width, int height, std::string prefix = "frame_");

  /// Writes the next numbered still and returns its path. Throws clever::InputError for a wrong
  /// size, clever::RunError when the file cannot be written.
  std::string Write(const std::vector<std::uint8_t>& rgb_top_down);

  /// Writes one PNG (atomically, as above).
  static void WriteFile(const std::string& path, int width, int height,
                        const std::vector<std::uint8_t>& rgb_top_down);

  [[nodiscard]] int frames_written() const { return count_; }

 private:
  std::string directory_;
  int width_;
  int height_;
  std::string prefix_;
  int count_ = 0;
};

}  // namespace clever::render
