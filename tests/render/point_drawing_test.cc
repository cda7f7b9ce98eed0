// Point sets of the overlay (the laser scan, the model at the ICP pose) are drawn where their
// points project, in their colour, behind the scene's surfaces unless on top, and not at all when
// off. The top camera makes the expected pixels plain: it looks straight down on the point it is
// centred on (the image's centre), world x to the right and y up, at TopPixelsPerMetre on the
// floor.
#include "clever/render/point_drawing.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "clever/render/scan_overlay.h"
#include "clever/render/scene_renderer.h"
#include "inline_model.h"

namespace clever::render {
namespace {

using testing::DataPtr;
using testing::LoadModelFromString;
using testing::ModelPtr;

constexpr int kW = 320;
constexpr int kH = 240;

// The scan's yellow as the frame holds it (unlit, no multisampling in draft): (255, 217, 0).
bool IsScanColour(const std::vector<std::uint8_t>& rgb, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 3;
  return rgb[i] >= 250 && rgb[i + 1] >= 212 && rgb[i + 1] <= 222 && rgb[i + 2] <= 5;
}

int CountScanColour(const std::vector<std::uint8_t>& rgb) {
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) n += IsScanColour(rgb, x, y) ? 1 : 0;
  return n;
}

bool ScanColourNear(const std::vector<std::uint8_t>& rgb, int x, int y) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (IsScanColour(rgb, x + dx, y + dy)) return true;
  return false;
}

class PointsOverTheRedBox : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromString(testing::kRedBoxXml);
    data_ = DataPtr(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    settings_.width = kW;
    settings_.height = kH;
    settings_.camera = CameraMode::Top("base");
    settings_.camera.lookat_forward_m = 0.0;  // centred on the box, (0, 0) in W
  }
  static Overlay WithPoints(std::vector<Eigen::Vector3f> points, bool on_top = false) {
    Overlay o;
    PointSet set;
    set.points_W = std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(points));
    set.count = set.points_W->size();
    set.rgba = ScanOverlay::kScanColour;
    set.size_px = 3.0f;
    set.on_top = on_top;
    o.point_sets.push_back(set);
    o.show_text = false;
    return o;
  }
  ModelPtr model_;
  DataPtr data_;
  RenderSettings settings_;
};

TEST_F(PointsOverTheRedBox, APointOnTheFloorIsDrawnWhereItProjects) {
  SceneRenderer renderer(model_.get(), settings_);
  std::vector<std::uint8_t> rgb;
  renderer.Render(data_.get(), WithPoints({{1.0f, 0.5f, 0.0f}, {-0.75f, -0.5f, 0.0f}}), &rgb);
  // 240 px over 3 m: 80 px/m. (1.0, 0.5) is 80 px right of the centre and 40 px up; (-0.75, -0.5)
  // 60 px left and 40 px down.
  const double ppm = renderer.top_pixels_per_m();
  ASSERT_DOUBLE_EQ(ppm, 80.0);
  EXPECT_TRUE(ScanColourNear(rgb, 160 + 80, 120 - 40));
  EXPECT_TRUE(ScanColourNear(rgb, 160 - 60, 120 + 40));
  const int n = CountScanColour(rgb);
  EXPECT_GE(n, 2);
  EXPECT_LE(n, 2 * 16);  // two dots of 3 px (at most 4 x 4 pixels each), nothing else
}

TEST_F(PointsOverTheRedBox, NothingOfTheColourWithoutPointsOrWithThemSwitchedOff) {
  SceneRenderer renderer(model_.get(), settings_);
  std::vector<std::uint8_t> rgb;
  Overlay none;
  none.show_text = false;
  renderer.Render(data_.get(), none, &rgb);
  EXPECT_EQ(CountScanColour(rgb), 0);
  Overlay off = WithPoints({{1.0f, 0.5f, 0.0f}});
  off.show_points = false;
  renderer.Render(data_.get(), off, &rgb);
  EXPECT_EQ(CountScanColour(rgb), 0);
}

TEST_F(PointsOverTheRedBox, APointInsideTheBoxIsHiddenUnlessOnTopAndOneOnItsLidShows) {
  SceneRenderer renderer(model_.get(), settings_);
  std::vector<std::uint8_t> rgb;
  // The box spans +-0.2 m and z 0 to 0.4 m: (0, 0, 0.2) is inside it, (0.1, 0.1, 0.4) on its lid
  // (a point measured on a surface: drawn kPointLift_m towards the camera, above it).
  renderer.Render(data_.get(), WithPoints({{0.0f, 0.0f, 0.2f}}), &rgb);
  EXPECT_EQ(CountScanColour(rgb), 0);
  renderer.Render(data_.get(), WithPoints({{0.1f, 0.1f, 0.4f}}), &rgb);
  // Projected from 40 m above: 0.1 m at 39.6 m is 0.101 m on the floor's scale, 8 px.
  EXPECT_TRUE(ScanColourNear(rgb, 160 + 8, 120 - 8));
  renderer.Render(data_.get(), WithPoints({{0.0f, 0.0f, 0.2f}}, /*on_top=*/true), &rgb);
  EXPECT_TRUE(ScanColourNear(rgb, 160, 120));
}

TEST_F(PointsOverTheRedBox, TheOtherOverlaysAndTheNextFrameAreUnchangedByThePoints) {
  SceneRenderer renderer(model_.get(), settings_);
  std::vector<std::uint8_t> before, with, after;
  Overlay none;
  none.show_text = false;
  renderer.Render(data_.get(), none, &before);
  renderer.Render(data_.get(), WithPoints({{1.0f, 0.5f, 0.0f}}), &with);
  renderer.Render(data_.get(), none, &after);
  EXPECT_NE(before, with);
  EXPECT_EQ(before, after);  // the OpenGL state the points changed was restored
}

}  // namespace
}  // namespace clever::render
