#pragma once
/// Iterative closest point: registers a model cloud (frame M, e.g. an object's model frame O) to a
/// scene searched through a KdTree (frame S, e.g. W or P), giving X_SM with p_S = X_SM * p_M.
///
/// Each iteration k finds, for every model point at the current X_SM, its nearest scene point
/// within max_correspondence_distance_m (rejected when both clouds have normals and they disagree
/// by more than max_normal_angle_rad); keeps the best `trim_fraction` of the model's points
/// (trimmed ICP: the closest matches, at most as many as were found); reports the mean square
/// distance of the kept matches; checks convergence; and then solves for X_SM: in closed form by
/// SVD (point-to-point, Umeyama without scale) or by one Gauss-Newton step on the distances to the
/// scene's tangent planes (point-to-plane, needs scene normals). The transform and MSE reported
/// belong together: the MSE is measured at the returned transform, and is always the point-to-point
/// one, whatever the metric, so recognition thresholds do not depend on it.
///
/// Per-call code: statuses, no exceptions, and no allocation once the buffers have grown to the
/// model's size (one Icp object per thread, reused). The model's points are searched in Morton
/// (Z-curve) order, which keeps consecutive kd-tree descents in cache; results do not depend on it
/// beyond round-off and the order of equally distant matches.
#include <cstdint>
#include <vector>

#include "clever/core/types.h"
#include "clever/perception/kd_tree.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

enum class IcpMetric { kPointToPoint, kPointToPlane };

enum class IcpStatus {
  kConverged,              ///< a convergence criterion held
  kMaxIterations,          ///< ran max_iterations searches; the last transform is returned
  kTooFewCorrespondences,  ///< fewer than min_correspondences matches within the distance
  kDegenerate,             ///< the matches do not fix all six degrees of freedom
  kInvalidInput,           ///< empty model, or point-to-plane on a scene without normals
};

const char* ToString(IcpStatus status);

struct IcpParams {
  IcpMetric metric = IcpMetric::kPointToPoint;
  /// Correspondence searches at most (the last one measures the final transform).
  int max_iterations = 30;
  /// Matches farther than this are not correspondences.
  double max_correspondence_distance_m = 0.05;
  /// Keep at most this fraction of the model's points, the closest matches (the expected overlap).
  double trim_fraction = 0.9;
  int min_correspondences = 10;
  /// Converged when the transform changed by less than both of these since the last iteration ...
  double translation_tolerance_m = 1e-6;
  double rotation_tolerance_rad = 1e-6;
  /// ... or when the MSE changed by at most this fraction of itself. Zero tolerances disable
  /// the criteria (every alignment then runs max_iterations).
  double relative_mse_tolerance = 1e-6;
  /// When both model and scene have normals: a match whose normals differ by more than this angle
  /// (either sign) is rejected, so a wall is not pulled onto the table it stands on. Pi disables
  /// it.
  double max_normal_angle_rad = 0.7853981633974483;
  /// Bound each search by the distance to the point's previous match (exact: the nearest point is
  /// never farther), which prunes most of the tree once the alignment settles; on a scene tree
  /// built with neighbour lists (KdTree::Params::neighbour_list_size) the search then starts from
  /// the previous match's list and skips the tree whenever that is exact
  /// (KdTree::NearestWithinNear).
  bool bound_search_by_last_match = true;
  /// Approximate search (KdTree::NearestWithin's eps): a match may be up to (1 + eps) times
  /// farther, in squared distance, than the nearest point. 0 is exact.
  double search_eps = 0.0;
  /// Coarse to fine: the first `coarse_iterations` searches use every `coarse_stride`-th model
  /// point only (in a space-filling-curve order, so the subset is spread over the model); the
  /// rest use all of them. Convergence is checked in the fine iterations only. 0 disables it.
  int coarse_iterations = 0;
  int coarse_stride = 4;
  /// Objects standing on a level support: the fit changes the model's pose by rotations about the
  /// scene frame's z axis only (four degrees of freedom: x, y, z, yaw), so the tilt of the initial
  /// guess is kept. For a scene frame with z up (W, P) and a model cut the same way up.
  bool upright = false;
  /// With `upright`: the height is kept too (x, y, yaw only), for an object on a support of known
  /// height (the guess's), where the visible part alone would let it slide up or down its walls.
  bool keep_height = false;

  /// clever::InputError naming the field and its bounds.
  void Validate() const;
};

struct IcpResult {
  IcpStatus status = IcpStatus::kInvalidInput;
  Transform X_SM;
  double mse_m2 = 0.0;  ///< mean square distance of the kept matches at X_SM
  /// Mean square distance of the kept matches at X_SM along the scene's normal at the match (the
  /// point-to-plane residual), or -1 when the scene has no normals. Unlike mse_m2 it does not count
  /// how far apart the two clouds' samples lie along the surface, which depends on where the scan
  /// lines fall rather than on the shape.
  double surface_mse_m2 = -1.0;
  double inlier_fraction = 0.0;  ///< kept matches / model points
  int correspondences = 0;       ///< kept matches
  int iterations = 0;            ///< correspondence searches made
  /// Converged or ran out of iterations: the transform and MSE are meaningful.
  [[nodiscard]] bool usable() const {
    return status == IcpStatus::kConverged || status == IcpStatus::kMaxIterations;
  }
};

class Icp {
 public:
  /// Validates `params` (clever::InputError).
  explicit Icp(const IcpParams& params);

  [[nodiscard]] const IcpParams& params() const { return params_; }

  /// Aligns `model` (frame M) to `scene` from the initial guess X_SM_init.
  [[nodiscard]] IcpResult Align(const KdTree& scene, const PointCloud& model,
                                const Transform& X_SM_init);

 private:
  struct Match {
    float dist2_m2;
    std::uint32_t model;
    std::uint32_t scene;
  };

  // Finds the matches at X_SM of every `stride`-th model point into matches_; returns the number
  // found.
  std::size_t FindMatches(const KdTree& scene, const Transform& X_SM, std::size_t stride);
  // Fills model_f_, model_normals_f_ and model_index_ in Morton order of the model's points, so
  // that consecutive searches walk nearby parts of the tree (cache locality).
  void LoadModel(const PointCloud& model);
  [[nodiscard]] bool SolvePointToPoint(const KdTree& scene, const PointCloud& model,
                                       std::size_t kept, Transform* X_SM) const;
  // The mean square point-to-plane residual of the first `kept` matches at X_SM.
  [[nodiscard]] double SurfaceMse(const KdTree& scene, const PointCloud& model,
                                  const Transform& X_SM, std::size_t kept) const;
  [[nodiscard]] bool SolvePointToPlane(const KdTree& scene, const PointCloud& model,
                                       std::size_t kept, Transform* X_SM) const;

  IcpParams params_;
  std::vector<Eigen::Vector3f> model_f_;          // in Morton order
  std::vector<Eigen::Vector3f> model_normals_f_;  // in Morton order, when the model has normals
  std::vector<std::uint32_t> model_index_;        // Morton position -> model index
  std::vector<std::uint64_t> morton_keys_;        // (code << 32) | index, sorted
  std::vector<Match> matches_;
  std::vector<std::uint32_t> last_match_;  // per Morton position; kNoMatch when none
};

}  // namespace clever::perception
