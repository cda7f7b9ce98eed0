#include "clever/perception/localiser.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/crop_box.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/normal_estimation.h"
#include "clever/perception/table_removal.h"

namespace clever::perception {

void LocaliserParams::Validate() const {
  if (!(std::isfinite(roi_half_size_m) && roi_half_size_m > 0.0))
    throw InputError("localiser: roi_half_size_m = " + std::to_string(roi_half_size_m) +
                     " (expected > 0)");
  if (!(std::isfinite(search_radius_m) && search_radius_m >= 0.0))
    throw InputError("localiser: search_radius_m = " + std::to_string(search_radius_m) +
                     " (expected >= 0)");
  if (yaw_hypotheses < 1 || yaw_hypotheses > 360)
    throw InputError("localiser: yaw_hypotheses = " + std::to_string(yaw_hypotheses) +
                     " (expected 1 to 360)");
  if (!(std::isfinite(free_space_tolerance) && free_space_tolerance >= 0.0 &&
        free_space_tolerance <= 1.0))
    throw InputError("localiser: free_space_tolerance = " + std::to_string(free_space_tolerance) +
                     " (expected 0 to 1)");
  if (!(std::isfinite(max_above_model_fraction) && max_above_model_fraction >= 0.0 &&
        max_above_model_fraction <= 1.0))
    throw InputError("localiser: max_above_model_fraction = " +
                     std::to_string(max_above_model_fraction) + " (expected 0 to 1)");
  if (check_above_model && !icp.upright)
    throw InputError(
        "localiser: check_above_model needs an upright fit (the scan's z axis up; icp.upright)");
  above_model.Validate();
  free_space.Validate();
  clusters.Validate();
  icp.Validate();
  recognition.Validate();
}

namespace {

// The model points (frame O) whose normals face `viewpoint_S` with the model at X_SO.
PointCloud FacingViewpoint(const PointCloud& model_O, const Transform& X_SO,
                           const Eigen::Vector3d& viewpoint_S) {
  if (!model_O.has_normals()) return model_O;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < model_O.size(); ++i) {
    const Eigen::Vector3d p_S = X_SO * model_O.points()[i];
    const Eigen::Vector3d n_S = X_SO.R * model_O.normals()[i];
    if (n_S.dot(viewpoint_S - p_S) > 0.0) keep.push_back(i);
  }
  return model_O.Select(keep);
}

// The surface MSE, or the point-to-point MSE without normals.
double Cost(const Recognition& r) {
  return r.icp.surface_mse_m2 >= 0.0 ? r.icp.surface_mse_m2 : r.icp.mse_m2;
}

// With free space, at a position where a hypothesis is recognised (the object there is the
// model's): of the fits that only the MSE thresholds kept from being recognised, and the
// recognised ones, those with the fewest points in the free space (within `tolerance`), the one
// with the lowest cost. Its errors are reported; the recognition is the position's. None
// recognised there: nullopt.
std::optional<LocalisationHypothesis> ChooseByFreeSpace(
    const std::vector<LocalisationHypothesis>& here, double tolerance) {
  const bool recognised_here = std::any_of(
      here.begin(), here.end(), [](const auto& h) { return h.recognition.recognised(); });
  if (!recognised_here) return std::nullopt;
  auto fits = [](const LocalisationHypothesis& h) {
    const RecognitionStatus s = h.recognition.status;
    return h.free_space_fraction >= 0.0 &&
           (s == RecognitionStatus::kRecognised || s == RecognitionStatus::kMseAboveThreshold ||
            s == RecognitionStatus::kSurfaceMseAboveThreshold);
  };
  double fewest = 1.0;
  for (const auto& h : here)
    if (fits(h)) fewest = std::min(fewest, h.free_space_fraction);
  std::optional<LocalisationHypothesis> chosen;
  for (const auto& h : here) {
    if (!fits(h) || h.free_space_fraction > fewest + tolerance) continue;
    if (!chosen || Cost(h.recognition) < Cost(chosen->recognition)) chosen = h;
  }
  if (chosen) chosen->recognition.status = RecognitionStatus::kRecognised;
  return chosen;
}

}  // namespace

Localiser::Localiser(const LocaliserParams& params) : params_(params) { params_.Validate(); }

Localisation Localiser::Localise(const PointCloud& model_O, const PointCloud& scan,
                                 const Eigen::Vector3d& viewpoint_S,
                                 const Transform& X_SO_guess) const {
  Localisation out;
  out.recognition.icp.X_SM = X_SO_guess;
  if (model_O.size() < 10) {
    throw InputError("localiser: the model has " + std::to_string(model_O.size()) +
                     " points (expected at least 10)");
  }
  // The region of interest: a cube about the guess, axes of the scan's frame.
  CropBox roi;
  roi.min_B_m = X_SO_guess.p - Eigen::Vector3d::Constant(params_.roi_half_size_m);
  roi.max_B_m = X_SO_guess.p + Eigen::Vector3d::Constant(params_.roi_half_size_m);
  const PointCloud near = Crop(scan, roi);
  out.points_near = near.size();
  TableRemovalParams tp;
  tp.plane.viewpoint = viewpoint_S;
  Rng rng(params_.seed, "ransac");
  TableRemoval table = RemoveTablePlane(near, tp, rng);
  out.table_removed = table.removed;
  PointCloud scene = std::move(table.foreground);
  out.points_scene = scene.size();
  NormalEstimationParams np;
  np.viewpoint = viewpoint_S;
  if (scene.size() < static_cast<std::size_t>(np.k)) return out;  // nothing to align to
  {
    const KdTree normals_tree(scene);
    scene.SetNormals(EstimateNormals(scene, normals_tree, np));
  }
  const KdTree tree(scene);
  Icp icp(params_.icp);
  // The rays of the whole scan (the table and what lies beyond the region of interest included:
  // a ray that passed the object's place returned from there).
  std::optional<FreeSpace> free_space;
  if (params_.use_free_space) free_space.emplace(scan, viewpoint_S, params_.free_space);

  // Starting positions: the guess's, or the clusters' centroids near it, nearest first.
  std::vector<Eigen::Vector3d> positions;
  if (params_.search_radius_m <= 0.0) {
    positions.push_back(X_SO_guess.p);
  } else {
    std::vector<std::pair<double, Eigen::Vector3d>> near_guess;
    for (const auto& cluster : GridClusters(scene, params_.clusters)) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (std::size_t i : cluster) c += scene.points()[i];
      c /= static_cast<double>(cluster.size());
      const double d = (c - X_SO_guess.p).head<2>().norm();
      if (d <= params_.search_radius_m) near_guess.emplace_back(d, c);
    }
    std::stable_sort(near_guess.begin(), near_guess.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [d, c] : near_guess) positions.push_back(c);
  }
  out.positions = positions.size();
  Eigen::Vector3d centroid_O = Eigen::Vector3d::Zero();
  for (const auto& p : model_O.points()) centroid_O += p;
  centroid_O /= static_cast<double>(model_O.size());

  // Recognised first, then the lower surface MSE (the point-to-point MSE without normals). The
  // surface MSE does not count where the two scans' samples fall along the surface, which differs
  // from one heading to the next; measured on the teaching station's scans (docs/teaching.md) it
  // picked the heading nearest the truth where the point-to-point MSE picked a wrong one.
  auto better = [](const LocalisationHypothesis& ha,
                   const LocalisationHypothesis& hb) {  // a better than b
    const Recognition& a = ha.recognition;
    const Recognition& b = hb.recognition;
    if (a.recognised() != b.recognised()) return a.recognised();
    if (a.icp.usable() != b.icp.usable()) return a.icp.usable();
    return Cost(a) < Cost(b);
  };
  std::optional<LocalisationHypothesis> best_overall;
  for (std::size_t pi = 0; pi < positions.size(); ++pi) {
    const Eigen::Vector3d& c = positions[pi];
    std::optional<LocalisationHypothesis> best_here;
    std::vector<LocalisationHypothesis> here;
    for (int k = 0; k < params_.yaw_hypotheses; ++k) {
      Transform X = X_SO_guess;
      const double turn = 2.0 * kPi * k / params_.yaw_hypotheses;
      X.R = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_SO_guess.R;
      if (params_.search_radius_m > 0.0) {
        // The model's centroid over the cluster's, at the guess's height.
        const Eigen::Vector3d offset = X.R * centroid_O;
        X.p.head<2>() = c.head<2>() - offset.head<2>();
      }
      Recognition r;
      if (params_.visible_only) {
        const PointCloud seen = FacingViewpoint(model_O, X, viewpoint_S);
        if (seen.size() < 10) continue;
        const IcpResult first = icp.Align(tree, seen, X);
        const PointCloud seen_there =
            FacingViewpoint(model_O, first.usable() ? first.X_SM : X, viewpoint_S);
        r = seen_there.size() < 10
                ? Recognise(first, params_.recognition)
                : Recognise(icp.Align(tree, seen_there, first.usable() ? first.X_SM : X),
                            params_.recognition);
      } else {
        r = Recognise(icp.Align(tree, model_O, X), params_.recognition);
      }
      ++out.hypotheses;
      LocalisationHypothesis h;
      h.X_SO_start = X;
      h.recognition = r;
      h.position = pi;
      if (params_.check_above_model && r.icp.usable()) {
        h.above_model_fraction =
            ScoreAboveModel(model_O, r.icp.X_SM, scene, params_.above_model).fraction();
        // Above the model: not the model's object, whatever the errors (nor a candidate of the
        // choice by free space below, which takes fits that missed only an MSE threshold).
        if (h.above_model_fraction > params_.max_above_model_fraction)
          h.recognition.status = RecognitionStatus::kSceneAboveModel;
      }
      if (free_space && r.icp.usable())
        h.free_space_fraction = free_space->Score(model_O, r.icp.X_SM).fraction();
      out.tried.push_back(h);
      here.push_back(h);
      if (!best_here || better(h, *best_here)) best_here = h;
    }
    if (!best_here) continue;
    if (free_space) {
      if (auto chosen = ChooseByFreeSpace(here, params_.free_space_tolerance)) best_here = chosen;
    }
    if (!best_overall || better(*best_here, *best_overall)) best_overall = *best_here;
    if (best_here->recognition.recognised()) {
      best_overall = *best_here;
      break;  // the nearest position with a recognised hypothesis
    }
  }
  if (best_overall) {
    out.recognition = best_overall->recognition;
    out.free_space_fraction = best_overall->free_space_fraction;
    out.above_model_fraction = best_overall->above_model_fraction;
  }
  return out;
}

}  // namespace clever::perception
