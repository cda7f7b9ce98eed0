#include "clever/perception/pcd_io.h"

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

void ExpectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.has_normals(), b.has_normals());
  EXPECT_EQ(a.frame(), b.frame());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // float32: half an ulp of 0.2 m is 7.5e-9 m.
    EXPECT_LE((a.points()[i] - b.points()[i]).lpNorm<Eigen::Infinity>(), 1e-8) << i;
    if (a.has_normals()) {
      EXPECT_LE((a.normals()[i] - b.normals()[i]).lpNorm<Eigen::Infinity>(), 1e-6) << i;
    }
  }
}

TEST(PcdIoTest, RoundTripsAsciiAndBinaryWithAndWithoutNormals) {
  Rng rng(1, "pcd_test");
  const PointCloud with_normals = SampleSurface(CupShape{}, 400, rng).Transformed(Transform{}, "P");
  const PointCloud without("O", with_normals.points());
  for (const PointCloud* cloud : {&with_normals, &without}) {
    for (auto enc : {PcdEncoding::kBinary, PcdEncoding::kAscii}) {
      const std::string path = TempPath("cup.pcd");
      WritePcd(path, *cloud, {enc});
      EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
      ExpectSameCloud(*cloud, ReadPcd(path));
    }
  }
}

TEST(PcdIoTest, ReadsAPclStyleFileWithExtraFieldsAndNoFrame) {
  // As PCL writes PointXYZRGB: rgb packed in a float, no comment with a frame.
  const std::string path = TempPath("pcl.pcd");
  WriteText(path,
            "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
            "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0.5 1 2 4.2108e+06\n3 4 5 0\n");
  const PointCloud c = ReadPcd(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.frame(), "W");
  EXPECT_EQ(c.points()[0], Eigen::Vector3d(0.5, 1, 2));
  EXPECT_FALSE(c.has_normals());
}

TEST(PcdIoTest, ReadsBinaryDoublesAndIntegerFieldsAtTheirOffsets) {
  const std::string path = TempPath("mixed.pcd");
  std::string text =
      "VERSION 0.7\nFIELDS label x y z\nSIZE 2 8 8 8\nTYPE U F F F\nCOUNT 1 1 1 1\nWIDTH 1\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA binary\n";
  const std::uint16_t label = 7;
  const double xyz[3] = {0.1, -0.2, 0.3};
  text.append(reinterpret_cast<const char*>(&label), 2);
  text.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  WriteText(path, text);
  EXPECT_EQ(ReadPcd(path).points()[0], Eigen::Vector3d(0.1, -0.2, 0.3));
}

TEST(PcdIoTest, BadFilesAreRejectedNamingTheFileAndWhatWasExpected) {
  const std::string path = TempPath("bad.pcd");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  auto expect_error = [&](const std::string& text, const std::string& message) {
    WriteText(path, text);
    EXPECT_THAT([&] { (void)ReadPcd(path); }, ThrowsMessage<InputError>(::testing::AllOf(
                                                  HasSubstr(path + ": PCD: "), HasSubstr(message))))
        << text;
  };
  expect_error("ply\n", "starts with 'ply' (expected VERSION)");
  expect_error("VERSION 0.5\n", "VERSION 0.5 (expected 0.7)");
  expect_error("VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\n", "lacks x, y or z");
  expect_error("VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nCOUNT 1 1 1\n",
               "3 FIELDS but 2 SIZE");
  expect_error("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nCOUNT 1 1 1\n", "TYPE F SIZE 3");
  expect_error(head + "WIDTH 2\nHEIGHT 1\nPOINTS 3\nDATA ascii\n", "is not POINTS 3");
  expect_error(head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_compressed\n",
               "binary_compressed is not supported");
  expect_error(head + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n", "ends at point 1");
  expect_error(head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2\n", "too few values");
  expect_error(head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n", "more values");
  expect_error(head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 nan 3\n", "not finite");
  expect_error(head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2x 3\n", "is not a number");
  expect_error(head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n12345678901", "bytes of binary");
  expect_error(head + "WIDTH 1000000\nHEIGHT 1\nPOINTS 1000000\nDATA binary\n",
               "more than the file");
  expect_error("VERSION 0.7\nFIELDS x y z normal_x\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n",
               "only some of normal_x");
  EXPECT_THROW((void)ReadPcd(TempPath("missing.pcd")), InputError);
}

// Found by fuzz_cloud (seed 1, a million inputs): WIDTH x HEIGHT overflowed a long long (undefined
// behaviour, caught by UBSan) before it was compared with POINTS.
TEST(PcdIoTest, AWidthTimesHeightBeyondTheIntegerRangeIsAnErrorNamingBoth) {
  const std::string path = TempPath("huge.pcd");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  for (const char* wh :
       {"WIDTH 2\nHEIGHT 9223372036854775807\n", "WIDTH 4294967296\nHEIGHT 4294967296\n"}) {
    WriteText(path, head + wh + "POINTS 2\nDATA ascii\n0 0 0\n1 2 3\n");
    EXPECT_THAT([&] { (void)ReadPcd(path); },
                ThrowsMessage<InputError>(HasSubstr("is not POINTS 2")))
        << wh;
  }
}

}  // namespace
}  // namespace clever::perception
