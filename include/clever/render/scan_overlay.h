#pragma once
/// The laser scans a run took (RUN_DIR/scan.ply with its sidecar scan.json, scan_2.* ...) drawn
/// into its video where they were measured, from the moment each line was taken (the sidecar's
/// line_t_s and line_points; a sidecar without them: every point from the scan's last line), and,
/// optionally, the object's model placed where the replay's ICP put it (RUN_DIR/localisation.yaml:
/// X_WO), from the end of the scan it was found in, drawn over the scene (it lies on the object's
/// own surface, which would hide half of it). Points in W, drawn as OpenGL points
/// (render/point_drawing.h); at most max_scan_points of each scan, every k-th in the cloud's
/// order (k the smallest that fits), so that the sweep still fills line by line. MuJoCo-free.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "clever/render/overlay.h"

namespace clever::render {

struct ScanOverlaySources {
  std::string run_dir;  ///< holds scan.json (and scan_N.json) and, for the model, localisation.yaml
  bool scan = true;     ///< draw the scans' points
  /// The object's model cloud (PLY or PCD, frame O) to draw at localisation.yaml's pose; "" none.
  std::string model_cloud;
  std::size_t max_scan_points = 40000;  ///< per scan
};

class ScanOverlay {
 public:
  /// The laser's yellow (the scanner's beam in the model) and a violet, both apart from the other
  /// overlays' colours, the table's and the floor's.
  static constexpr Rgba kScanColour{1.0f, 0.85f, 0.0f, 1.0f};
  static constexpr Rgba kModelColour{0.62f, 0.22f, 1.0f, 1.0f};

  /// Reads the files; clever::InputError naming the file for a missing or bad one (no scan.json
  /// in the run directory when `scan`; no localisation.yaml when a model cloud is given).
  explicit ScanOverlay(const ScanOverlaySources& sources);

  /// Appends to `overlay` the points measured by `t_s` (and the model once localised), each
  /// `size_px` wide, and, with `legend`, their legend entries.
  void AddTo(double t_s, bool legend, float size_px, Overlay* overlay) const;

  [[nodiscard]] std::size_t scan_points_read() const { return points_read_; }
  [[nodiscard]] std::size_t scan_points_kept() const;
  [[nodiscard]] std::size_t scans() const { return scans_.size(); }
  /// Whether every scan's sidecar said when its lines were taken.
  [[nodiscard]] bool has_line_times() const { return line_times_; }
  [[nodiscard]] bool has_model() const { return model_ != nullptr; }
  /// When the model appears: the end of the last scan (the replay localises it then).
  [[nodiscard]] double model_from_s() const { return model_from_s_; }

 private:
  struct TimedPoints {
    std::shared_ptr<std::vector<Eigen::Vector3f>> points_W;
    std::vector<double> t_s;  ///< per point, non-decreasing
  };
  std::vector<TimedPoints> scans_;
  std::shared_ptr<std::vector<Eigen::Vector3f>> model_;
  double model_from_s_ = 0.0;
  bool model_recognised_ = false;
  std::size_t points_read_ = 0;
  bool line_times_ = true;
};

}  // namespace clever::render
