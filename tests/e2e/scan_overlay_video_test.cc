// The scan overlay through the CLI (docs/teaching.md): a run with `--video --overlay scan` writes
// every other output byte for byte as the run without it (the video is rendered afterwards from
// the run's state.bin: the overlay cannot touch the physics), `clever render --overlay scan` draws
// a run's scans, and overlays a run cannot have are bad input. The pixels are checked in
// tests/render/point_drawing_test.cc.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;
using ::clever::test::ReadFile;
using ::clever::test::RunClever;

std::string Source(const std::string& rel) {
  return std::string(::clever::test::kSourceDir) + "/" + rel;
}

// teach_cup until just after the scan (9.5 s from 0.5 s) and the first taught second.
const std::string kTeachShort =
    "run " + Source("scenarios/teach_cup.yaml") + " --set duration_s=12 --no-expect --no-plot ";

class ScanOverlayCli : public ::clever::test::TempDirTest {
 protected:
  ScanOverlayCli() : TempDirTest("clever_scan_overlay_cli_") {}
};

/// summary.json without the wall-clock figures, which differ between any two runs.
nlohmann::json SummaryWithoutWallTime(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  j.erase("wall_time_s");
  j.erase("real_time_factor");
  return j;
}

TEST_F(ScanOverlayCli, TheRunsOutputsAreTheSameWithAndWithoutTheOverlay) {
  const fs::path plain = dir_ / "plain", drawn = dir_ / "drawn";
  const auto a = RunClever(kTeachShort + "--no-video --out " + plain.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b =
      RunClever(kTeachShort + "--out " + drawn.string() + " --video " +
                (drawn / "video.mp4").string() + " --overlay scan --fps 5 --size 320x240");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("overlay: 33928 of 67855 scan points of 1 scan(s), each from when its "
                          "line was taken"),
            std::string::npos)
      << b.output;
  EXPECT_TRUE(fs::exists(drawn / "video.mp4"));
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(plain)) {
    const std::string name = entry.path().filename().string();
    if (name == ".clever.lock") continue;  // the one writer's lock: its process id, no output
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(drawn / name));
    if (name == "summary.json") {
      EXPECT_EQ(SummaryWithoutWallTime(plain), SummaryWithoutWallTime(drawn));
    } else {
      EXPECT_EQ(ReadFile(entry.path()), ReadFile(drawn / name));
    }
    ++compared;
  }
  // trajectory.csv, state.bin, summary.json, scenario.resolved.yaml, scan.ply, scan.json,
  // taught.yaml, model.ply, model.truth.yaml
  EXPECT_EQ(compared, 9);
}

TEST_F(ScanOverlayCli, RenderDrawsARunsScanAndRefusesOverlaysItCannotHave) {
  const fs::path run = dir_ / "teach";
  const auto a = RunClever(kTeachShort + "--no-video --quiet --out " + run.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto r = RunClever("render " + run.string() + " --frames " + Out("frames") +
                           " --every 6 --size 320x240 --overlay scan");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("overlay: 33928 of 67855 scan points"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(Out("frames/frame_00001.png")));
  // A teaching run localises nothing: no model at an ICP pose.
  const auto m =
      RunClever("render " + run.string() + " --frames " + Out("frames_m") + " --overlay model");
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("model: the run is not a replay"), std::string::npos) << m.output;
  const auto bad =
      RunClever("render " + run.string() + " --frames " + Out("frames_b") + " --overlay scans");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("'scans': expected scan or model"), std::string::npos) << bad.output;
}

TEST_F(ScanOverlayCli, ARunWithoutAHeadScanSaysSo) {
  const fs::path run = dir_ / "push";
  const auto a = RunClever("run " + Source("scenarios/demo_push.yaml") +
                           " --set duration_s=0.5 --no-expect --no-plot --no-video --quiet --out " +
                           run.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto r =
      RunClever("render " + run.string() + " --frames " + Out("frames") + " --overlay scan");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scan.json: missing: the run took no head scan"), std::string::npos)
      << r.output;
}

}  // namespace
