#include "localise_command.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/number_list.h"
#include "clever/perception/cloud_file.h"
#include "clever/perception/localiser.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/recognition.h"
#include "scan_viewpoint.h"

namespace clever::cli {
namespace {

constexpr double kDeg = kPi / 180.0;

Transform ParseGuess(const std::string& text) {
  const std::string expected = " (expected x,y,z,yaw: metres and degrees in the scan's frame)";
  const std::vector<double> v = ParseNumberList(text, 4, "--guess", expected);
  Transform X;
  X.p = Eigen::Vector3d(v[0], v[1], v[2]);
  X.R = Eigen::AngleAxisd(v[3] * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

Command AddLocaliseCommand(CLI::App* app) {
  auto o = std::make_shared<LocaliseOptions>();
  auto* cmd = app->add_subcommand(
      "localise",
      "recognise and localise a model in a scan by ICP from an initial guess (exit 0 recognised, "
      "1 not recognised, 2 bad input)");
  cmd->add_option("MODEL", o->model, "model cloud (.ply or .pcd, from model-from-scan)")
      ->required();
  cmd->add_option("SCAN", o->scan, "scan cloud (.ply or .pcd)")->required();
  cmd->add_option("--guess", o->guess, "initial pose of the model frame: x,y,z,yaw (m, deg)")
      ->required();
  cmd->add_option("--threshold", o->threshold_m2,
                  "recognised when the point-to-point MSE of the kept matches is at most this, m^2 "
                  "(default 3e-5, for 5 mm range noise)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--surface-threshold", o->surface_threshold_m2,
                  "... and their surface (point-to-plane) MSE at most this, m^2 (default 9e-6)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-inliers", o->min_inliers, "minimum inlier fraction (default 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--roi", o->roi_half_size_m,
                  "half side of the cube of the scan kept around the guess, m (default 0.25)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "seed of RANSAC (default 1)");
  cmd->add_option("--metric", o->metric, "ICP metric (default point-to-plane)")
      ->check(CLI::IsMember({"point-to-plane", "point-to-point"}));
  cmd->add_option("--max-iterations", o->max_iterations, "ICP iterations at most (default 60)")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag(
      "--six-dof", o->six_dof,
      "fit all six degrees of freedom (default: upright, x y z yaw, as an object standing "
      "on the table)");
  cmd->add_option("--search-radius", o->search_radius_m,
                  "start ICP at each object (foreground cluster) within this of the guess in x, y, "
                  "m (default 0: at the guess only)")
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--yaw-hypotheses", o->yaw_hypotheses,
                  "headings tried at each start, spread over a turn (default 1)")
      ->check(CLI::Range(1, 72));
  cmd->add_flag("--visible-only", o->visible_only,
                "align only the model points whose normals face the scanner");
  cmd->add_flag("--keep-height", o->keep_height,
                "keep the guess's height (upright only): fit x, y and yaw");
  cmd->add_option("--free-space", o->free_space,
                  "count each hypothesis's model points in the scan's free space (the scanner at "
                  "the mean of its first and last line's positions); the pose is chosen among the "
                  "fits with at most this fraction more than the fewest (perception/localiser.h)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--above-model", o->above_model,
                  "not recognised when more than this fraction of the scan's points over the model "
                  "at the pose found rise above its top (an object of its shape but taller; "
                  "upright only, perception/above_model.h)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--list-hypotheses", o->list_hypotheses,
                "print every ICP run of the search: start, pose found, errors, free space");
  return {cmd, [o] { return RunLocalise(*o); }};
}

int RunLocalise(const LocaliseOptions& o) {
  const Transform X_SO_guess = ParseGuess(o.guess);
  perception::RecognitionParams rp;
  if (o.threshold_m2 > 0.0) rp.max_mse_m2 = o.threshold_m2;
  if (o.surface_threshold_m2 > 0.0) rp.max_surface_mse_m2 = o.surface_threshold_m2;
  if (o.min_inliers > 0.0) rp.min_inlier_fraction = o.min_inliers;
  rp.Validate();
  const perception::PointCloud model_O = perception::ReadCloudFile(o.model);
  if (model_O.size() < 10) {
    throw InputError(o.model + ": " + std::to_string(model_O.size()) +
                     " points (expected at least 10 for a model)");
  }
  const perception::PointCloud scan = perception::ReadCloudFile(o.scan);
  const Eigen::Vector3d viewpoint =
      o.free_space >= 0.0 ? ScanViewpointMid(o.scan) : ScanViewpoint(o.scan);

  perception::LocaliserParams lp;
  lp.roi_half_size_m = o.roi_half_size_m;
  lp.icp.metric = o.metric == "point-to-point" ? perception::IcpMetric::kPointToPoint
                                               : perception::IcpMetric::kPointToPlane;
  lp.icp.max_iterations = o.max_iterations;
  lp.icp.upright = !o.six_dof;
  lp.recognition = rp;
  lp.seed = o.seed;
  lp.search_radius_m = o.search_radius_m;
  lp.yaw_hypotheses = o.yaw_hypotheses;
  lp.visible_only = o.visible_only;
  lp.icp.keep_height = o.keep_height;
  lp.use_free_space = o.free_space >= 0.0;
  if (lp.use_free_space) lp.free_space_tolerance = o.free_space;
  lp.check_above_model = o.above_model >= 0.0;
  if (lp.check_above_model) lp.max_above_model_fraction = o.above_model;
  if (lp.check_above_model && o.six_dof) throw InputError("--above-model: only without --six-dof");
  if (o.keep_height && o.six_dof) throw InputError("--keep-height: only without --six-dof");
  const perception::Localisation loc =
      perception::Localiser(lp).Localise(model_O, scan, viewpoint, X_SO_guess);
  if (loc.points_scene < static_cast<std::size_t>(perception::NormalEstimationParams{}.k)) {
    std::cout << "localise " << o.model << " in " << o.scan << ": " << loc.points_scene
              << " scan points near the guess\nrecognised: no (nothing to align to)\n";
    return 1;
  }
  const perception::IcpResult& r = loc.recognition.icp;
  const perception::Recognition& rec = loc.recognition;
  const perception::IcpParams& ip = lp.icp;
  const Eigen::Vector3d ypr = r.X_SM.R.eulerAngles(2, 1, 0);
  std::printf("localise %s in %s: %zu scan points near the guess, %zu after the table plane (%s)\n",
              o.model.c_str(), o.scan.c_str(), loc.points_near, loc.points_scene,
              loc.table_removed ? "removed" : "none found");
  std::printf("icp: %s, %s, %s after %d iterations, %d matches\n", o.metric.c_str(),
              ip.upright ? "upright" : "six dof", perception::ToString(r.status), r.iterations,
              r.correspondences);
  std::printf("pose X_SO: p = %.5f %.5f %.5f m, yaw pitch roll = %.3f %.3f %.3f deg\n",
              r.X_SM.p.x(), r.X_SM.p.y(), r.X_SM.p.z(), ypr[0] / kDeg, ypr[1] / kDeg,
              ypr[2] / kDeg);
  const Eigen::Quaterniond q(r.X_SM.R);
  std::printf("quat_wxyz: %.9f %.9f %.9f %.9f\n", q.w(), q.x(), q.y(), q.z());
  std::printf("mse: %.4g m^2 (threshold %.4g)\nsurface mse: %.4g m^2 (threshold %.4g)\n", r.mse_m2,
              rp.max_mse_m2, r.surface_mse_m2, rp.max_surface_mse_m2);
  std::printf("inlier fraction: %.3f (minimum %.3f)\n", r.inlier_fraction, rp.min_inlier_fraction);
  if (lp.search_radius_m > 0.0 || lp.yaw_hypotheses > 1)
    std::printf("hypotheses: %d alignments from %zu starting positions\n", loc.hypotheses,
                loc.positions);
  if (loc.free_space_fraction >= 0.0)
    std::printf("free space: %.4f of the model's points (tolerance %.4f)\n",
                loc.free_space_fraction, lp.free_space_tolerance);
  if (loc.above_model_fraction >= 0.0)
    std::printf("above the model: %.4f of the scan's points over it (at most %.4f)\n",
                loc.above_model_fraction, lp.max_above_model_fraction);
  if (o.list_hypotheses) {
    for (const perception::LocalisationHypothesis& h : loc.tried) {
      const perception::IcpResult& hr = h.recognition.icp;
      std::printf(
          "hypothesis: position %zu start yaw %.2f deg -> p = %.5f %.5f m yaw %.2f deg, mse %.4g, "
          "surface mse %.4g, inliers %.3f, free space %.4f, above %.4f, %s\n",
          h.position, YawOf(h.X_SO_start.R) / kDeg, hr.X_SM.p.x(), hr.X_SM.p.y(),
          YawOf(hr.X_SM.R) / kDeg, hr.mse_m2, hr.surface_mse_m2, hr.inlier_fraction,
          h.free_space_fraction, h.above_model_fraction,
          perception::ToString(h.recognition.status));
    }
  }
  std::printf("recognised: %s (%s)\n", rec.recognised() ? "yes" : "no",
              perception::ToString(rec.status));
  return rec.recognised() ? 0 : 1;
}

}  // namespace clever::cli
