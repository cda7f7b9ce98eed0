#include "clever/render/png_writer.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "clever/core/error.h"

namespace clever::render {
namespace {

/// CRC-32 (ISO 3309, polynomial 0xEDB88320 reflected), as the PNG specification defines it.
constexpr std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

class Crc32 {
 public:
  void Update(const std::uint8_t* p, std::size_t n) {
    static constexpr std::array<std::uint32_t, 256> kTable = MakeCrcTable();
    for (std::size_t i = 0; i < n; ++i) crc_ = kTable[(crc_ ^ p[i]) & 0xFFu] ^ (crc_ >> 8);
  }
  [[nodiscard]] std::uint32_t Value() const { return crc_ ^ 0xFFFFFFFFu; }

 private:
  std::uint32_t crc_ = 0xFFFFFFFFu;
};

/// Adler-32 checksum that ends a zlib stream.
class Adler32 {
 public:
  void Update(const std::uint8_t* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      a_ = (a_ + p[i]) % 65521u;
      b_ = (b_ + a_) % 65521u;
    }
  }
  [[nodiscard]] std::uint32_t Value() const { return (b_ << 16) | a_; }

 private:
  std::uint32_t a_ = 1, b_ = 0;
};

void PutU32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  out->push_back(static_cast<std::uint8_t>(v >> 24));
  out->push_back(static_cast<std::uint8_t>(v >> 16));
  out->push_back(static_cast<std::uint8_t>(v >> 8));
  out->push_back(static_cast<std::uint8_t>(v));
}

void PutChunk(std::vector<std::uint8_t>* out, const char type[4],
              const std::vector<std::uint8_t>& data) {
  PutU32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data.begin(), data.end());
  Crc32 crc;
  crc.Update(out->data() + start, out->size() - start);
  PutU32(out, crc.Value());
}

std::vector<std::uint8_t> EncodePng(int width, int height, const std::vector<std::uint8_t>& rgb) {
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> raw;  // each scanline: filter type 0 (none), then the row
  raw.reserve((row + 1) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);
    const auto begin = rgb.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(y));
    raw.insert(raw.end(), begin, begin + static_cast<std::ptrdiff_t>(row));
  }

  std::vector<std::uint8_t> z = {0x78, 0x01};  // zlib header: deflate, 32 K window, no dictionary
  constexpr std::size_t kMaxBlock = 65535;
  for (std::size_t pos = 0; pos < raw.size() || pos == 0; pos += kMaxBlock) {
    const std::size_t len = std::min(kMaxBlock, raw.size() - pos);
    const bool last = pos + len >= raw.size();
    z.push_back(last ? 1 : 0);  // BFINAL, BTYPE 00 (stored)
    z.push_back(static_cast<std::uint8_t>(len & 0xFFu));
    z.push_back(static_cast<std::uint8_t>(len >> 8));
    z.push_back(static_cast<std::uint8_t>(~len & 0xFFu));
    z.push_back(static_cast<std::uint8_t>((~len >> 8) & 0xFFu));
    z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
             raw.begin() + static_cast<std::ptrdiff_t>(pos + len));
    if (last) break;
  }
  Adler32 adler;
  adler.Update(raw.data(), raw.size());
  PutU32(&z, adler.Value());

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr;
  PutU32(&ihdr, static_cast<std::uint32_t>(width));
  PutU32(&ihdr, static_cast<std::uint32_t>(height));
  ihdr.insert(ihdr.end(),
              {8, 2, 0, 0, 0});  // 8 bits, colour type 2 (RGB), deflate, no filter, no interlace
  PutChunk(&png, "IHDR", ihdr);
  PutChunk(&png, "IDAT", z);
  PutChunk(&png, "IEND", {});
  return png;
}

}  // namespace

PngWriter::PngWriter(std::string directory, int width, int height, std::string prefix)
    : directory_(std::move(directory)), width_(width), height_(height), prefix_(std::move(prefix)) {
  if (width <= 0 || height <= 0) {
    throw InputError("PngWriter: size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is not positive");
  }
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw InputError("PngWriter: cannot create the directory '" + directory_ +
                     "': " + ec.message());
  }
}

std::string PngWriter::Write(const std::vector<std::uint8_t>& rgb_top_down) {
  char name[32];
  std::snprintf(name, sizeof(name), "%05d.png", count_);
  std::string path = (std::filesystem::path(directory_) / (prefix_ + name)).string();
  WriteFile(path, width_, height_, rgb_top_down);
  ++count_;
  return path;
}

void PngWriter::WriteFile(const std::string& path, int width, int height,
                          const std::vector<std::uint8_t>& rgb_top_down) {
  const std::size_t expected =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  if (width <= 0 || height <= 0 || rgb_top_down.size() != expected) {
    throw InputError("PngWriter: " + std::to_string(rgb_top_down.size()) + " bytes do not make a " +
                     std::to_string(width) + "x" + std::to_string(height) + " RGB image");
  }
  const std::vector<std::uint8_t> png = EncodePng(width, height, rgb_top_down);
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    if (!out) {
      std::remove(partial.c_str());
      throw RunError("PngWriter: cannot write '" + partial + "'");
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(partial.c_str());
    throw RunError("PngWriter: cannot rename '" + partial + "' to '" + path +
                   "': " + std::strerror(e));
  }
}

}  // namespace clever::render
