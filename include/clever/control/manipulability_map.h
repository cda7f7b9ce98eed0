#pragma once
/// A map of the arm's manipulability over a horizontal grid in P, to choose the preferred point
/// `P r_pref` of section 4.3 (equation 9).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "clever/control/dls_ik.h"
#include "clever/control/serial_chain.h"

namespace clever::control {

class ManipulabilityMap {
 public:
  struct Params {
    double x_min_m = 0.0;
    double x_max_m = 1.0;
    double y_min_m = -0.8;
    double y_max_m = 0.8;
    double step_m = 0.05;
    double z_m = 0.8;                                        ///< tool height in P.
    Eigen::Matrix3d A_tool_P = Eigen::Matrix3d::Identity();  ///< fixed tool orientation in P.
    /// IK used per cell: its task weights say which axes of the pose (x, y, z, ω) are reached. A
    /// large per-call step suits an offline map; each start gets up to `ik_calls_per_cell` calls.
    DlsIk::Params ik = [] {
      DlsIk::Params p;
      p.max_joint_step_rad = kPi;
      return p;
    }();
    /// Rows of the Jacobian the manipulability is measured on (x, y, z, ω_x, ω_y, ω_z); empty:
    /// the IK's task rows (weight > 0). E.g. the full pose held by the IK, the planar rows counted.
    std::optional<std::array<bool, 6>> manipulability_rows;
    int ik_calls_per_cell = 10;
    /// Extra IK starts per cell, tried only when no other start reached the cell: joint vectors
    /// drawn uniformly within the limits from a generator seeded with `restart_seed` and the
    /// cell's index (the same seed gives the same map, bit for bit).
    int random_restarts = 4;
    std::uint64_t restart_seed = 1;
    /// Sweeps over the grid after the first that retry each unreachable cell next to a newly
    /// reached one from its neighbours' solutions (fills holes left by local minima, from any
    /// side); stops early once a sweep reaches nothing new.
    int max_repair_sweeps = 8;
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  struct Cell {
    double x_m = 0.0;
    double y_m = 0.0;
    bool reachable = false;
    /// sqrt(det(J Jᵀ)) over the manipulability rows; 0 where unreachable.
    double manipulability = 0.0;
    Eigen::VectorXd q;  ///< the IK solution (empty where unreachable).
  };

  struct Map {
    int nx = 0;
    int ny = 0;
    double step_m = 0.0;
    std::vector<Cell> cells;  ///< index ix + nx * iy; x_m = x_min + ix step, y_m = y_min + iy step.
    [[nodiscard]] const Cell& at(int ix, int iy) const {
      return cells[static_cast<std::size_t>(ix + nx * iy)];
    }
  };

  /// Validates `params` against `chain` (throws InputError).
  ManipulabilityMap(const SerialChain& chain, const Params& params);

  /// Solves IK for every cell at the pose (x, y, z_m, A_tool_P) and records the manipulability.
  /// Each cell is started from `q_home` and from the solutions of its already solved neighbours;
  /// if none of these reaches it, from `q_home` with the first joint turned by ±90°/180° and its
  /// mirror (-q_home), then from the random restarts. Of the starts that reach the cell (within
  /// the IK's tolerances) the one nearest `q_home` (Euclidean in joint space) is kept, ties to the
  /// first start: the runtime IK is warm-started from home and pulled toward it in its null space,
  /// so that is the branch the arm actually uses there (the highest-manipulability branch may be
  /// one it never reaches). Repair sweeps then retry the unreachable cells from their neighbours'
  /// solutions, including the neighbours solved after them.
  /// Cells beyond the chain's reach bound are not tried. Deterministic. Throws
  /// std::invalid_argument when q_home has the wrong size.
  [[nodiscard]] Map Compute(const Eigen::VectorXd& q_home) const;

  struct ProposalParams {
    /// Smallest x proposed. The platform controller's Φ has det Φ = r_pref_x: a sideways velocity
    /// v of the preferred point needs the turn rate v / r_pref_x, and the gain on a sideways error
    /// grows as 1 / r_pref_x. r_pref_x >= v_lin_max / v_rot_max (0.3 / 0.6 = 0.5 m on this
    /// platform) lets the point move sideways at the platform's speed limit within its turn limit.
    double x_min_m = 0.5;
    /// Margin: a cell qualifies only if every grid cell within this distance of it lies inside the
    /// grid and is reachable. Its score is the smallest manipulability among them.
    double margin_radius_m = 0.15;
    /// Only cells on the platform's axis (|y| <= step / 2), as the scenarios' r_pref_P_m.
    bool on_axis_only = false;
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  struct Proposal {
    Cell cell;
    int ix = 0;
    int iy = 0;
    double margin_manipulability = 0.0;  ///< min manipulability within margin_radius_m (the score).
  };

  /// The preferred point: among the reachable cells with x_m >= x_min_m whose whole neighbourhood
  /// of radius margin_radius_m is on the grid and reachable, the one whose worst manipulability
  /// over that neighbourhood is highest, so guidance can move the tool from it by the margin in
  /// any direction and keep reach and manipulability. Values equal to a relative 1e-9 (e.g. the
  /// mirror images of a symmetric arm) are equal; ties go to the smaller |y|, then the higher own
  /// manipulability, then the first in index order. Empty when no cell qualifies. Throws
  /// InputError for invalid `params`, std::invalid_argument for a map whose size is not nx * ny.
  static std::optional<Proposal> ProposePreferredPoint(const Map& map,
                                                       const ProposalParams& params);

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  SerialChain chain_;
  Params params_;
  DlsIk ik_;
};

}  // namespace clever::control
