#pragma once
/// What each rendering quality turns on, and what it costs under llvmpipe (Mesa's software
/// rasteriser, the renderer of a headless machine without a GPU).
#include <string>

namespace clever::render {

/// Draft: no shadows, reflections or multisampling, coarse tessellation; for quick looks and
/// videos made several times faster than real time.
/// High: shadows, reflections, a finer tessellation than Draft, no multisampling (llvmpipe's 4x
/// multisampling costs more than the shadows; see QualityPreset); about real time.
/// Best: MuJoCo's own settings with 4x multisampling and a 4096 px shadow map; for stills and
/// figures, several times slower than High.
enum class Quality { kDraft, kHigh, kBest };

/// The MuJoCo visual settings of a quality. Measured on llvmpipe (2 cores, factory hall at
/// 640x480, follow camera; /tmp experiments recorded in docs/rendering.md): the geometry is the
/// dominant cost without shadows (MuJoCo's default 28 slices x 16 stacks per round geom and a
/// 0.1 m rendering grid of the hall floor make about 60 frames/s; 12 x 6 and a 1 m grid about
/// 140), 4x multisampling halves the frame rate of High, a 2048 px shadow map is about 15 %
/// cheaper than 4096 px.
struct QualityPreset {
  int multisamples = 0;         ///< mjVisual.quality.offsamples.
  bool shadows = false;         ///< mjRND_SHADOW.
  bool reflections = false;     ///< mjRND_REFLECTION.
  int shadow_map_px = 4096;     ///< mjVisual.quality.shadowsize.
  int slices = 28;              ///< mjVisual.quality.numslices (round geoms).
  int stacks = 16;              ///< mjVisual.quality.numstacks.
  double min_plane_grid_m = 0;  ///< Plane geoms are drawn with at least this grid spacing
                                ///< (their size[2]); 0 keeps the model's.
  std::string x264_preset;      ///< libx264 speed preset for videos.
  int x264_crf = 23;            ///< libx264 constant rate factor (lower = better, bigger).
  /// libx264 threads. One: the software rasteriser already uses every core, and when more encoder
  /// threads than that compete with it both slow down (measured with bench/render_bench: draft
  /// with encoding 53 frames/s with ffmpeg's default threads, 78 with one).
  int x264_threads = 1;

  static QualityPreset For(Quality quality);
};

/// "draft", "high" or "best"; the name of a Quality.
std::string QualityName(Quality quality);

}  // namespace clever::render
