// ICP of a 2,000-point cup model against a 30,000-point scene (a table with three cups, scanner
// range noise 5 mm at 1 sigma as the SICK LMS200 data sheet gives), single thread, 30
// correspondence searches per alignment, from initial guesses 3 cm and 15 degrees off the middle
// cup's true pose (eight directions, one per call).
//   build/bench/icp_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counters: max_err_mm / max_err_deg over the eight starts of the last pass through them.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "clever/core/rng.h"
#include "clever/perception/icp.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/plane_segmentation.h"
#include "clever/perception/pose_error.h"
#include "clever/perception/synthetic_shapes.h"

namespace {

using namespace clever::perception;  // NOLINT(build/namespaces): a benchmark file
using clever::Transform;

constexpr double kDeg = clever::kPi / 180.0;

void AttachNormals(PointCloud* cloud, const Eigen::Vector3d& viewpoint) {
  const KdTree tree(*cloud);
  NormalEstimationParams np;
  np.k = 20;
  np.viewpoint = viewpoint;
  cloud->SetNormals(EstimateNormals(*cloud, tree, np));
}

// The scene of tests/perception/cup_scene.h (seed 1): the full scan (about 30,000 points, table
// included) and its foreground (table plane removed by RANSAC), both with PCA normals; the model
// cut from a scan of the middle cup above the table.
struct Fixture {
  TableScene scene;
  PointCloud foreground_W;
  PointCloud model_O;
  std::vector<Transform> starts;
};

const Fixture& GetFixture() {
  static const Fixture f = [] {
    Fixture out;
    clever::Rng rng(1, "cup_scene");
    TableSceneParams params;
    params.density_per_m2 = 4.75e4;  // about 30,000 points in view
    out.scene = MakeTableScene(params, CupShape{},
                               {{-0.25, 0.05, -1.0}, {0.0, 0.0, -1.2}, {0.25, -0.05, -1.6}}, rng);
    PlaneSegmentationParams pp;
    pp.viewpoint = params.p_scanner_W;
    clever::Rng ransac(1, "ransac");
    out.foreground_W =
        out.scene.scene_W.Select(SegmentPlane(out.scene.scene_W, pp, ransac).outliers);
    AttachNormals(&out.scene.scene_W, params.p_scanner_W);
    AttachNormals(&out.foreground_W, params.p_scanner_W);
    const Transform& X_WO = out.scene.X_WO[1];
    out.model_O = ScanModel(CupShape{}, X_WO, params.p_scanner_W, params.range_sigma_m,
                            pp.distance_threshold_m, 2000, rng);
    AttachNormals(&out.model_O, X_WO.inverse() * params.p_scanner_W);
    const Eigen::Vector3d dirs[8] = {{1, 0, 0}, {0, 1, 0},  {-1, 0, 0}, {0, -1, 0},
                                     {1, 1, 0}, {1, -1, 1}, {-1, 1, 1}, {-1, -1, -1}};
    const Eigen::Vector3d axes[8] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},  {0, 1, 0},
                                     {1, 1, 1}, {0, 1, 1},  {1, 0, -1}, {-1, 1, 0}};
    for (int i = 0; i < 8; ++i) {
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(15.0 * kDeg, axes[i].normalized()).toRotationMatrix();
      out.starts.push_back({R * X_WO.R, X_WO.p + 0.03 * dirs[i].normalized()});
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

// The scene's tree with each point's 16 nearest neighbours listed (KdTree::NearestWithinNear).
void BM_KdTreeBuild30kWithNeighbourLists(benchmark::State& state) {
  const Fixture& f = GetFixture();
  KdTree::Params tp;
  tp.neighbour_list_size = 16;
  for (auto _ : state) {
    KdTree tree(f.scene.scene_W, tp);
    benchmark::DoNotOptimize(tree);
  }
}
BENCHMARK(BM_KdTreeBuild30kWithNeighbourLists)->Unit(benchmark::kMillisecond);

// 30 correspondence searches every call (convergence criteria off).
void RunIcp(benchmark::State& state, IcpParams params, bool foreground, int neighbour_lists = 0) {
  const Fixture& f = GetFixture();
  KdTree::Params tp;
  tp.leaf_max_size = static_cast<int>(state.range(0));
  tp.neighbour_list_size = neighbour_lists;
  const PointCloud& scene = foreground ? f.foreground_W : f.scene.scene_W;
  const KdTree tree(scene, tp);
  PointCloud model = f.model_O;
  if (params.metric == IcpMetric::kPointToPoint) model = PointCloud("O", f.model_O.points());
  Icp icp(params);
  std::size_t k = 0;
  double max_err_m = 0.0;
  double max_err_rad = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    const IcpResult r = icp.Align(tree, model, f.starts[k % f.starts.size()]);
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
  state.counters["model_points"] = static_cast<double>(model.size());
  state.counters["scene_points"] = static_cast<double>(scene.size());
}

IcpParams ThirtyIterations(IcpMetric metric) {
  IcpParams p;
  p.metric = metric;
  p.max_iterations = 30;
  p.translation_tolerance_m = 0.0;
  p.rotation_tolerance_rad = 0.0;
  p.relative_mse_tolerance = 0.0;
  return p;
}

// The speed case: 2,000 model points against the 30,000-point scan.
void BM_Icp30PointToPointFullScan(benchmark::State& state) {
  RunIcp(state, ThirtyIterations(IcpMetric::kPointToPoint), false);
}
BENCHMARK(BM_Icp30PointToPointFullScan)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPointFullScanUnboundedSearch(benchmark::State& state) {
  IcpParams p = ThirtyIterations(IcpMetric::kPointToPoint);
  p.bound_search_by_last_match = false;
  RunIcp(state, p, false);
}
BENCHMARK(BM_Icp30PointToPointFullScanUnboundedSearch)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPlaneFullScan(benchmark::State& state) {
  RunIcp(state, ThirtyIterations(IcpMetric::kPointToPlane), false);
}
BENCHMARK(BM_Icp30PointToPlaneFullScan)->Arg(10)->Unit(benchmark::kMillisecond);

// The accurate pipeline: point-to-plane against the foreground (table plane removed).
void BM_Icp30PointToPlaneForeground(benchmark::State& state) {
  RunIcp(state, ThirtyIterations(IcpMetric::kPointToPlane), true);
}
BENCHMARK(BM_Icp30PointToPlaneForeground)->Arg(10)->Unit(benchmark::kMillisecond);

// Approximate search: eps = range(1) / 10 (squared-distance factor 1 + eps).
void BM_Icp30PointToPlaneFullScanApproximate(benchmark::State& state) {
  IcpParams p = ThirtyIterations(IcpMetric::kPointToPlane);
  p.search_eps = static_cast<double>(state.range(1)) / 10.0;
  RunIcp(state, p, false);
}
BENCHMARK(BM_Icp30PointToPlaneFullScanApproximate)
    ->Args({10, 5})
    ->Args({10, 10})
    ->Args({10, 20})
    ->Unit(benchmark::kMillisecond);

// Coarse to fine: the first range(1) of the 30 searches with every 4th model point (500 points);
// 15 is the schedule tests/perception/icp_test.cc holds to 5 mm / 2 deg.
IcpParams CoarseToFine(IcpMetric metric, int coarse_iterations) {
  IcpParams p = ThirtyIterations(metric);
  p.coarse_iterations = coarse_iterations;
  p.coarse_stride = 4;
  return p;
}

void BM_Icp30PointToPlaneFullScanCoarseToFine(benchmark::State& state) {
  RunIcp(state, CoarseToFine(IcpMetric::kPointToPlane, static_cast<int>(state.range(1))), false);
}
BENCHMARK(BM_Icp30PointToPlaneFullScanCoarseToFine)
    ->Args({10, 15})
    ->Args({10, 20})
    ->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPointFullScanCoarseToFine(benchmark::State& state) {
  RunIcp(state, CoarseToFine(IcpMetric::kPointToPoint, static_cast<int>(state.range(1))), false);
}
BENCHMARK(BM_Icp30PointToPointFullScanCoarseToFine)->Args({10, 15})->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPlaneForegroundCoarseToFine(benchmark::State& state) {
  RunIcp(state, CoarseToFine(IcpMetric::kPointToPlane, static_cast<int>(state.range(1))), true);
}
BENCHMARK(BM_Icp30PointToPlaneForegroundCoarseToFine)
    ->Args({10, 15})
    ->Args({10, 20})
    ->Unit(benchmark::kMillisecond);

// Exact searches that start from the last match's neighbour list (16 neighbours).
void BM_Icp30PointToPlaneFullScanNeighbourLists(benchmark::State& state) {
  RunIcp(state, ThirtyIterations(IcpMetric::kPointToPlane), false, 16);
}
BENCHMARK(BM_Icp30PointToPlaneFullScanNeighbourLists)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPointFullScanNeighbourLists(benchmark::State& state) {
  RunIcp(state, ThirtyIterations(IcpMetric::kPointToPoint), false, 16);
}
BENCHMARK(BM_Icp30PointToPointFullScanNeighbourLists)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPlaneForegroundNeighbourLists(benchmark::State& state) {
  RunIcp(state, ThirtyIterations(IcpMetric::kPointToPlane), true, 16);
}
BENCHMARK(BM_Icp30PointToPlaneForegroundNeighbourLists)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_Icp30PointToPlaneFullScanCoarseToFineNeighbourLists(benchmark::State& state) {
  RunIcp(state, CoarseToFine(IcpMetric::kPointToPlane, 15), false, 16);
}
BENCHMARK(BM_Icp30PointToPlaneFullScanCoarseToFineNeighbourLists)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);

void BM_SegmentPlaneAndNormals30k(benchmark::State& state) {
  const Fixture& f = GetFixture();
  for (auto _ : state) {
    clever::Rng ransac(1, "ransac");
    PlaneSegmentationParams pp;
    PointCloud fg = f.scene.scene_W.Select(SegmentPlane(f.scene.scene_W, pp, ransac).outliers);
    AttachNormals(&fg, f.scene.p_scanner_W);
    benchmark::DoNotOptimize(fg);
  }
}
BENCHMARK(BM_SegmentPlaneAndNormals30k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
