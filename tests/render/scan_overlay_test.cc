// The scan overlay of a run directory: each point shown from the time its line was taken (or from
// the scan's end when the sidecar does not say), at most max_scan_points of a scan kept in the
// cloud's order, and the model placed at localisation.yaml's pose from the end of the scan.
#include "clever/render/scan_overlay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/perception/ply_io.h"
#include "clever/perception/scan_info.h"

namespace clever::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class ScanOverlayRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("clever_scan_overlay_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Six points in three lines of 2, 3 and 1 points, taken at 1, 2 and 3 s.
  void WriteScan(bool with_line_times) const {
    std::vector<Eigen::Vector3d> p(6);
    for (int i = 0; i < 6; ++i) p[static_cast<std::size_t>(i)] = {0.1 * i, 0.0, 0.75};
    perception::WritePly((dir_ / "scan.ply").string(), perception::PointCloud("W", p));
    perception::ScanInfo info;
    info.cloud_file = "scan.ply";
    info.points = 6;
    info.t_first_line_s = 1.0;
    info.t_last_line_s = 3.0;
    if (with_line_times) {
      info.line_t_s = {1.0, 2.0, 3.0};
      info.line_points = {2, 3, 1};
    }
    perception::WriteScanInfo((dir_ / "scan.json").string(), info);
  }
  [[nodiscard]] ScanOverlaySources Sources(std::size_t max_points = 100) const {
    ScanOverlaySources s;
    s.run_dir = dir_.string();
    s.max_scan_points = max_points;
    return s;
  }
  static std::size_t Shown(const ScanOverlay& o, double t_s) {
    Overlay overlay;
    o.AddTo(t_s, true, 3.0f, &overlay);
    std::size_t n = 0;
    for (const PointSet& s : overlay.point_sets) n += s.count;
    return n;
  }
  fs::path dir_;
};

TEST_F(ScanOverlayRun, PointsAppearLineByLineAsTheyWereMeasured) {
  WriteScan(true);
  const ScanOverlay o(Sources());
  EXPECT_TRUE(o.has_line_times());
  EXPECT_EQ(o.scan_points_read(), 6u);
  EXPECT_EQ(Shown(o, 0.5), 0u);
  EXPECT_EQ(Shown(o, 1.0), 2u);
  EXPECT_EQ(Shown(o, 2.5), 5u);
  EXPECT_EQ(Shown(o, 3.0), 6u);
  Overlay overlay;
  o.AddTo(3.0, true, 3.0f, &overlay);
  ASSERT_EQ(overlay.legend.size(), 1u);
  EXPECT_EQ(overlay.legend[0].label, "laser scan points");
  EXPECT_EQ(overlay.point_sets[0].rgba, ScanOverlay::kScanColour);
  EXPECT_FALSE(overlay.point_sets[0].on_top);
}

TEST_F(ScanOverlayRun, AtMostMaxPointsAreKeptEveryKthInTheCloudsOrder) {
  WriteScan(true);
  const ScanOverlay o(Sources(3));
  // Six points, three kept: the 1st, 3rd and 5th (lines 1, 2, 2).
  EXPECT_EQ(o.scan_points_kept(), 3u);
  EXPECT_EQ(Shown(o, 1.0), 1u);
  EXPECT_EQ(Shown(o, 2.0), 3u);
}

TEST_F(ScanOverlayRun, WithoutLineTimesEveryPointAppearsAtTheScansEnd) {
  WriteScan(false);
  const ScanOverlay o(Sources());
  EXPECT_FALSE(o.has_line_times());
  EXPECT_EQ(Shown(o, 2.9), 0u);
  EXPECT_EQ(Shown(o, 3.0), 6u);
}

TEST_F(ScanOverlayRun, TheModelIsPlacedAtTheLocalisedPoseFromTheScansEndOverTheScene) {
  WriteScan(true);
  perception::WritePly((dir_ / "model.ply").string(),
                       perception::PointCloud("O", {Eigen::Vector3d(0.0, 0.0, 0.1)}));
  std::ofstream(dir_ / "localisation.yaml")
      << "recognised: true\np_WO_m: [1, 2, 0.75]\nquat_WO_wxyz: [0.7071067811865476, 0, 0, "
         "0.7071067811865476]\n";
  ScanOverlaySources s = Sources();
  s.scan = false;
  s.model_cloud = (dir_ / "model.ply").string();
  const ScanOverlay o(s);
  EXPECT_TRUE(o.has_model());
  EXPECT_DOUBLE_EQ(o.model_from_s(), 3.0);
  Overlay before;
  o.AddTo(2.9, true, 3.0f, &before);
  EXPECT_TRUE(before.point_sets.empty());
  Overlay after;
  o.AddTo(3.0, true, 3.0f, &after);
  ASSERT_EQ(after.point_sets.size(), 1u);
  const PointSet& m = after.point_sets[0];
  EXPECT_TRUE(m.on_top);
  EXPECT_EQ(m.rgba, ScanOverlay::kModelColour);
  ASSERT_EQ(m.count, 1u);
  EXPECT_NEAR(((*m.points_W)[0] - Eigen::Vector3f(1.0f, 2.0f, 0.85f)).norm(), 0.0f, 1e-6f);
  ASSERT_EQ(after.legend.size(), 1u);
  EXPECT_EQ(after.legend[0].label, "model at the ICP pose");
}

TEST_F(ScanOverlayRun, ARunWithoutAScanOrALocalisationIsAnErrorNamingTheFile) {
  EXPECT_THAT(
      [&] { ScanOverlay o(Sources()); },
      ThrowsMessage<InputError>(HasSubstr("scan.json: missing: the run took no head scan")));
  WriteScan(true);
  ScanOverlaySources s = Sources();
  s.model_cloud = (dir_ / "model.ply").string();
  EXPECT_THAT([&] { ScanOverlay o(s); },
              ThrowsMessage<InputError>(HasSubstr("localisation.yaml: missing")));
}

// localisation.yaml is read as every input is: a directory, a pose of the wrong kind, numbers that
// are not finite, a quaternion of no length or a recognised flag that is not true/false are refused
// naming the file and the key (not drawn as garbage, not a raw library error).
TEST_F(ScanOverlayRun, ABadLocalisationIsAnErrorNamingTheFileAndTheKey) {
  WriteScan(true);
  perception::WritePly((dir_ / "model.ply").string(),
                       perception::PointCloud("O", {Eigen::Vector3d(0.0, 0.0, 0.1)}));
  ScanOverlaySources s = Sources();
  s.scan = false;
  s.model_cloud = (dir_ / "model.ply").string();
  const auto refused = [&](const std::string& text, const std::string& says) {
    fs::remove_all(dir_ / "localisation.yaml");
    std::ofstream(dir_ / "localisation.yaml") << text;
    EXPECT_THAT([&] { ScanOverlay o(s); }, ThrowsMessage<InputError>(HasSubstr(says))) << text;
  };
  const std::string q = "quat_WO_wxyz: [1, 0, 0, 0]\n";
  refused("recognised: true\np_WO_m: [1, 2]\n" + q, "p_WO_m");
  refused("recognised: true\np_WO_m: {x: 1}\n" + q, "p_WO_m");
  refused("recognised: true\np_WO_m: [1, .nan, 0]\n" + q, "finite numbers");
  refused("recognised: true\np_WO_m: [1, 2, 3]\nquat_WO_wxyz: [0, 0, 0, 0]\n", "no length");
  refused("recognised: maybe\np_WO_m: [1, 2, 3]\n" + q, "recognised");
  refused("[1, 2, 3]\n", "p_WO_m");
  refused(", x\n", "localisation.yaml");  // the line that stalls yaml-cpp 0.7
  fs::remove_all(dir_ / "localisation.yaml");
  fs::create_directories(dir_ / "localisation.yaml");
  EXPECT_THAT([&] { ScanOverlay o(s); },
              ThrowsMessage<InputError>(HasSubstr("not a regular file")));
}

}  // namespace
}  // namespace clever::render
