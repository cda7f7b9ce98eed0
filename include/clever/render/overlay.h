#pragma once
/// What is drawn on top of the MuJoCo scene: plain data in world coordinates (W), no MuJoCo types.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace clever::render {

using Rgba = std::array<float, 4>;

/// A force or velocity drawn as an arrow from `from_W` along `vector_W` times Overlay::arrow_scale
/// (e.g. 0.01 m/N turns 20 N into a 0.2 m arrow). Arrows shorter than 1 mm are skipped.
struct Arrow {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d vector_W = Eigen::Vector3d::Zero();
  Rgba rgba{1.0f, 0.0f, 0.0f, 1.0f};
  std::string label;  ///< Drawn next to the arrow when not empty (at most 99 characters).
};

/// A path drawn as a chain of thin flat boxes, e.g. the platform's trail on the floor.
struct Polyline {
  std::vector<Eigen::Vector3d> points_W;
  Rgba rgba{0.1f, 0.4f, 1.0f, 1.0f};
  double width_m = 0.01;
};

/// A sphere, e.g. the preferred point or the TCP goal.
struct Marker {
  Eigen::Vector3d pos_W = Eigen::Vector3d::Zero();
  double radius_m = 0.03;
  Rgba rgba{1.0f, 1.0f, 0.0f, 1.0f};
};

/// Points drawn as square dots of a fixed size in pixels, unlit, hidden behind the scene's
/// surfaces unless on_top (e.g. a laser scan): the first `count` of `points_W`.
struct PointSet {
  std::shared_ptr<const std::vector<Eigen::Vector3f>> points_W;
  std::size_t count = 0;
  Rgba rgba{1.0f, 0.9f, 0.0f, 1.0f};
  float size_px = 3.0f;
  bool on_top = false;  ///< drawn over everything (no depth test), e.g. a model placed by ICP
};

/// A coloured swatch with its meaning, in the legend at the panel's foot.
struct LegendEntry {
  std::string label;
  Rgba rgba{1.0f, 1.0f, 1.0f, 1.0f};
};

/// Everything that goes over one frame; each kind can be switched off without clearing it.
struct Overlay {
  std::vector<Arrow> arrows;
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  std::vector<PointSet> point_sets;     ///< drawn after the scene, before the panels
  std::vector<std::string> text_lines;  ///< Top-left text panel, one entry a line.
  std::vector<LegendEntry> legend;      ///< Bottom-left, one swatch a line (with the text panel).
  /// A bar of this length with its label, bottom right, on the top camera only; 0: none.
  double scale_bar_m = 0.0;

  double arrow_scale_m_per_unit =
      0.01;  ///< Metres of arrow per unit of Arrow::vector_W (m/N for forces).
  double arrow_width_m = 0.015;

  bool show_arrows = true;
  bool show_polylines = true;
  bool show_markers = true;
  bool show_points = true;
  bool show_text = true;
};

}  // namespace clever::render
