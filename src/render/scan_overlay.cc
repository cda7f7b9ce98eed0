#include "clever/render/scan_overlay.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "clever/core/error.h"
#include "clever/perception/cloud_file.h"
#include "clever/perception/scan_info.h"
#include "clever/runner/localisation_file.h"

namespace clever::render {
namespace fs = std::filesystem;

ScanOverlay::ScanOverlay(const ScanOverlaySources& src) {
  const fs::path dir(src.run_dir);
  if (src.max_scan_points < 1) throw InputError("ScanOverlay: max_scan_points must be >= 1");
  double last_scan_end_s = 0.0;
  // scan.json, then scan_2.json, scan_3.json ... as the run numbers them.
  for (int n = 1;; ++n) {
    const fs::path sidecar = dir / (n == 1 ? "scan.json" : "scan_" + std::to_string(n) + ".json");
    if (!fs::exists(sidecar)) {
      if (n == 1 && (src.scan || !src.model_cloud.empty())) {
        throw InputError(sidecar.string(), 0, "",
                         "missing: the run took no head scan (a teach: or replay: run writes "
                         "scan.ply and scan.json)");
      }
      break;
    }
    const perception::ScanInfo info = perception::ReadScanInfo(sidecar.string());
    last_scan_end_s = std::max(last_scan_end_s, info.t_last_line_s);
    if (!src.scan) continue;
    const perception::PointCloud cloud =
        perception::ReadCloudFile((dir / info.cloud_file).string());
    if (cloud.frame() != "W") {
      throw InputError(sidecar.string(), 0, "frame",
                       "'" + cloud.frame() + "': the overlay draws scans in W");
    }
    const std::size_t total = cloud.size();
    points_read_ += total;
    // Each point's time: its line's, or the scan's end without line times.
    std::vector<double> t_point(total, info.t_last_line_s);
    if (!info.line_points.empty()) {
      std::size_t i = 0;
      for (std::size_t l = 0; l < info.line_points.size(); ++l) {
        for (std::uint64_t k = 0; k < info.line_points[l] && i < total; ++k) {
          t_point[i++] = info.line_t_s[l];
        }
      }
      if (i != total) {
        throw InputError(
            sidecar.string(), 0, "line_points",
            "the lines' counts do not match the cloud's " + std::to_string(total) + " points");
      }
    } else {
      line_times_ = false;
    }
    const std::size_t stride = (total + src.max_scan_points - 1) / src.max_scan_points;
    TimedPoints tp;
    tp.points_W = std::make_shared<std::vector<Eigen::Vector3f>>();
    for (std::size_t i = 0; i < total; i += std::max<std::size_t>(1, stride)) {
      tp.points_W->push_back(cloud.points()[i].cast<float>());
      tp.t_s.push_back(t_point[i]);
    }
    scans_.push_back(std::move(tp));
  }
  if (!src.model_cloud.empty()) {
    const runner::LocalisationRecord loc =
        runner::ReadLocalisationFile((dir / "localisation.yaml").string());
    model_recognised_ = loc.recognised;
    const Transform& X_WO = loc.X_WO;
    const perception::PointCloud model_O = perception::ReadCloudFile(src.model_cloud);
    model_ = std::make_shared<std::vector<Eigen::Vector3f>>();
    model_->reserve(model_O.size());
    for (const Eigen::Vector3d& p : model_O.points()) model_->push_back((X_WO * p).cast<float>());
    model_from_s_ = last_scan_end_s;
  }
}

std::size_t ScanOverlay::scan_points_kept() const {
  std::size_t n = 0;
  for (const TimedPoints& s : scans_) n += s.points_W->size();
  return n;
}

void ScanOverlay::AddTo(double t_s, bool legend, float size_px, Overlay* overlay) const {
  std::size_t shown = 0;
  for (const TimedPoints& s : scans_) {
    const auto end = std::upper_bound(s.t_s.begin(), s.t_s.end(), t_s + 1e-9);
    PointSet set;
    set.points_W = s.points_W;
    set.count = static_cast<std::size_t>(end - s.t_s.begin());
    set.rgba = kScanColour;
    set.size_px = size_px;
    shown += set.count;
    if (set.count > 0) overlay->point_sets.push_back(set);
  }
  const bool model_shown = model_ && t_s + 1e-9 >= model_from_s_;
  if (model_shown) {
    PointSet set;
    set.points_W = model_;
    set.count = model_->size();
    set.rgba = kModelColour;
    set.size_px = size_px + 1.0f;
    set.on_top = true;  // the model lies on the object's own surface: shown through it
    overlay->point_sets.push_back(set);
  }
  if (!legend) return;
  if (!scans_.empty() && shown > 0) overlay->legend.push_back({"laser scan points", kScanColour});
  if (model_shown) {
    overlay->legend.push_back(
        {model_recognised_ ? "model at the ICP pose" : "model at the ICP pose (not recognised)",
         kModelColour});
  }
}

}  // namespace clever::render
