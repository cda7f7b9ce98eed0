#include "clever/render/quality_preset.h"

namespace clever::render {

QualityPreset QualityPreset::For(Quality quality) {
  QualityPreset p;
  switch (quality) {
    case Quality::kDraft:
      p.shadow_map_px = 256;  // no shadows are drawn, but MuJoCo allocates the map regardless
      p.slices = 12;
      p.stacks = 6;
      p.min_plane_grid_m = 1.0;
      p.x264_preset = "ultrafast";
      p.x264_crf = 23;
      break;
    case Quality::kHigh:
      p.shadows = true;
      p.reflections = true;
      p.shadow_map_px = 2048;
      p.slices = 20;
      p.stacks = 10;
      p.min_plane_grid_m = 0.5;
      p.x264_preset = "veryfast";
      p.x264_crf = 20;
      break;
    case Quality::kBest:
      p.multisamples = 4;
      p.shadows = true;
      p.reflections = true;
      p.x264_preset = "medium";
      p.x264_crf = 18;
      break;
  }
  return p;
}

std::string QualityName(Quality quality) {
  switch (quality) {
    case Quality::kDraft:
      return "draft";
    case Quality::kHigh:
      return "high";
    case Quality::kBest:
      return "best";
  }
  return "draft";
}

}  // namespace clever::render
