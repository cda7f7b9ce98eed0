// libFuzzer target: scan.json, the sidecar of a saved scan (perception/scan_info.h, read by `clever
// render --overlay scan` and the perception commands). Reads or is refused with clever::InputError;
// a sidecar that reads is written and read again and must come back the same (numbers bit for bit,
// rotations to round-off: they go through quaternions).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "clever/core/error.h"
#include "clever/perception/scan_info.h"
#include "fuzz_input.h"

namespace {

bool Same(const clever::Transform& a, const clever::Transform& b) {
  return a.p == b.p && (a.R - b.R).cwiseAbs().maxCoeff() < 1e-9;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".scan.json");
  std::optional<clever::perception::ScanInfo> info;
  try {
    info.emplace(clever::perception::ReadScanInfo(path));
  } catch (const clever::InputError&) {
    return 0;
  }
  // What reads, writes: its own file reads again (no InputError here).
  const std::string again = clever::fuzz::WriteInput(nullptr, 0, ".again.scan.json");
  clever::perception::WriteScanInfo(again, *info);
  const clever::perception::ScanInfo b = clever::perception::ReadScanInfo(again);
  const clever::perception::ScanInfo& a = *info;
  bool same = a.cloud_file == b.cloud_file && a.frame == b.frame && a.points == b.points &&
              a.scene == b.scene && a.seed == b.seed && a.written_utc == b.written_utc &&
              a.t_first_line_s == b.t_first_line_s && a.t_last_line_s == b.t_last_line_s &&
              Same(a.X_W_scanner_first, b.X_W_scanner_first) &&
              Same(a.X_W_scanner_last, b.X_W_scanner_last) && Same(a.X_WP, b.X_WP) &&
              a.platform_pose_W.x_m == b.platform_pose_W.x_m &&
              a.platform_pose_W.y_m == b.platform_pose_W.y_m &&
              a.platform_pose_W.phi_rad == b.platform_pose_W.phi_rad && a.scanner == b.scanner &&
              a.X_W_objects.size() == b.X_W_objects.size() && a.line_t_s == b.line_t_s &&
              a.line_points == b.line_points;
  for (auto i = a.X_W_objects.begin(), j = b.X_W_objects.begin(); same && i != a.X_W_objects.end();
       ++i, ++j) {
    same = i->first == j->first && Same(i->second, j->second);
  }
  if (!same) __builtin_trap();
  return 0;
}
