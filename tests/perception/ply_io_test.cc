#include "clever/perception/ply_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/synthetic_shapes.h"
#include "temp_path.h"

namespace clever::perception {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using test::TempPath;

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

PointCloud Cup() {
  Rng rng(3, "ply_test");
  return SampleSurface(CupShape{}, 500, rng).Transformed(Transform{}, "P");
}

void ExpectSameCloud(const PointCloud& a, const PointCloud& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.has_normals(), b.has_normals());
  EXPECT_EQ(a.frame(), b.frame());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LE((a.points()[i] - b.points()[i]).lpNorm<Eigen::Infinity>(), tol) << i;
    if (a.has_normals()) {
      EXPECT_LE((a.normals()[i] - b.normals()[i]).lpNorm<Eigen::Infinity>(), 1e-6) << i;
    }
  }
}

TEST(PlyIoTest, RoundTripsInEveryEncodingAndScalarType) {
  const PointCloud cloud = Cup();
  for (auto enc : {PlyEncoding::kBinaryLittleEndian, PlyEncoding::kAscii}) {
    for (auto scalar : {PlyScalar::kFloat32, PlyScalar::kFloat64}) {
      const std::string path = TempPath("cup.ply");
      WritePly(path, cloud, {enc, scalar});
      EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
      // float32: half an ulp of 0.1 m is 4e-9 m; float64 exact.
      ExpectSameCloud(cloud, ReadPly(path), scalar == PlyScalar::kFloat32 ? 1e-8 : 0.0);
    }
  }
}

TEST(PlyIoTest, ReadsAForeignFileWithExtraPropertiesAndFaces) {
  const std::string path = TempPath("foreign.ply");
  WriteText(path,
            "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 2\r\n"
            "property double x\r\nproperty double y\r\nproperty double z\r\n"
            "property uchar red\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
            "end_header\r\n0 0 0 255\r\n1 2 3 0\r\n3 0 1 1\r\n");
  const PointCloud c = ReadPly(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.frame(), "W");  // no frame comment: the default
  EXPECT_EQ(c.points()[1], Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(c.has_normals());
}

TEST(PlyIoTest, BadFilesAreRejectedNamingTheFileAndWhatWasExpected) {
  const std::string path = TempPath("bad.ply");
  auto expect_error = [&](const std::string& text, const std::string& message) {
    WriteText(path, text);
    EXPECT_THAT([&] { (void)ReadPly(path); }, ThrowsMessage<InputError>(::testing::AllOf(
                                                  HasSubstr(path + ": PLY: "), HasSubstr(message))))
        << text;
  };
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n";
  expect_error("PLY\n", "the first line is not 'ply'");
  expect_error("ply\nformat binary_big_endian 1.0\nend_header\n",
               "format 'binary_big_endian' (expected ascii or binary_little_endian)");
  expect_error(head + "end_header\n1\n2\n", "the vertex element lacks x, y or z");
  expect_error(head + "property float y\nproperty float z\nend_header\n0 0 0\n1 1\n",
               "the file ends before vertex 1 property z");
  expect_error(head + "property float y\nproperty float z\nend_header\n0 0 0\n1 1 x\n",
               "'x' is not a number (vertex 1 property z)");
  expect_error(head + "property float y\nproperty float z\nend_header\n0 0 0\n1 1 1\n2 2 2\n",
               "bytes after the last element (expected end)");
  expect_error(head + "property float y\nproperty float z\nend_header\n0 0 0\nnan 1 1\n",
               "vertex 1 is not finite");
  expect_error(head + "property float y\nproperty float z\nproperty float nx\nend_header\n",
               "only some of nx, ny, nz");
  expect_error(
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n123",
      "element vertex 1000000 is more than the file can hold");
  expect_error(head + "property float y\nproperty flaot z\nend_header\n",
               "expected 'property TYPE NAME'");
  expect_error("ply\nformat ascii 1.0\nelement vertex 0\n", "no end_header line");
}

// Found by fuzz_cloud: an element of no properties with a count of 5.5e12 looped for ever (over
// two minutes for a 401-byte file); a count beyond the file was checked for the vertices only.
TEST(PlyIoTest, AnElementWithoutPropertiesOrBeyondTheFileIsReadAtOnce) {
  const std::string path = TempPath("huge_count.ply");
  WriteText(path,
            "ply\nformat binary_little_endian 1.0\nelement junk 5555555555555\n"
            "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n" +
                std::string(12, '\0'));
  const PointCloud c = ReadPly(path);  // nothing to read for the junk, then one vertex
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c.points()[0].isZero(0.0));
  WriteText(path,
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "property float z\nelement face 5555555555555\nproperty uchar n\nend_header\n0 0 0\n");
  EXPECT_THAT([&] { (void)ReadPly(path); },
              ThrowsMessage<InputError>(
                  HasSubstr("element face 5555555555555 is more than the file can hold")));
}

TEST(PlyIoTest, RefusesDirectoriesMissingFilesAndFilesOverTheSizeLimit) {
  EXPECT_THAT([] { (void)ReadPly(std::filesystem::temp_directory_path().string()); },
              ThrowsMessage<InputError>(HasSubstr("not a regular file")));
  EXPECT_THAT([] { (void)ReadPly(TempPath("missing.ply")); },
              ThrowsMessage<InputError>(HasSubstr("missing.ply: no such file")));
  const std::string path = TempPath("big.ply");
  WritePly(path, Cup());
  PlyReadOptions small;
  small.max_bytes = 100;
  EXPECT_THAT([&] { (void)ReadPly(path, small); },
              ThrowsMessage<InputError>(HasSubstr("more than the limit of 100")));
}

}  // namespace
}  // namespace clever::perception
