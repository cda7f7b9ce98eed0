#pragma once
/// Recognition and localisation of an object model in a scan (paper section 5): the scan cut to a
/// cube about the initial guess, the table's level plane removed, normals facing the scanner, ICP
/// of the model from the guess, then the two mean square errors decide whether the object there is
/// the model's (recognition.h). The guess is where the robot expects the object: a taught pose, a
/// world model's place, an operator's hint; which of several similar objects is found depends on
/// it (the paper's Figure 11). MuJoCo-free: clouds in, a pose out.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "clever/core/types.h"
#include "clever/perception/above_model.h"
#include "clever/perception/free_space.h"
#include "clever/perception/grid_clusters.h"
#include "clever/perception/icp.h"
#include "clever/perception/point_cloud.h"
#include "clever/perception/recognition.h"

namespace clever::perception {

/// The defaults are those of `clever localise`: point-to-plane, upright (x, y, z, yaw), at most
/// 60 iterations, a 0.25 m cube.
struct LocaliserParams {
  LocaliserParams() {
    icp.metric = IcpMetric::kPointToPlane;
    icp.max_iterations = 60;
    icp.upright = true;
  }
  double roi_half_size_m = 0.25;  ///< half side of the cube kept about the guess
  /// Starting poses for ICP (ICP alone finds the object only from within a few centimetres and
  /// tens of degrees): without a search (0) the guess's position; with one, the centroids of the
  /// foreground's clusters (objects apart from each other) within this distance of the guess in
  /// x and y, nearest first, the model's centroid put on each ...
  double search_radius_m = 0.0;
  GridClusterParams clusters;
  /// ... and at each position this many headings spread evenly over a turn from the guess's
  /// (1: the guess's only). The nearest position with a hypothesis that is recognised wins, the
  /// one of its hypotheses with the lowest surface MSE (point-to-point without normals); none
  /// recognised: the lowest of all.
  int yaw_hypotheses = 1;
  /// A model cut from one scan holds the object's side that faced that scanner. Turned, part of
  /// it faces away from this scan's scanner and cannot be matched. With this set, each hypothesis
  /// aligns only the model points whose normals face the scanner at its starting pose, then once
  /// more those facing it at the pose found (the recognition's errors are of that second set).
  bool visible_only = false;
  /// A hypothesis may fit the surface the scan saw and still put model points where the scan saw
  /// through (free_space.h): a cup's half-shell model fits the cup's wall at many headings, only
  /// its handle decides, and a handle turned into the free space beside or in front of the cup is
  /// wrong. With this set, each hypothesis's model points (all of them, of either side) in the
  /// scan's free space are counted at the pose found. At a position where a hypothesis is
  /// recognised the object is recognised, and its pose is chosen among the fits that are
  /// recognised or failed only an MSE threshold (not the inliers): of those with the fewest points
  /// in the free space (up to free_space_tolerance more), the lowest cost. The errors reported are
  /// that fit's (they may exceed a threshold that another hypothesis of the position met).
  bool use_free_space = false;
  FreeSpaceParams free_space;
  double free_space_tolerance = 0.01;
  /// An object of the model's shape but taller (a larger cup) fits the model about as well as the
  /// model's own object: the errors count the model's points, not the scene's. With this set, a
  /// hypothesis the errors recognise is not recognised (kSceneAboveModel) when more than
  /// max_above_model_fraction of the scene's points over the model at the pose found rise above
  /// its top (above_model.h; upright fits only: the scan's z is up).
  bool check_above_model = false;
  AboveModelParams above_model;
  double max_above_model_fraction = 0.05;
  IcpParams icp;
  RecognitionParams recognition;
  std::uint64_t seed = 1;  ///< RANSAC's (the table plane)
  /// clever::InputError naming the field.
  void Validate() const;
};

/// One ICP run of the search: where it started and what it found.
struct LocalisationHypothesis {
  Transform X_SO_start;
  Recognition recognition;
  double free_space_fraction = -1.0;   ///< -1: not computed (use_free_space off)
  double above_model_fraction = -1.0;  ///< -1: not computed (check_above_model off)
  std::size_t position = 0;            ///< index of the starting position
};

struct Localisation {
  Recognition recognition;  ///< its icp.X_SM is the model frame's pose in the scan's frame
  double free_space_fraction = -1.0;          ///< the chosen hypothesis's (-1: not computed)
  double above_model_fraction = -1.0;         ///< the chosen hypothesis's (-1: not computed)
  std::vector<LocalisationHypothesis> tried;  ///< every ICP run, in the order made
  std::size_t points_near = 0;                ///< scan points in the cube
  std::size_t points_scene = 0;               ///< ... after the table plane
  bool table_removed = false;
  int hypotheses = 0;         ///< ICP runs made
  std::size_t positions = 0;  ///< starting positions tried (clusters, or the guess's)
  [[nodiscard]] bool recognised() const { return recognition.recognised(); }
  [[nodiscard]] const Transform& X_SO() const { return recognition.icp.X_SM; }
};

class Localiser {
 public:
  /// Validates `params` (clever::InputError).
  explicit Localiser(const LocaliserParams& params);

  /// The model (frame O) in `scan` (frame S) from the guess X_SO_guess; `viewpoint_S` is the
  /// scanner's position. Too few points near the guess: not recognised (kAlignmentFailed), the
  /// guess returned as the pose.
  [[nodiscard]] Localisation Localise(const PointCloud& model_O, const PointCloud& scan,
                                      const Eigen::Vector3d& viewpoint_S,
                                      const Transform& X_SO_guess) const;

  [[nodiscard]] const LocaliserParams& params() const { return params_; }

 private:
  LocaliserParams params_;
};

}  // namespace clever::perception
