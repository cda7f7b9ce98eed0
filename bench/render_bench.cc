// Frames per second of the render pipeline against bare mjr_render + mjr_readPixels, at the same
// settings and in the same run, for Draft and High quality, then with H.264 encoding through
// ffmpeg.
//
//   render_bench [--frames N] [--width W --height H] [--model PATH] [--still DIR] [--points P]
//
// --points P also times the pipeline with P overlay points (a laser scan's, render/point_drawing.h:
// a grid of them on the floor ahead of the camera's body, 1 cm apart), in the same alternation.
//
// --still DIR also writes the first Draft and High frames of each camera as PNGs there (to look
// at).
//
// Uses models/clever.xml (home keyframe) when it loads, else a small inline model. Plain main()
// with steady_clock timing after 5 warm-up frames; bare and pipeline frames alternate (High uses a
// third of N).
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "clever/render/png_writer.h"
#include "clever/render/scene_renderer.h"
#include "clever/render/video_encoder.h"

namespace {

using clever::render::Arrow;
using clever::render::CameraMode;
using clever::render::Marker;
using clever::render::Overlay;
using clever::render::PngWriter;
using clever::render::PointSet;
using clever::render::Polyline;
using clever::render::Quality;
using clever::render::QualityName;
using clever::render::QualityPreset;
using clever::render::RenderSettings;
using clever::render::SceneRenderer;
using clever::render::VideoEncoder;
using clever::render::VideoSettings;
using Clock = std::chrono::steady_clock;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

constexpr const char* kFallbackXml = R"(
<mujoco>
  <visual><global offwidth="1280" offheight="720"/></visual>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true" castshadow="true"/>
    <geom type="plane" size="5 5 0.1" rgba="0.5 0.5 0.5 1"/>
    <body name="base" pos="0 0 0.2">
      <freejoint/>
      <geom type="box" size="0.45 0.3 0.2" rgba="0.8 0.2 0.2 1"/>
      <body pos="0.2 0 0.2"><joint type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.5" size="0.05" rgba="0.7 0.7 0.7 1"/>
        <body pos="0 0 0.5"><joint type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.04" rgba="0.7 0.7 0.7 1"/></body></body>
    </body>
  </worldbody>
</mujoco>)";

std::unique_ptr<mjModel, ModelDeleter> LoadModel(const std::string& path, std::string* used) {
  char error[1000] = "";
  if (!path.empty() && std::filesystem::exists(path)) {
    std::unique_ptr<mjModel, ModelDeleter> m(
        mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
    if (m) {
      *used = path;
      return m;
    }
    std::fprintf(stderr, "render_bench: %s did not load (%s); using the inline model\n",
                 path.c_str(), error);
  }
  const std::string tmp =
      (std::filesystem::temp_directory_path() / "clever_render_bench_model.xml").string();
  std::ofstream(tmp) << kFallbackXml;
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML(tmp.c_str(), nullptr, error, sizeof(error)));
  std::filesystem::remove(tmp);
  if (!m) {
    std::fprintf(stderr, "render_bench: inline model failed: %s\n", error);
    std::exit(1);
  }
  *used = "inline fallback model";
  return m;
}

Overlay MakeOverlay(const mjData* d, int base) {
  Overlay o;
  const Eigen::Vector3d p = base >= 0
                                ? Eigen::Vector3d(d->xpos[3 * base], d->xpos[3 * base + 1], 0.0)
                                : Eigen::Vector3d::Zero();
  Arrow user;
  user.from_W = p + Eigen::Vector3d(0.8, 0.0, 1.0);
  user.vector_W = Eigen::Vector3d(0.0, 20.0, 0.0);
  user.rgba = {1.0f, 0.2f, 0.2f, 1.0f};
  user.label = "F_user 20 N";
  Arrow op = user;
  op.vector_W = Eigen::Vector3d(15.0, -5.0, 0.0);
  op.rgba = {0.2f, 0.4f, 1.0f, 1.0f};
  op.label = "F_op";
  o.arrows = {user, op};
  Polyline trail;
  for (int i = 0; i < 300; ++i) {
    const double s = 0.01 * i;
    trail.points_W.push_back(p + Eigen::Vector3d(-s, 0.3 * std::sin(2.0 * s), 0.005));
  }
  o.polylines.push_back(trail);
  Marker pref;
  pref.pos_W = p + Eigen::Vector3d(0.85, 0.0, 0.95);
  o.markers.push_back(pref);
  o.text_lines = {"t = 12.345 s", "kappa = 0.42", "v = 0.31 m/s", "mode: shunting"};
  return o;
}

/// `n` points on the floor and a table-high plane ahead of `p`, 1 cm apart: as a scan lies.
PointSet MakePoints(const Eigen::Vector3d& p, int n) {
  auto points = std::make_shared<std::vector<Eigen::Vector3f>>();
  const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  points->reserve(static_cast<std::size_t>(std::max(0, n)));
  for (int i = 0; i < n; ++i) {
    const int column = i % side, row = i / side;  // a grid, row by row
    const double x = 0.4 + 0.01 * column, y = -0.5 * side * 0.01 + 0.01 * row;
    points->emplace_back(static_cast<float>(p.x() + x), static_cast<float>(p.y() + y),
                         i % 2 == 0 ? 0.0f : 0.75f);
  }
  PointSet set;
  set.count = points->size();
  set.points_W = points;
  set.size_px = 2.0f;
  return set;
}

double Fps(int frames, Clock::time_point start) {
  return frames / std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60, width = 640, height = 480, points = 0;
  std::string still_dir;
  std::string model_path = std::string(CLEVER_SOURCE_DIR) + "/models/clever.xml";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames")
      frames = std::atoi(argv[i + 1]);
    else if (a == "--width")
      width = std::atoi(argv[i + 1]);
    else if (a == "--height")
      height = std::atoi(argv[i + 1]);
    else if (a == "--model")
      model_path = argv[i + 1];
    else if (a == "--still")
      still_dir = argv[i + 1];
    else if (a == "--points")
      points = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr,
                   "usage: render_bench [--frames N] [--width W] [--height H] [--model PATH] "
                   "[--still DIR] [--points P]\n");
      return 2;
    }
  }
  std::string used;
  auto model = LoadModel(model_path, &used);
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
  if (model->nkey > 0) mj_resetDataKeyframe(model.get(), data.get(), 0);
  mj_forward(model.get(), data.get());
  const int base = mj_name2id(model.get(), mjOBJ_BODY, "base");
  std::string load = "?";
  std::ifstream("/proc/loadavg") >> load;
  std::printf("model: %s (ngeom %d), %dx%d, camera %s, load average %s on %u cores\n", used.c_str(),
              model->ngeom, width, height, base >= 0 ? "follow 'base'" : "top", load.c_str(),
              std::thread::hardware_concurrency());
  const Overlay overlay = MakeOverlay(data.get(), base);
  Overlay with_points = overlay;
  if (points > 0) {
    const Eigen::Vector3d p =
        base >= 0 ? Eigen::Vector3d(data->xpos[3 * base], data->xpos[3 * base + 1], 0.0)
                  : Eigen::Vector3d::Zero();
    with_points.point_sets.push_back(MakePoints(p, points));
  }
  std::vector<std::uint8_t> rgb;

  for (Quality q : {Quality::kDraft, Quality::kHigh, Quality::kBest}) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.quality = q;
    s.camera = base >= 0 ? CameraMode::Follow("base") : CameraMode::Top("");
    SceneRenderer renderer(model.get(), s);
    for (int i = 0; i < 5; ++i) renderer.Render(data.get(), overlay, &rgb);
    const std::string name = QualityName(q);
    if (!still_dir.empty()) {
      PngWriter stills(still_dir, width, height, name + "_");
      stills.Write(rgb);
      RenderSettings top = s;
      top.camera = CameraMode::Top(base >= 0 ? "base" : "");
      SceneRenderer top_renderer(model.get(), top);
      top_renderer.Render(data.get(), overlay, &rgb);
      stills.Write(rgb);
    }

    // Bare and pipeline frames alternate, so a machine shared with other work slows both alike.
    const int n = q == Quality::kDraft ? frames : std::max(1, frames / 3);
    Clock::duration bare_time{}, pipeline_time{}, points_time{};
    for (int i = 0; i < n; ++i) {
      auto t0 = Clock::now();
      renderer.RenderLastSceneOnly(&rgb);
      auto t1 = Clock::now();
      renderer.Render(data.get(), overlay, &rgb);
      auto t2 = Clock::now();
      bare_time += t1 - t0;
      pipeline_time += t2 - t1;
      if (points > 0) {
        renderer.Render(data.get(), with_points, &rgb);
        points_time += Clock::now() - t2;
      }
    }
    const double bare = n / std::chrono::duration<double>(bare_time).count();
    const double pipeline = n / std::chrono::duration<double>(pipeline_time).count();
    if (points > 0) {
      const double with = n / std::chrono::duration<double>(points_time).count();
      std::printf(
          "%-5s %3d frames: pipeline %7.1f fps, with %d points %7.1f fps (+%.2f ms a frame)\n",
          QualityName(q).c_str(), n, pipeline, points, with, 1e3 / with - 1e3 / pipeline);
    }

    const std::string video =
        (std::filesystem::temp_directory_path() / "clever_render_bench.mp4").string();
    double encoded = 0.0;
    {
      VideoSettings vs;
      vs.preset = QualityPreset::For(q).x264_preset;
      vs.crf = QualityPreset::For(q).x264_crf;
      vs.threads = QualityPreset::For(q).x264_threads;
      vs.width = width;
      vs.height = height;
      vs.fps = 30;
      VideoEncoder encoder(video, vs);
      const auto t0 = Clock::now();
      for (int i = 0; i < n; ++i) {
        renderer.Render(data.get(), overlay, &rgb);
        encoder.AddFrame(rgb);
      }
      encoder.Finish();
      encoded = Fps(n, t0);
    }
    std::filesystem::remove(video);

    std::printf(
        "%-5s %3d frames: bare mjr_render+readPixels %7.1f fps | pipeline "
        "(updateScene+overlay+render+read+flip) "
        "%7.1f fps, ratio %.2f | + x264 encode %7.1f fps, ratio to bare %.2f\n",
        name.c_str(), n, bare, pipeline, pipeline / bare, encoded, encoded / bare);
  }
  return 0;
}
