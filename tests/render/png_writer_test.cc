#include "clever/render/png_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "command.h"

namespace clever::render {
namespace {

namespace fs = std::filesystem;
using testing::RunCommand;
using testing::TempDir;

TEST(PngWriter, AStillDecodesBackToTheSamePixels) {
  TempDir dir("clever_png");
  const int w = 300,
            h = 250;  // 301 * 3 * 250 bytes of scanlines: more than one 64 KiB stored block
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w * h * 3));
  for (std::size_t k = 0; k < rgb.size(); ++k) rgb[k] = static_cast<std::uint8_t>((k * 7) % 251);
  PngWriter writer(dir.File("stills"), w, h);
  const std::string path = writer.Write(rgb);
  EXPECT_EQ(fs::path(path).filename(), "frame_00000.png");
  EXPECT_EQ(writer.frames_written(), 1);
  EXPECT_FALSE(fs::exists(path + ".partial"));

  // ffmpeg checks the CRCs and decodes the zlib stream; the raw RGB must match byte for byte.
  const std::string raw = dir.File("back.rgb");
  RunCommand("ffmpeg -v error -err_detect crccheck -i '" + path + "' -f rawvideo -pix_fmt rgb24 '" +
             raw + "'");
  std::ifstream in(raw, std::ios::binary);
  const std::vector<std::uint8_t> back((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  EXPECT_EQ(back, rgb);
}

TEST(PngWriter, StillsAreNumberedInOrder) {
  TempDir dir("clever_png_order");
  PngWriter writer(dir.path().string(), 4, 2);
  const std::vector<std::uint8_t> rgb(4 * 2 * 3, 128);
  writer.Write(rgb);
  EXPECT_EQ(fs::path(writer.Write(rgb)).filename(), "frame_00001.png");
}

TEST(PngWriter, AnImageOfTheWrongSizeIsRefused) {
  TempDir dir("clever_png_wrong");
  PngWriter writer(dir.path().string(), 4, 2);
  EXPECT_THROW(writer.Write(std::vector<std::uint8_t>(5)), InputError);
}

}  // namespace
}  // namespace clever::render
