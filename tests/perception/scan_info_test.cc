#include "clever/perception/scan_info.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <string>

#include "clever/core/error.h"
#include "temp_path.h"

namespace clever::perception {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using test::TempPath;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

ScanInfo Example() {
  ScanInfo info;
  info.cloud_file = "scan.ply";
  info.points = 12345;
  info.scene = "models/scenes/factory_hall.xml";
  info.seed = 7;
  info.written_utc = "2026-12-15T09:00:00Z";
  info.t_first_line_s = 0.527;
  info.t_last_line_s = 2.431;
  info.X_W_scanner_first.R = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  info.X_W_scanner_first.p = Eigen::Vector3d(-0.3, 0.0, 1.53);
  info.X_W_scanner_last.p = Eigen::Vector3d(-0.3, 0.0, 1.52);
  info.X_WP.p = Eigen::Vector3d(0.1, 0.2, 0.0);
  info.platform_pose_W = {0.1, 0.2, 0.0};
  info.scanner = {{"angular_resolution_deg", 0.25}, {"range_sigma_m", 0.005}};
  info.X_W_objects["cup_2"].p = Eigen::Vector3d(1.6, 0.0, 0.75);
  info.X_W_objects["cup_2"].R = Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return info;
}

TEST(ScanInfoTest, RoundTripsEveryField) {
  const std::string path = TempPath("scan.json");
  const ScanInfo a = Example();
  WriteScanInfo(path, a);
  const ScanInfo b = ReadScanInfo(path);
  EXPECT_EQ(b.cloud_file, a.cloud_file);
  EXPECT_EQ(b.frame, "W");
  EXPECT_EQ(b.points, a.points);
  EXPECT_EQ(b.scene, a.scene);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.written_utc, a.written_utc);
  EXPECT_EQ(b.t_first_line_s, a.t_first_line_s);
  EXPECT_EQ(b.t_last_line_s, a.t_last_line_s);
  // Through a quaternion printed to 17 digits: round-off (1e-15).
  EXPECT_LT((b.X_W_scanner_first.R - a.X_W_scanner_first.R).norm(), 1e-14);
  EXPECT_EQ(b.X_W_scanner_first.p, a.X_W_scanner_first.p);
  EXPECT_EQ(b.X_W_scanner_last.p, a.X_W_scanner_last.p);
  EXPECT_EQ(b.X_WP.p, a.X_WP.p);
  EXPECT_EQ(b.platform_pose_W.y_m, 0.2);
  EXPECT_EQ(b.scanner, a.scanner);
  ASSERT_EQ(b.X_W_objects.count("cup_2"), 1u);
  EXPECT_LT((b.X_W_objects.at("cup_2").R - a.X_W_objects.at("cup_2").R).norm(), 1e-14);
}

TEST(ScanInfoTest, UnknownMissingOrMistypedKeysAreErrorsNamingTheKey) {
  const std::string path = TempPath("scan.json");
  WriteScanInfo(path, Example());
  const std::string good = ReadText(path);
  auto expect_error = [&](const std::string& from, const std::string& to,
                          const std::string& message) {
    std::string text = good;
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(path) << text;
    EXPECT_THAT([&] { (void)ReadScanInfo(path); },
                ThrowsMessage<InputError>(HasSubstr(path + ": " + message)));
  };
  expect_error("\"seed\": 7", "\"seed\": -7", "seed: expected a non-negative integer");
  expect_error("\"seed\": 7", "\"sed\": 7", "sed: unknown key");
  expect_error("\"frame\": \"W\",", "", "frame: missing");
  expect_error("\"format\": \"clever-scan-1\"", "\"format\": \"other\"",
               "format: 'other' (expected clever-scan-1)");
  expect_error("\"x_m\": 0.1", "\"x_m\": \"0.1\"", "platform_pose_W.x_m: expected a number");
  // The first transform written (keys in order) is X_WP, the identity.
  expect_error("\"quat_wxyz\": [\n      1.0", "\"quat_wxyz\": [\n      2.0",
               "X_WP.quat_wxyz: norm");
  std::ofstream(path) << "{";
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": not JSON")));
}

TEST(ScanInfoTest, TheLinesTimesAndCountsRoundTripAndASidecarWithoutThemStillReads) {
  const std::string path = TempPath("scan.json");
  ScanInfo a = Example();
  a.line_t_s = {0.527, 1.2, 2.431};
  a.line_points = {5000, 7000, 345};  // 12345 in all, as `points`
  WriteScanInfo(path, a);
  const ScanInfo b = ReadScanInfo(path);
  EXPECT_EQ(b.line_t_s, a.line_t_s);
  EXPECT_EQ(b.line_points, a.line_points);
  WriteScanInfo(path, Example());  // as `clever scan` and earlier runs write it
  EXPECT_THAT(ReadText(path), ::testing::Not(HasSubstr("line_t_s")));
  EXPECT_TRUE(ReadScanInfo(path).line_t_s.empty());
}

TEST(ScanInfoTest, LineCountsThatDoNotAddUpOrLineTimesAloneAreErrors) {
  const std::string path = TempPath("scan.json");
  ScanInfo a = Example();
  a.line_t_s = {0.527, 2.431};
  a.line_points = {5000, 7000};
  WriteScanInfo(path, a);
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr("line_points: the counts sum to 12000")));
  a.line_points = {12345};
  WriteScanInfo(path, a);
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr("line_points: expected an array of counts")));
}

// Found by fuzz_scan_info: a number beyond a double's range (1e400) made nlohmann::json throw its
// out_of_range error, not a parse_error, which escaped the reader as a library error. Every error
// of the parser's is now bad input naming the file.
TEST(ScanInfoTest, ANumberBeyondADoublesRangeIsAnErrorNamingTheFile) {
  const std::string path = TempPath("scan.json");
  WriteScanInfo(path, Example());
  std::string text = ReadText(path);
  const std::string from = "\"t_last_line_s\": 2.431";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"t_last_line_s\": 1e400");
  std::ofstream(path) << text;
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": not JSON: ")));
  std::ofstream(path, std::ios::trunc) << "[-1e999]";
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": not JSON: ")));
}

// Counts that sum past 2^64 wrapped around to `points` and read (2^64 - 1 and 12346 "summed" to
// 12345): the counts are summed without wrapping, and one that passes `points` is refused at its
// key.
TEST(ScanInfoTest, LineCountsWhoseSumWrapsAroundAreAnErrorNamingTheCount) {
  const std::string path = TempPath("scan.json");
  ScanInfo a = Example();
  a.line_t_s = {0.527, 2.431};
  a.line_points = {18446744073709551615u, 12346};
  WriteScanInfo(path, a);
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr(
                  "line_points[0]: the counts up to here sum to more than points (12345)")));
  a.line_points = {12345, 18446744073709551615u};
  WriteScanInfo(path, a);
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr("line_points[1]: the counts up to here")));
}

// A value nested 100,000 deep (a 200 kB file) crashed the reader: the message that names the
// mistyped key shows the value with json::dump, which recursed until the stack overflowed. Values
// nested deeper than a sidecar ever is are refused while parsing.
TEST(ScanInfoTest, AValueNestedTooDeepIsAnErrorNamingTheFile) {
  const std::string path = TempPath("scan.json");
  WriteScanInfo(path, Example());
  std::string text = ReadText(path);
  const std::string from = "\"seed\": 7";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               "\"seed\": " + std::string(100000, '[') + std::string(100000, ']'));
  std::ofstream(path, std::ios::trunc) << text;
  EXPECT_THAT([&] { (void)ReadScanInfo(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": nested deeper than 16 levels")));
  WriteScanInfo(path, Example());  // its own 4 levels read
  EXPECT_EQ(ReadScanInfo(path).X_W_objects.size(), 1u);
}

}  // namespace
}  // namespace clever::perception
