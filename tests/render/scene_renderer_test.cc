#include "clever/render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "clever/core/error.h"
#include "clever/render/run_recorder.h"
#include "inline_model.h"

namespace clever::render {
namespace {

using testing::DataPtr;
using testing::LoadModelFromString;
using testing::ModelPtr;

struct Pixel {
  int r, g, b;
};

Pixel At(const std::vector<std::uint8_t>& rgb, int width, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

bool IsRed(const Pixel& p) { return p.r > 100 && p.r > 2 * p.g && p.r > 2 * p.b; }

class RedBoxScene : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromString(testing::kRedBoxXml);
    data_ = DataPtr(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  RenderSettings FrontCamera(int width, int height, Quality quality = Quality::kDraft) const {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.quality = quality;
    s.camera = CameraMode::Named("front");
    return s;
  }
  ModelPtr model_;
  DataPtr data_;
};

TEST_F(RedBoxScene, RendersToTheRequestedSizeAndIsNotBlack) {
  SceneRenderer renderer(model_.get(), FrontCamera(200, 150));
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  ASSERT_EQ(rgb.size(), 200u * 150u * 3u);
  long sum = 0;
  for (std::uint8_t v : rgb) sum += v;
  EXPECT_GT(sum / static_cast<long>(rgb.size()), 10);
}

TEST_F(RedBoxScene, TheBoxIsRedWhereItProjectsAndTheTopRowIsNot) {
  SceneRenderer renderer(model_.get(), FrontCamera(160, 120));
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  EXPECT_TRUE(IsRed(At(rgb, 160, 80, 60)));
  // The camera looks horizontally at z = 0.2, so the top row is sky (above the box): not red.
  EXPECT_FALSE(IsRed(At(rgb, 160, 80, 2)));
  // Rows come top-down: the bottom row is floor, grey rather than sky.
  const Pixel floor = At(rgb, 160, 5, 117);
  EXPECT_LT(std::abs(floor.r - floor.g), 30);
}

TEST_F(RedBoxScene, HighQualityAlsoShowsTheRedBox) {
  SceneRenderer renderer(model_.get(), FrontCamera(160, 120, Quality::kHigh));
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  EXPECT_TRUE(IsRed(At(rgb, 160, 80, 60)));
}

TEST_F(RedBoxScene,
       ARenderLargerThanTheModelsOffscreenBufferGrowsTheBufferInsteadOfFillingACorner) {
  // The model asks for a 320x240 buffer; 640x480 would leave all but the lower-left corner black.
  SceneRenderer renderer(model_.get(), FrontCamera(640, 480));
  EXPECT_GE(renderer.buffer_width(), 640);
  EXPECT_GE(renderer.buffer_height(), 480);
  EXPECT_EQ(model_->vis.global.offwidth, 320) << "the caller's model is left as it was";
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  // The box is in the centre and the bottom-right corner shows the grey floor, not the black of a
  // buffer that was too small (that one would fill only the 320x240 at the bottom left).
  EXPECT_TRUE(IsRed(At(rgb, 640, 320, 240)));
  const Pixel bottom_right = At(rgb, 640, 635, 475);
  EXPECT_GT(bottom_right.r + bottom_right.g + bottom_right.b, 60);
}

TEST_F(RedBoxScene, ARenderSmallerThanTheModelsOffscreenBufferMakesABufferOfExactlyThatSize) {
  // A larger buffer would be cleared whole every frame for nothing.
  SceneRenderer renderer(model_.get(), FrontCamera(160, 120));
  EXPECT_EQ(renderer.buffer_width(), 160);
  EXPECT_EQ(renderer.buffer_height(), 120);
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  EXPECT_TRUE(IsRed(At(rgb, 160, 80, 60)));
}

TEST_F(RedBoxScene, EveryQualityPresetRendersTheSameSceneWithTheBoxInTheCentre) {
  for (Quality q : {Quality::kDraft, Quality::kHigh, Quality::kBest}) {
    SceneRenderer renderer(model_.get(), FrontCamera(160, 120, q));
    std::vector<std::uint8_t> rgb;
    renderer.Render(data_.get(), Overlay{}, &rgb);
    EXPECT_TRUE(IsRed(At(rgb, 160, 80, 60))) << QualityName(q);
    const Pixel corner = At(rgb, 160, 155, 115);
    EXPECT_GT(corner.r + corner.g + corner.b, 60) << QualityName(q) << ": the floor is lit";
  }
}

TEST(QualityPreset, DraftIsTheCheapestAndOnlyBestMultisamples) {
  const QualityPreset draft = QualityPreset::For(Quality::kDraft);
  const QualityPreset high = QualityPreset::For(Quality::kHigh);
  const QualityPreset best = QualityPreset::For(Quality::kBest);
  EXPECT_FALSE(draft.shadows || draft.reflections || draft.multisamples > 0);
  EXPECT_TRUE(high.shadows && high.reflections);
  EXPECT_EQ(high.multisamples, 0);
  EXPECT_TRUE(best.shadows && best.reflections && best.multisamples == 4);
  EXPECT_LT(draft.slices, high.slices);
  EXPECT_LE(high.slices, best.slices);
  EXPECT_GE(draft.min_plane_grid_m, high.min_plane_grid_m);
  EXPECT_EQ(QualityFromName(QualityName(Quality::kBest)), Quality::kBest);
}

TEST_F(RedBoxScene, AnArrowDrawnAcrossTheSkyShowsItsColourThere) {
  SceneRenderer renderer(model_.get(), FrontCamera(160, 120));
  Overlay overlay;
  Arrow arrow;
  // From x = -0.6 to +0.6 at z = 0.75: above the box, in the upper part of the image.
  arrow.from_W = Eigen::Vector3d(-0.6, 0.0, 0.75);
  arrow.vector_W = Eigen::Vector3d(120.0, 0.0, 0.0);  // 120 N * 0.01 m/N = 1.2 m
  arrow.rgba = {0.0f, 1.0f, 0.0f, 1.0f};
  overlay.arrows.push_back(arrow);
  overlay.arrow_width_m = 0.05;
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), overlay, &rgb);
  // Pinhole projection: focal length in pixels = (120 / 2) / tan(45 deg / 2) = 144.9; z offset 0.55
  // m at depth 2 m maps to 144.9 * 0.55 / 2 = 40 px above the centre row 60, so row 20; x = -0.3
  // maps to column 58.
  const Pixel p = At(rgb, 160, 58, 20);
  EXPECT_TRUE(p.g > 100 && p.g > 2 * p.r && p.g > 2 * p.b) << p.r << " " << p.g << " " << p.b;

  overlay.show_arrows = false;
  renderer.Render(data_.get(), overlay, &rgb);
  const Pixel q = At(rgb, 160, 58, 20);
  EXPECT_FALSE(q.g > 100 && q.g > 2 * q.r && q.g > 2 * q.b)
      << "switched off, the arrow is not drawn";
}

TEST_F(RedBoxScene, MarkersAndTrailsBeyondTheScenesRoomAreCountedNotWritten) {
  RenderSettings s = FrontCamera(80, 60);
  s.max_overlay_geoms = 0;
  SceneRenderer renderer(model_.get(), s);
  Overlay overlay;
  Polyline trail;
  for (int i = 0; i < 3000; ++i) trail.points_W.emplace_back(0.001 * i, 0.0, 0.01);
  overlay.polylines.push_back(trail);
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), overlay, &rgb);
  EXPECT_GT(renderer.dropped_overlay_geoms(), 0);
}

TEST_F(RedBoxScene, TheTopCameraSeesTheBoxFromAbove) {
  RenderSettings s = FrontCamera(160, 120);
  s.camera = CameraMode::Top("base");
  s.camera.half_extent_m = 1.0;
  s.camera.lookat_forward_m = 0.0;  // centred on the box
  SceneRenderer renderer(model_.get(), s);
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  EXPECT_TRUE(IsRed(At(rgb, 160, 80, 60)));
  // Half extent 1 m over 60 rows: the 0.2 m half-width box covers 12 rows each side; 30 rows away
  // is floor.
  EXPECT_FALSE(IsRed(At(rgb, 160, 80, 95)));
}

TEST_F(RedBoxScene, TheTopCamerasScaleBarIsAsLongOnTheImageAsItsLengthOnTheFloor) {
  RenderSettings s = FrontCamera(160, 120);
  s.camera = CameraMode::Top("base");
  s.camera.half_extent_m = 1.0;  // 2 m over 120 rows: 60 px/m, so a 0.5 m bar is 30 px
  SceneRenderer renderer(model_.get(), s);
  EXPECT_DOUBLE_EQ(renderer.top_pixels_per_m(), 60.0);
  Overlay overlay;
  overlay.scale_bar_m = 0.5;
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), overlay, &rgb);
  // The bar lies 8 to 14 pixels above the bottom edge, in the right half of the image.
  const int row = 120 - 1 - 10;
  int black = 0;
  for (int x = 80; x < 160; ++x) {
    const Pixel p = At(rgb, 160, x, row);
    if (p.r < 40 && p.g < 40 && p.b < 40) ++black;
  }
  EXPECT_NEAR(black, 30, 1);
  // Other cameras have no scale: no bar.
  RenderSettings follow = FrontCamera(160, 120);
  EXPECT_EQ(SceneRenderer(model_.get(), follow).top_pixels_per_m(), 0.0);
}

TEST_F(RedBoxScene, TheFollowCameraKeepsTheBodyInTheMiddle) {
  RenderSettings s = FrontCamera(160, 120);
  s.camera = CameraMode::Follow("base");
  s.camera.lookat_height_m = 0.0;
  s.camera.lookat_forward_m = 0.0;
  s.camera.azimuth_offset_deg = 0.0;  // square onto a face: the headlight lights it fully
  SceneRenderer renderer(model_.get(), s);
  data_->qpos[0] = 1.5;  // move the box; the camera goes with it
  mj_forward(model_.get(), data_.get());
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), Overlay{}, &rgb);
  EXPECT_TRUE(IsRed(At(rgb, 160, 80, 60)));
}

TEST_F(RedBoxScene, UnknownNamesAndBadSizesAreRefusedWithTheName) {
  RenderSettings s = FrontCamera(160, 120);
  s.camera = CameraMode::Named("nope");
  try {
    SceneRenderer renderer(model_.get(), s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos) << e.what();
  }
  s.camera = CameraMode::Follow("chassis");
  EXPECT_THROW(SceneRenderer(model_.get(), s), InputError);
  EXPECT_THROW(SceneRenderer(model_.get(), FrontCamera(0, 120)), InputError);
}

}  // namespace
}  // namespace clever::render
