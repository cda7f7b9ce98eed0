// ICP of a 2,000-point cup model against a 30,000-point scene (a table with three cups, scanner
// range noise 5 mm at 1 sigma as the SICK LMS200 data sheet gives), single thread, from initial
// guesses 3 cm and 15 degrees off the middle cup's true pose (eight directions, one per call).
//   build/bench/icp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counters: max_err_mm / max_err_deg over the eight starts of the last pass through them.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "clever/core/rng.h"
#include "clever/perception/icp.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/pose_error.h"
#include "clever/perception/synthetic_shapes.h"

namespace {

using namespace clever::perception;  // NOLINT(build/namespaces): a benchmark file
using clever::Transform;

constexpr double kDeg = clever::kPi / 180.0;

struct Fixture {
  TableScene scene;
  PointCloud model_O;
  std::vector<Transform> starts;
};

const Fixture& GetFixture() {
  static const Fixture f = [] {
    Fixture out;
    clever::Rng rng(7, "icp_bench");
    TableSceneParams params;
    params.density_per_m2 = 4.75e4;  // about 30,000 points in view
    const CupShape cup;
    out.scene = MakeTableScene(params, cup,
                               {{-0.25, 0.05, -1.0}, {0.0, 0.0, -1.2}, {0.25, -0.05, -1.6}}, rng);
    out.model_O = ScanModel(cup, out.scene.X_WO[1], params.p_scanner_W, params.range_sigma_m, 0.01,
                            2000, rng);
    const Eigen::Vector3d dirs[8] = {{1, 0, 0}, {0, 1, 0},  {-1, 0, 0}, {0, -1, 0},
                                     {1, 1, 0}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, -1}};
    const Eigen::Vector3d axes[8] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},  {0, 1, 0},
                                     {1, 1, 1}, {0, 1, 1},  {1, 0, -1}, {-1, 1, 0}};
    for (int i = 0; i < 8; ++i) {
      Transform offset_W;  // about the cup's origin
      offset_W.R = Eigen::AngleAxisd(15.0 * kDeg, axes[i].normalized()).toRotationMatrix();
      offset_W.p = 0.03 * dirs[i].normalized();
      const Transform& X = out.scene.X_WO[1];
      out.starts.push_back({offset_W.R * X.R, X.p + offset_W.p});
    }
    return out;
  }();
  return f;
}

void BM_KdTreeBuild30k(benchmark::State& state) {
  const Fixture& f = GetFixture();
  KdTree::Params tp;
  tp.leaf_max_size = static_cast<int>(state.range(0));
  for (auto _ : state) {
    KdTree tree(f.scene.scene_W, tp);
    benchmark::DoNotOptimize(tree);
  }
  state.counters["scene_points"] = static_cast<double>(f.scene.scene_W.size());
}
BENCHMARK(BM_KdTreeBuild30k)->Arg(10)->Unit(benchmark::kMillisecond);

// 30 correspondence searches every call (convergence criteria off).
void RunIcp(benchmark::State& state, IcpParams params) {
  const Fixture& f = GetFixture();
  KdTree::Params tp;
  tp.leaf_max_size = static_cast<int>(state.range(0));
  const KdTree tree(f.scene.scene_W, tp);
  Icp icp(params);
  std::size_t k = 0;
  double max_err_m = 0.0;
  double max_err_rad = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    const IcpResult r = icp.Align(tree, f.model_O, f.starts[k % f.starts.size()]);
    benchmark::DoNotOptimize(r);
    const PoseError e = ComputePoseError(r.X_SM, f.scene.X_WO[1]);
    max_err_m = std::max(max_err_m, e.translation_m);
    max_err_rad = std::max(max_err_rad, e.rotation_rad);
    iterations = std::max(iterations, r.iterations);
    ++k;
  }
  state.counters["max_err_mm"] = 1e3 * max_err_m;
  state.counters["max_err_deg"] = max_err_rad / kDeg;
  state.counters["max_iters"] = iterations;
  state.counters["model_points"] = static_cast<double>(f.model_O.size());
  state.counters["scene_points"] = static_cast<double>(f.scene.scene_W.size());
}

IcpParams ThirtyIterations() {
  IcpParams p;
  p.max_iterations = 30;
  p.translation_tolerance_m = 0.0;
  p.rotation_tolerance_rad = 0.0;
  p.relative_mse_tolerance = 0.0;
  return p;
}

void BM_Icp30PointToPoint(benchmark::State& state) { RunIcp(state, ThirtyIterations()); }
BENCHMARK(BM_Icp30PointToPoint)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPointUnboundedSearch(benchmark::State& state) {
  IcpParams p = ThirtyIterations();
  p.bound_search_by_last_match = false;
  RunIcp(state, p);
}
BENCHMARK(BM_Icp30PointToPointUnboundedSearch)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_IcpPointToPointDefaultConvergence(benchmark::State& state) { RunIcp(state, IcpParams{}); }
BENCHMARK(BM_IcpPointToPointDefaultConvergence)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
